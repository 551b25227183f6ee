# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2652073148
target_time_s: 0.2652073148
speed_m_per_s: 3.777478247
stride_length_m: 2.003629726
stride_frequency_hz: 1.885317531
stance_fraction: 0.3349145393
flight_fraction: 0.3284817048
toe_off_fraction: 0.3702963563
metabolic_power_w_per_kg: 21.05674823
cot_j_per_m_kg: 5.57428709
muscle_energy_step_j: 310.0728717
peak_vgrf_bw: 3.352102294
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 5.995058349
knee_flexion_stance_max_deg: 12.50178201
knee_flexion_swing_max_deg: 85.81089623
knee_rom_stance_deg: 26.56379832
knee_rom_swing_deg: 79.93174689
external_work_j_per_m_kg: 0.8489684819
com_vertical_excursion_m: 0.02310310635
peak_knee_contact_bw: 8.650250734
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -0.8717120548
    thigh_r: 1.847675067
    shank_r: 1.963584076
    foot_r: -1.677052456
    toes_r: -1.635542754
    thigh_l: -1.511481222
    shank_l: 0.6696953502
    foot_l: 1.428250672
    toes_l: 1.387652471
  velocity_error_deg_per_s:
    trunk: 13.05805715
    thigh_r: 13.88859192
    shank_r: 9.573022456
    foot_r: -12.98368727
    toes_r: -8.724185954
    thigh_l: 12.89970834
    shank_l: 7.66724352
    foot_l: -4.834056771
    toes_l: -5.273849337
criteria:
  min_act: 4.231239314
  min_stress: 3181.961131
  min_cot: 5.073953302
  max_speed: -3.777478247
  passive_moment_integral: 310.8770116
  grf_impulse_imbalance: 0.1255343347
muscles:
  BF: {energy_j: 23.57052284, peak_stress_n_per_cm2: 25.95193702, peak_sec_strain: 0.03221919424}
  GAS: {energy_j: 31.07096595, peak_stress_n_per_cm2: 34.52450039, peak_sec_strain: 0.03716153852}
  GLU: {energy_j: 36.31406465, peak_stress_n_per_cm2: 25.23389524, peak_sec_strain: 0.03177036055}
  HAM: {energy_j: 48.32972048, peak_stress_n_per_cm2: 34.10865432, peak_sec_strain: 0.03693705608}
  ILP: {energy_j: 39.77798326, peak_stress_n_per_cm2: 32.17813797, peak_sec_strain: 0.03587653159}
  RF: {energy_j: 24.07426152, peak_stress_n_per_cm2: 29.03636553, peak_sec_strain: 0.03408012049}
  SOL: {energy_j: 17.91344389, peak_stress_n_per_cm2: 16.82748832, peak_sec_strain: 0.02594415537}
  TA: {energy_j: 27.06582723, peak_stress_n_per_cm2: 24.55354106, peak_sec_strain: 0.03133913915}
  VAS: {energy_j: 61.95608189, peak_stress_n_per_cm2: 16.49812483, peak_sec_strain: 0.0256890053}
sim_wall_time_s: 0.007501212
integrator_steps: 139
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "Cecc_1.65"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 62473
  wall_time_s: 560.533
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 0.65025335414109942
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2929927254054332
    grf_impulse: 1.9106866941682248
    periodicity: 0
    passive_moments: 0.032559385378307826
    failure: 0
