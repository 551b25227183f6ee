# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3814899761
target_time_s: 0.3814899761
speed_m_per_s: 2.538582575
stride_length_m: 1.936887611
stride_frequency_hz: 1.310650427
stance_fraction: 0.2827295443
flight_fraction: 0.4345409115
toe_off_fraction: 0.3148716848
metabolic_power_w_per_kg: 15.17217516
cot_j_per_m_kg: 5.976632514
muscle_energy_step_j: 309.0880176
peak_vgrf_bw: 4.142161006
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 26.48097928
knee_flexion_swing_max_deg: 82.13786934
knee_rom_stance_deg: 23.29744086
knee_rom_swing_deg: 80.71878349
external_work_j_per_m_kg: 0.4771634277
com_vertical_excursion_m: 0.08901754844
peak_knee_contact_bw: 10.16990742
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.029789539
    thigh_r: -0.3687047724
    shank_r: -1.289698605
    foot_r: -1.403400324
    toes_r: -1.400486698
    thigh_l: -2.409326635
    shank_l: -1.157195899
    foot_l: 1.411759412
    toes_l: 1.386213832
  velocity_error_deg_per_s:
    trunk: -11.3053792
    thigh_r: -15.28961104
    shank_r: 9.679439405
    foot_r: -7.972203667
    toes_r: -8.01885387
    thigh_l: -18.66152157
    shank_l: -0.762964472
    foot_l: 2.733546142
    toes_l: 2.812203476
criteria:
  min_act: 1.258215158
  min_stress: 1213.192689
  min_cot: 5.232122558
  max_speed: -2.538582575
  passive_moment_integral: 86.17759633
  grf_impulse_imbalance: 7.512653973
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.241232224
  grf_x: 7.700687647
  grf_y: 11.91784433
  hip: 1.495462863
  knee: 3.194938926
  mean: 5.310033199
rmse_abs:
  ankle_deg: 9.060862399
  grf_x_bw: 0.1335987854
  grf_y_bw: 0.5582499883
  hip_deg: 12.03869622
  knee_deg: 23.05059578
muscles:
  BF: {energy_j: 22.72893702, peak_stress_n_per_cm2: 15.30306178, peak_sec_strain: 0.02474110866}
  GAS: {energy_j: 33.4633234, peak_stress_n_per_cm2: 20.42723857, peak_sec_strain: 0.02858477777}
  GLU: {energy_j: 40.17633658, peak_stress_n_per_cm2: 20.61463462, peak_sec_strain: 0.02871559479}
  HAM: {energy_j: 44.66031485, peak_stress_n_per_cm2: 15.21546232, peak_sec_strain: 0.02467019442}
  ILP: {energy_j: 34.10698996, peak_stress_n_per_cm2: 20.17778516, peak_sec_strain: 0.02840970613}
  RF: {energy_j: 14.42617335, peak_stress_n_per_cm2: 13.51848403, peak_sec_strain: 0.02325380316}
  SOL: {energy_j: 16.99556325, peak_stress_n_per_cm2: 15.63200864, peak_sec_strain: 0.02500560595}
  TA: {energy_j: 29.77149751, peak_stress_n_per_cm2: 11.19369779, peak_sec_strain: 0.02116005453}
  VAS: {energy_j: 72.7588817, peak_stress_n_per_cm2: 26.27158108, peak_sec_strain: 0.03241702077}
sim_wall_time_s: 0.110619021
integrator_steps: 225
optimization:
  experiment: "minact.yaml"
  optimizer: cmaes
  evaluations: 38152
  wall_time_s: 3506.7
  threads: 2
  seed: 21
  best_cost: 0.26997486260571407
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 0.26228399903409355
    periodicity: 0
    passive_moments: 0.00769086357162054
    failure: 0
