# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2625857521
target_time_s: 0.2625857521
speed_m_per_s: 4.788071571
stride_length_m: 2.514558749
stride_frequency_hz: 1.904139871
stance_fraction: 0.3105059841
flight_fraction: 0.3771945222
toe_off_fraction: 0.3421457407
metabolic_power_w_per_kg: 22.43134494
cot_j_per_m_kg: 4.684839106
muscle_energy_step_j: 329.0257351
peak_vgrf_bw: 4.017191038
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 0.6462992922
knee_flexion_stance_max_deg: 7.599836417
knee_flexion_swing_max_deg: 97.62951179
knee_rom_stance_deg: 22.43731938
knee_rom_swing_deg: 96.98425652
external_work_j_per_m_kg: 0.9596411035
com_vertical_excursion_m: 0.0220588086
com_vertical_velocity_change_m_per_s: -0.7505864955
com_height_change_m: -0.01884316314
peak_knee_contact_bw: 9.387215014
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.998080088
    thigh_r: 1.976435051
    shank_r: 1.977479071
    foot_r: -1.989692608
    toes_r: -1.922556302
    thigh_l: -1.318066764
    shank_l: 0.244993588
    foot_l: -1.572977841
    toes_l: -1.618812224
  velocity_error_deg_per_s:
    trunk: 14.49874073
    thigh_r: 1.518969852
    shank_r: 13.70241198
    foot_r: -14.11078809
    toes_r: -8.639066179
    thigh_l: 14.41817539
    shank_l: -3.08860848
    foot_l: 12.52540771
    toes_l: 11.79936141
criteria:
  min_act: 4.513977022
  min_stress: 2823.86035
  min_cot: 4.290108164
  max_speed: -4.788071571
  passive_moment_integral: 337.0960641
  grf_impulse_imbalance: 0.02997255242
muscles:
  BF: {energy_j: 22.78587945, peak_stress_n_per_cm2: 23.92141093, peak_sec_strain: 0.03093309403}
  GAS: {energy_j: 34.06141774, peak_stress_n_per_cm2: 35.4118533, peak_sec_strain: 0.03763607298}
  GLU: {energy_j: 43.80318018, peak_stress_n_per_cm2: 30.1503992, peak_sec_strain: 0.03472774061}
  HAM: {energy_j: 59.15000194, peak_stress_n_per_cm2: 34.90028568, peak_sec_strain: 0.03736323616}
  ILP: {energy_j: 39.15511491, peak_stress_n_per_cm2: 34.40461955, peak_sec_strain: 0.03709696459}
  RF: {energy_j: 22.28639177, peak_stress_n_per_cm2: 28.85030231, peak_sec_strain: 0.03397075343}
  SOL: {energy_j: 17.89390176, peak_stress_n_per_cm2: 18.63092719, peak_sec_strain: 0.02729901705}
  TA: {energy_j: 26.53512742, peak_stress_n_per_cm2: 17.61981434, peak_sec_strain: 0.0265479164}
  VAS: {energy_j: 63.35471991, peak_stress_n_per_cm2: 14.49927368, peak_sec_strain: 0.02408258598}
sim_wall_time_s: 0.011417713
integrator_steps: 141
optimization:
  experiment: "studies/study2/sweeps_steady.yaml"
  variant: "Cecc_1.65"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 167543
  wall_time_s: 1500.46
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.603603222012804
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.6389086329965004
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.035305410983696252
    failure: 0
