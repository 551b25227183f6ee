# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3488184317
target_time_s: 0.3488184317
speed_m_per_s: 3.002350484
stride_length_m: 2.094550374
stride_frequency_hz: 1.433410493
stance_fraction: 0.3430266922
flight_fraction: 0.31292451
toe_off_fraction: 0.3446480003
metabolic_power_w_per_kg: 24.32374562
cot_j_per_m_kg: 8.101567673
muscle_energy_step_j: 477.3435418
peak_vgrf_bw: 2.394368867
impact_peak_bw: 2.207990805
impact_peak_distinct: true
loading_rate_bw_per_s: 128.529757
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 41.08009705
knee_flexion_swing_max_deg: 103.797096
knee_rom_stance_deg: 27.75079705
knee_rom_swing_deg: 89.08504427
external_work_j_per_m_kg: 1.151877919
com_vertical_excursion_m: 0.05788268424
peak_knee_contact_bw: 13.47333419
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -0.5082394428
    thigh_r: 1.191168789
    shank_r: -1.252778202
    foot_r: -0.6606229974
    toes_r: -0.6505273237
    thigh_l: -1.628907598
    shank_l: 1.443890109
    foot_l: 0.5780286643
    toes_l: 0.5459229627
  velocity_error_deg_per_s:
    trunk: -4.427184198
    thigh_r: -0.9644648814
    shank_r: 14.87914722
    foot_r: 11.43145511
    toes_r: 13.83691083
    thigh_l: -0.1668158776
    shank_l: 7.375366138
    foot_l: -8.928304412
    toes_l: -9.180449433
criteria:
  min_act: 4.331598698
  min_stress: 3494.820197
  min_cot: 7.472060888
  max_speed: -3.002350484
  passive_moment_integral: 86.8617473
  grf_impulse_imbalance: 4.227016586e-05
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.262752451
  grf_x: 1.592143425
  grf_y: 2.761076793
  hip: 0.8117871397
  knee: 0.7308084714
  mean: 1.431713656
rmse_abs:
  ankle_deg: 5.105060549
  grf_x_bw: 0.02762200437
  grf_y_bw: 0.1293330441
  hip_deg: 6.535005992
  knee_deg: 5.27257987
muscles:
  BF: {energy_j: 33.48404102, peak_stress_n_per_cm2: 29.76621298, peak_sec_strain: 0.03450576517}
  GAS: {energy_j: 50.91792309, peak_stress_n_per_cm2: 26.47275981, peak_sec_strain: 0.03254090337}
  GLU: {energy_j: 55.9929948, peak_stress_n_per_cm2: 29.07387111, peak_sec_strain: 0.03410212152}
  HAM: {energy_j: 77.7693979, peak_stress_n_per_cm2: 27.42119807, peak_sec_strain: 0.03311869446}
  ILP: {energy_j: 60.09882954, peak_stress_n_per_cm2: 30.39297621, peak_sec_strain: 0.03486716009}
  RF: {energy_j: 33.26136899, peak_stress_n_per_cm2: 30.09461106, peak_sec_strain: 0.03469559688}
  SOL: {energy_j: 31.2108202, peak_stress_n_per_cm2: 28.13304512, peak_sec_strain: 0.03354581612}
  TA: {energy_j: 48.15269356, peak_stress_n_per_cm2: 24.81427221, peak_sec_strain: 0.03150509305}
  VAS: {energy_j: 86.45547271, peak_stress_n_per_cm2: 31.4362313, peak_sec_strain: 0.03546053089}
sim_wall_time_s: 0.032741155
integrator_steps: 159
optimization:
  experiment: "minact.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 65284
  wall_time_s: 3502.8
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.99155026343730257
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 0.98266205884988878
    periodicity: 0
    passive_moments: 0.0080428012702448114
    grf_impulse: 0.0008454033171689801
    failure: 0
