# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2684850955
target_time_s: 0.2684850955
speed_m_per_s: 3.639678705
stride_length_m: 1.954398969
stride_frequency_hz: 1.86230077
stance_fraction: 0.3229160871
flight_fraction: 0.3524731016
toe_off_fraction: 0.351817943
metabolic_power_w_per_kg: 16.74564165
cot_j_per_m_kg: 4.60085711
muscle_energy_step_j: 243.2996203
peak_vgrf_bw: 3.409262315
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 9.370193634
knee_flexion_stance_max_deg: 9.370193634
knee_flexion_swing_max_deg: 59.73612009
knee_rom_stance_deg: 18.53573093
knee_rom_swing_deg: 50.7113877
external_work_j_per_m_kg: 0.8204945935
com_vertical_excursion_m: 0.02869637831
peak_knee_contact_bw: 8.682635812
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.97934056
    thigh_r: 1.929601329
    shank_r: -1.165555472
    foot_r: -1.995785292
    toes_r: -1.956273232
    thigh_l: -1.839323776
    shank_l: 1.785346785
    foot_l: -1.473085003
    toes_l: -1.522540836
  velocity_error_deg_per_s:
    trunk: 14.49158829
    thigh_r: 14.72014482
    shank_r: 9.09522766
    foot_r: -12.05235673
    toes_r: -7.813735383
    thigh_l: 14.47300183
    shank_l: 12.31419448
    foot_l: 0.9820889322
    toes_l: 0.5990169259
criteria:
  min_act: 4.164159283
  min_stress: 2439.287839
  min_cot: 4.081580505
  max_speed: -3.639678705
  passive_moment_integral: 121.7340789
  grf_impulse_imbalance: 0.3715694881
muscles:
  BF: {energy_j: 15.67011594, peak_stress_n_per_cm2: 27.71178857, peak_sec_strain: 0.03329370791}
  GAS: {energy_j: 27.10029544, peak_stress_n_per_cm2: 34.72780603, peak_sec_strain: 0.03727079581}
  GLU: {energy_j: 29.95801898, peak_stress_n_per_cm2: 26.41865119, peak_sec_strain: 0.03250763061}
  HAM: {energy_j: 43.7726465, peak_stress_n_per_cm2: 26.53677903, peak_sec_strain: 0.03258022654}
  ILP: {energy_j: 29.2754123, peak_stress_n_per_cm2: 37.2995099, peak_sec_strain: 0.03862616176}
  RF: {energy_j: 13.74225375, peak_stress_n_per_cm2: 25.56033576, peak_sec_strain: 0.03197520017}
  SOL: {energy_j: 16.47786976, peak_stress_n_per_cm2: 21.5117216, peak_sec_strain: 0.02933373965}
  TA: {energy_j: 23.24395744, peak_stress_n_per_cm2: 18.8130941, peak_sec_strain: 0.02743163805}
  VAS: {energy_j: 44.05905021, peak_stress_n_per_cm2: 16.31544436, peak_sec_strain: 0.02554614319}
sim_wall_time_s: 0.009923082
integrator_steps: 132
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "aR_0.1"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 59072
  wall_time_s: 560.469
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 5.5983141258862377
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2458253310817882
    grf_impulse: 6.8313897629092724
    periodicity: 0
    passive_moments: 0.012749694058753697
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 4.0033362577172324, of_upper: 0.44481513974635917, fired: false}
  repeats: 0
  final: attempt_0
