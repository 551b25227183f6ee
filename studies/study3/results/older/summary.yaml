# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3360546671
target_time_s: 0.3360546671
speed_m_per_s: 3.052189126
stride_length_m: 2.051404801
stride_frequency_hz: 1.487853165
stance_fraction: 0.3498778861
flight_fraction: 0.2988213034
toe_off_fraction: 0.3554405745
metabolic_power_w_per_kg: 13.99501996
cot_j_per_m_kg: 4.585240097
muscle_energy_step_j: 248.1448557
peak_vgrf_bw: 2.601742484
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 27.6856808
knee_flexion_swing_max_deg: 105.1198808
knee_rom_stance_deg: 14.3563808
knee_rom_swing_deg: 91.72244915
external_work_j_per_m_kg: 0.7328753837
com_vertical_excursion_m: 0.03903706967
peak_knee_contact_bw: 7.624356657
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.995895612
    thigh_r: 1.999631168
    shank_r: 1.931499518
    foot_r: -1.903560759
    toes_r: -1.818551029
    thigh_l: -0.3402194693
    shank_l: 1.754027985
    foot_l: 1.670721445
    toes_l: 1.628670217
  velocity_error_deg_per_s:
    trunk: 14.99638759
    thigh_r: 14.98255737
    shank_r: 14.96894934
    foot_r: -14.95952817
    toes_r: -2.061884364
    thigh_l: 14.68320726
    shank_l: 14.96862363
    foot_l: -1.832694646
    toes_l: -2.49965321
criteria:
  min_act: 3.077849635
  min_stress: 1501.994083
  min_cot: 3.966012414
  max_speed: -3.052189126
  passive_moment_integral: 143.4818371
  grf_impulse_imbalance: 0.03865950488
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.715045686
  grf_x: 3.681520963
  grf_y: 7.310588918
  hip: 0.7102118753
  knee: 1.85514059
  mean: 3.054501606
rmse_abs:
  ankle_deg: 6.933593406
  grf_x_bw: 0.06387049464
  grf_y_bw: 0.3424391243
  hip_deg: 5.717310159
  knee_deg: 13.38432341
muscles:
  BF: {energy_j: 12.66421869, peak_stress_n_per_cm2: 14.78516997, peak_sec_strain: 0.02599795066}
  GAS: {energy_j: 29.12514589, peak_stress_n_per_cm2: 20.92211555, peak_sec_strain: 0.03092635716}
  GLU: {energy_j: 31.54674428, peak_stress_n_per_cm2: 20.39758195, peak_sec_strain: 0.03053622229}
  HAM: {energy_j: 49.83467134, peak_stress_n_per_cm2: 27.06394013, peak_sec_strain: 0.03517397552}
  ILP: {energy_j: 30.74816348, peak_stress_n_per_cm2: 28.52024402, peak_sec_strain: 0.03610792965}
  RF: {energy_j: 13.66476734, peak_stress_n_per_cm2: 9.93902473, peak_sec_strain: 0.0213156139}
  SOL: {energy_j: 17.78431157, peak_stress_n_per_cm2: 26.2983997, peak_sec_strain: 0.03467293604}
  TA: {energy_j: 23.92480112, peak_stress_n_per_cm2: 18.72685761, peak_sec_strain: 0.02925892888}
  VAS: {energy_j: 38.852032, peak_stress_n_per_cm2: 22.93294496, peak_sec_strain: 0.03237843689}
sim_wall_time_s: 0.008242047
integrator_steps: 156
optimization:
  experiment: "older.yaml"
  optimizer: cmaes
  decision_variables: 194
  evaluations: 364212
  wall_time_s: 2100.36
  threads: 2
  ranks: 1
  seed: 31
  best_cost: 1.248437192524116
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 1.0542921213313829
    periodicity: 0
    passive_moments: 0.010986723945671654
    grf_impulse: 0.17319009752346626
    target_speed: 0.0099682497235952013
    failure: 0
