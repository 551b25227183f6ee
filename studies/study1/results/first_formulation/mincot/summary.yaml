# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.32802046
target_time_s: 0.32802046
speed_m_per_s: 4.295486974
stride_length_m: 2.818015226
stride_frequency_hz: 1.524295161
stance_fraction: 0.2740350006
flight_fraction: 0.4504458432
toe_off_fraction: 0.2967544898
metabolic_power_w_per_kg: 17.95610603
cot_j_per_m_kg: 4.180225931
muscle_energy_step_j: 321.470701
peak_vgrf_bw: 4.049047024
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 44.96178883
knee_flexion_swing_max_deg: 75.39224448
knee_rom_stance_deg: 31.78908398
knee_rom_swing_deg: 61.31843742
external_work_j_per_m_kg: 0.396111551
com_vertical_excursion_m: 0.05532691362
peak_knee_contact_bw: 10.05422436
periodicity:
  ok: false
  eps_theta: 38.58483508
  eps_omega: 89230.36272
  angle_error_deg:
    trunk: -2.279042784
    thigh_r: 1.326684273
    shank_r: 0.5821772034
    foot_r: -4.434406301
    toes_r: -4.34981331
    thigh_l: 2.446399263
    shank_l: 0.01255828058
    foot_l: -1.687957152
    toes_l: -1.719580755
  velocity_error_deg_per_s:
    trunk: -18.46421884
    thigh_r: 28.94275689
    shank_r: -60.64530416
    foot_r: -210.2951537
    toes_r: -201.2231969
    thigh_l: -8.726013292
    shank_l: -2.565748358
    foot_l: -4.600758711
    toes_l: -4.922848436
criteria:
  min_act: 3.069123423
  min_stress: 2788.132126
  min_cot: 3.740229253
  max_speed: -4.295486974
  passive_moment_integral: 51.75721201
  grf_impulse_imbalance: 4.324289795
reference: "data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.089516622
  grf_x: 7.969329408
  grf_y: 10.90196843
  hip: 1.021194769
  knee: 2.505497046
  mean: 4.897501255
rmse_abs:
  ankle_deg: 8.447505972
  grf_x_bw: 0.1382594358
  grf_y_bw: 0.510664813
  hip_deg: 8.220768236
  knee_deg: 18.07646436
muscles:
  BF: {energy_j: 23.17884569, peak_stress_n_per_cm2: 26.97102685, peak_sec_strain: 0.03284571621}
  GAS: {energy_j: 39.65027233, peak_stress_n_per_cm2: 18.74955959, peak_sec_strain: 0.0273858039}
  GLU: {energy_j: 45.25142711, peak_stress_n_per_cm2: 33.87395741, peak_sec_strain: 0.03680975801}
  HAM: {energy_j: 52.8985585, peak_stress_n_per_cm2: 16.67213943, peak_sec_strain: 0.02582412781}
  ILP: {energy_j: 40.19453751, peak_stress_n_per_cm2: 30.63815549, peak_sec_strain: 0.03500751587}
  RF: {energy_j: 23.40892833, peak_stress_n_per_cm2: 14.04982566, peak_sec_strain: 0.0237063921}
  SOL: {energy_j: 26.28789173, peak_stress_n_per_cm2: 21.72341042, peak_sec_strain: 0.02947772746}
  TA: {energy_j: 37.48227864, peak_stress_n_per_cm2: 22.41135652, peak_sec_strain: 0.02994084603}
  VAS: {energy_j: 33.11796112, peak_stress_n_per_cm2: 23.56623433, peak_sec_strain: 0.03070259539}
sim_wall_time_s: 0.042515245
integrator_steps: 157
optimization:
  experiment: "mincot.yaml"
  optimizer: cmaes
  evaluations: 38532
  wall_time_s: 3504.47
  threads: 2
  seed: 21
  best_cost: 0.49016781618274952
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_cot: 0.48551529227785456
    periodicity: 0
    passive_moments: 0.0046525239048949389
    failure: 0
