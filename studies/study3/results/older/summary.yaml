# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3503539388
target_time_s: 0.3503539388
speed_m_per_s: 2.977239626
stride_length_m: 2.08617526
stride_frequency_hz: 1.42712824
stance_fraction: 0.4362158417
flight_fraction: 0.1261530029
toe_off_fraction: 0.3538863979
metabolic_power_w_per_kg: 14.46915607
cot_j_per_m_kg: 4.859923247
muscle_energy_step_j: 268.8365694
peak_vgrf_bw: 3.871396538
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 29.54299583
knee_flexion_swing_max_deg: 72.14552342
knee_rom_stance_deg: 16.21369583
knee_rom_swing_deg: 61.0454227
external_work_j_per_m_kg: 0.5498524048
com_vertical_excursion_m: 0.05052559618
peak_knee_contact_bw: 7.233163394
periodicity:
  ok: false
  eps_theta: 1064.050405
  eps_omega: 0
  angle_error_deg:
    trunk: -6.48283438
    thigh_r: -19.03983978
    shank_r: -20.11416688
    foot_r: -11.59252876
    toes_r: -7.885625142
    thigh_l: -4.296962358
    shank_l: 3.759808461
    foot_l: 3.611306145
    toes_l: 3.566044204
  velocity_error_deg_per_s:
    trunk: -5.216672312
    thigh_r: 8.851784495
    shank_r: -11.07855691
    foot_r: 14.49551539
    toes_r: -0.3412054472
    thigh_l: 8.984123807
    shank_l: -12.17021552
    foot_l: -3.803307103
    toes_l: -3.046710473
criteria:
  min_act: 3.060980451
  min_stress: 1817.736834
  min_cot: 4.225107029
  max_speed: -2.977239626
  passive_moment_integral: 119.5526137
  grf_impulse_imbalance: 3.506002359
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.049932374
  grf_x: 8.283761066
  grf_y: 15.55911515
  hip: 0.5057089191
  knee: 2.415353618
  mean: 5.762774226
rmse_abs:
  ankle_deg: 8.287474618
  grf_x_bw: 0.1437144925
  grf_y_bw: 0.7288126617
  hip_deg: 4.071031253
  knee_deg: 17.4261046
muscles:
  BF: {energy_j: 15.04916636, peak_stress_n_per_cm2: 21.20690926, peak_sec_strain: 0.03113613187}
  GAS: {energy_j: 29.19191718, peak_stress_n_per_cm2: 20.1389196, peak_sec_strain: 0.03034198947}
  GLU: {energy_j: 34.37174571, peak_stress_n_per_cm2: 30.29140777, peak_sec_strain: 0.03721222814}
  HAM: {energy_j: 52.92889808, peak_stress_n_per_cm2: 23.98118781, peak_sec_strain: 0.03311016266}
  ILP: {energy_j: 27.66296462, peak_stress_n_per_cm2: 22.35228469, peak_sec_strain: 0.03196589922}
  RF: {energy_j: 14.53682672, peak_stress_n_per_cm2: 15.70533924, peak_sec_strain: 0.02679474479}
  SOL: {energy_j: 18.22429421, peak_stress_n_per_cm2: 25.0269552, peak_sec_strain: 0.03382439031}
  TA: {energy_j: 26.43182788, peak_stress_n_per_cm2: 22.93225519, peak_sec_strain: 0.03237790167}
  VAS: {energy_j: 50.43892867, peak_stress_n_per_cm2: 20.99570248, peak_sec_strain: 0.03098069495}
sim_wall_time_s: 0.023112787
integrator_steps: 186
optimization:
  experiment: "older.yaml"
  optimizer: cmaes
  decision_variables: 194
  evaluations: 84873
  wall_time_s: 2100.84
  threads: 2
  ranks: 1
  seed: 31
  best_cost: 2256.7520248736405
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 1.4367698255069996
    periodicity: 2128.1008104150437
    passive_moments: 0.013546012294350101
    grf_impulse: 69.520047175852497
    target_speed: 57.68085144494291
    failure: 0
