# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.266332871
target_time_s: 0.266332871
speed_m_per_s: 4.785938385
stride_length_m: 2.549305421
stride_frequency_hz: 1.877349942
stance_fraction: 0.3006006113
flight_fraction: 0.3970263749
toe_off_fraction: 0.336689741
metabolic_power_w_per_kg: 22.49943145
cot_j_per_m_kg: 4.701153596
muscle_energy_step_j: 334.8271119
peak_vgrf_bw: 4.210520995
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 2.520282188
knee_flexion_stance_max_deg: 8.169343384
knee_flexion_swing_max_deg: 90.25930393
knee_rom_stance_deg: 22.88180804
knee_rom_swing_deg: 87.73646499
external_work_j_per_m_kg: 0.9630232015
com_vertical_excursion_m: 0.02429623865
com_vertical_velocity_change_m_per_s: -0.7878606543
com_height_change_m: -0.01869301037
peak_knee_contact_bw: 9.72505091
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.989543119
    thigh_r: 1.989564384
    shank_r: 1.987007636
    foot_r: -1.98452018
    toes_r: -1.920124473
    thigh_l: -1.997827039
    shank_l: -0.2217124061
    foot_l: -1.174838026
    toes_l: -1.22622722
  velocity_error_deg_per_s:
    trunk: 14.89231423
    thigh_r: 5.342180741
    shank_r: 14.7220184
    foot_r: -3.183267022
    toes_r: 4.193109807
    thigh_l: 0.1840140951
    shank_l: 4.244576679
    foot_l: 5.520763056
    toes_l: 4.646191729
criteria:
  min_act: 4.529965234
  min_stress: 2827.222566
  min_cot: 4.306246715
  max_speed: -4.785938385
  passive_moment_integral: 321.3014014
  grf_impulse_imbalance: 0.02986020016
muscles:
  BF: {energy_j: 22.28530391, peak_stress_n_per_cm2: 27.80530088, peak_sec_strain: 0.0333498394}
  GAS: {energy_j: 35.6617433, peak_stress_n_per_cm2: 34.87416102, peak_sec_strain: 0.03734924767}
  GLU: {energy_j: 41.45355956, peak_stress_n_per_cm2: 23.94869914, peak_sec_strain: 0.03095073449}
  HAM: {energy_j: 59.57599715, peak_stress_n_per_cm2: 32.39877018, peak_sec_strain: 0.03599931477}
  ILP: {energy_j: 37.30078525, peak_stress_n_per_cm2: 34.62431007, peak_sec_strain: 0.03721521736}
  RF: {energy_j: 21.23492478, peak_stress_n_per_cm2: 28.02103264, peak_sec_strain: 0.03347896795}
  SOL: {energy_j: 19.67517381, peak_stress_n_per_cm2: 18.6000447, peak_sec_strain: 0.02727638964}
  TA: {energy_j: 29.7199873, peak_stress_n_per_cm2: 17.79016978, peak_sec_strain: 0.02667588327}
  VAS: {energy_j: 67.91963686, peak_stress_n_per_cm2: 16.24368671, peak_sec_strain: 0.02549014453}
sim_wall_time_s: 0.011768619
integrator_steps: 135
optimization:
  experiment: "studies/study2/sweeps_steady.yaml"
  variant: "Cecc_1.45"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 165130
  wall_time_s: 1500.44
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.6045272918301656
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.6381784650004574
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.033651173170291662
    failure: 0
