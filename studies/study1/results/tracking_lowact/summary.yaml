# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.36
target_time_s: 0.36
speed_m_per_s: 3.05710035
stride_length_m: 2.201112252
stride_frequency_hz: 1.388888889
stance_fraction: 0.3308293048
flight_fraction: 0.3387943529
toe_off_fraction: 0.3318605128
metabolic_power_w_per_kg: 22.77157493
cot_j_per_m_kg: 7.448749574
muscle_energy_step_j: 458.5593855
peak_vgrf_bw: 2.507571092
impact_peak_bw: 2.085163732
impact_peak_distinct: true
loading_rate_bw_per_s: 109.5820677
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 43.4663997
knee_flexion_swing_max_deg: 103.6109238
knee_rom_stance_deg: 30.1370997
knee_rom_swing_deg: 93.87519525
external_work_j_per_m_kg: 1.178325975
com_vertical_excursion_m: 0.06755995595
peak_knee_contact_bw: 13.73940904
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 1.900817309
    thigh_r: -0.3846142292
    shank_r: 1.044854928
    foot_r: 1.988814866
    toes_r: 1.999990712
    thigh_l: -1.999997054
    shank_l: 0.6103156008
    foot_l: -0.5769231709
    toes_l: -0.6024723343
  velocity_error_deg_per_s:
    trunk: -14.99998548
    thigh_r: 14.99988728
    shank_r: -6.027485344
    foot_r: 12.06273324
    toes_r: 14.18981668
    thigh_l: 14.99981099
    shank_l: 14.99787028
    foot_l: 2.871236945
    toes_l: 2.97134557
criteria:
  min_act: 3.395358972
  min_stress: 2639.779808
  min_cot: 6.830516679
  max_speed: -3.05710035
  passive_moment_integral: 117.0166091
  grf_impulse_imbalance: 0.008024141325
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 0.9873279125
  grf_x: 1.059274529
  grf_y: 2.080870865
  hip: 0.6420471264
  knee: 0.3897938104
  mean: 1.031862849
rmse_abs:
  ankle_deg: 3.991573146
  grf_x_bw: 0.01837729265
  grf_y_bw: 0.09747116203
  hip_deg: 5.168573895
  knee_deg: 2.812253933
muscles:
  BF: {energy_j: 17.35087349, peak_stress_n_per_cm2: 13.17795843, peak_sec_strain: 0.02295905785}
  GAS: {energy_j: 51.0647089, peak_stress_n_per_cm2: 28.39419114, peak_sec_strain: 0.03370115199}
  GLU: {energy_j: 57.81615984, peak_stress_n_per_cm2: 29.71375384, peak_sec_strain: 0.03447535574}
  HAM: {energy_j: 78.1597002, peak_stress_n_per_cm2: 25.75606287, peak_sec_strain: 0.03209739109}
  ILP: {energy_j: 65.71015196, peak_stress_n_per_cm2: 30.43218735, peak_sec_strain: 0.03488964737}
  RF: {energy_j: 23.90743024, peak_stress_n_per_cm2: 26.20689677, peak_sec_strain: 0.03237708867}
  SOL: {energy_j: 30.02308855, peak_stress_n_per_cm2: 27.94163548, peak_sec_strain: 0.03343150339}
  TA: {energy_j: 44.01346145, peak_stress_n_per_cm2: 22.33895929, peak_sec_strain: 0.02989244673}
  VAS: {energy_j: 90.51381088, peak_stress_n_per_cm2: 34.32296264, peak_sec_strain: 0.03705291494}
sim_wall_time_s: 0.039864063
integrator_steps: 161
optimization:
  experiment: "tracking_lowact.yaml"
  optimizer: cmaes
  decision_variables: 31
  evaluations: 50778
  wall_time_s: 1200.15
  threads: 2
  ranks: 1
  seed: 7
  best_cost: 1.7776796314796612
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    tracking: 0.99657702676959881
    min_act: 0.77026767032579302
    periodicity: 0
    passive_moments: 0.010834934384269253
    grf_impulse: 0
    failure: 0
