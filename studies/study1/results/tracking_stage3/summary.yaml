# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.36
target_time_s: 0.36
speed_m_per_s: 3.106890463
stride_length_m: 2.236961133
stride_frequency_hz: 1.388888889
stance_fraction: 0.328615718
flight_fraction: 0.3431273927
toe_off_fraction: 0.3279471121
metabolic_power_w_per_kg: 25.89979621
cot_j_per_m_kg: 8.336243751
muscle_energy_step_j: 527.2551247
peak_vgrf_bw: 2.524317852
impact_peak_bw: 2.12066235
impact_peak_distinct: true
loading_rate_bw_per_s: 100.5908606
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 44.01686453
knee_flexion_swing_max_deg: 101.24272
knee_rom_stance_deg: 30.68756453
knee_rom_swing_deg: 86.3457898
external_work_j_per_m_kg: 1.18850805
com_vertical_excursion_m: 0.06780992068
peak_knee_contact_bw: 14.55892959
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -2.741310705
    thigh_r: 1.681218192
    shank_r: -1.79186485
    foot_r: 2.818510956
    toes_r: 2.830367032
    thigh_l: -2.983120706
    shank_l: -2.958139379
    foot_l: 2.998500134
    toes_l: 2.980958429
  velocity_error_deg_per_s:
    trunk: -19.93944497
    thigh_r: 17.44901337
    shank_r: 2.973515048
    foot_r: 6.308579147
    toes_r: 8.082593854
    thigh_l: 18.35782809
    shank_l: 3.841468807
    foot_l: 8.782955987
    toes_l: 8.826862864
criteria:
  min_act: 4.797147987
  min_stress: 3825.152343
  min_cot: 7.727918475
  max_speed: -3.106890463
  passive_moment_integral: 112.0519114
  grf_impulse_imbalance: 0.05720528203
reference: "studies/study1/../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 0.7829219454
  grf_x: 1.103376386
  grf_y: 1.960366989
  hip: 0.6085636234
  knee: 0.3129648827
  mean: 0.9536387655
rmse_abs:
  ankle_deg: 3.165199903
  grf_x_bw: 0.01914241323
  grf_y_bw: 0.09182657687
  hip_deg: 4.899026766
  knee_deg: 2.257954588
muscles:
  BF: {energy_j: 34.51577092, peak_stress_n_per_cm2: 33.27647006, peak_sec_strain: 0.0364836785}
  GAS: {energy_j: 50.45580146, peak_stress_n_per_cm2: 30.32101495, peak_sec_strain: 0.03482586103}
  GLU: {energy_j: 62.26756276, peak_stress_n_per_cm2: 30.012241, peak_sec_strain: 0.034648081}
  HAM: {energy_j: 82.42235497, peak_stress_n_per_cm2: 26.29444266, peak_sec_strain: 0.03243112249}
  ILP: {energy_j: 71.69690207, peak_stress_n_per_cm2: 35.08122567, peak_sec_strain: 0.03745996565}
  RF: {energy_j: 25.82387387, peak_stress_n_per_cm2: 30.78059745, peak_sec_strain: 0.03508880008}
  SOL: {energy_j: 32.80259268, peak_stress_n_per_cm2: 28.5673936, peak_sec_strain: 0.0338037828}
  TA: {energy_j: 61.92730391, peak_stress_n_per_cm2: 27.48734473, peak_sec_strain: 0.03315861561}
  VAS: {energy_j: 105.342962, peak_stress_n_per_cm2: 34.65458891, peak_sec_strain: 0.03723148553}
sim_wall_time_s: 0.073763671
integrator_steps: 240
optimization:
  experiment: "studies/study1/tracking_stage3.yaml"
  optimizer: cmaes
  evaluations: 44650
  wall_time_s: 3004.47
  threads: 1
  seed: 3
  best_cost: 0.37306321030374817
  stop_reason: interrupted
  stop_detail: ""
  cost_parts:
    tracking: 0.35814772469749717
    periodicity: 0
    passive_moments: 0.014915485606251
    failure: 0
