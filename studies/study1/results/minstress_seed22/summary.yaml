# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3500640571
target_time_s: 0.3500640571
speed_m_per_s: 3.06087027
stride_length_m: 2.14300133
stride_frequency_hz: 1.428310019
stance_fraction: 0.3595545902
flight_fraction: 0.2795939033
toe_off_fraction: 0.3590306885
metabolic_power_w_per_kg: 16.02737848
cot_j_per_m_kg: 5.236216195
muscle_energy_step_j: 301.8882721
peak_vgrf_bw: 3.34111879
impact_peak_bw: 3.34111879
impact_peak_distinct: true
loading_rate_bw_per_s: 195.0524187
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 33.59979179
knee_flexion_swing_max_deg: 113.1242041
knee_rom_stance_deg: 20.27049179
knee_rom_swing_deg: 99.83236991
external_work_j_per_m_kg: 0.9849382858
com_vertical_excursion_m: 0.0456838401
peak_knee_contact_bw: 8.761772838
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.891244034
    thigh_r: 1.961469977
    shank_r: 1.998935772
    foot_r: -0.7025789365
    toes_r: -0.6338038493
    thigh_l: -1.989565739
    shank_l: 0.3223487
    foot_l: -1.930345209
    toes_l: -1.983195742
  velocity_error_deg_per_s:
    trunk: 11.39596428
    thigh_r: -10.46725334
    shank_r: 13.56401684
    foot_r: -10.40119251
    toes_r: 2.529909572
    thigh_l: -14.84305493
    shank_l: 13.79450255
    foot_l: -14.61556326
    toes_l: -14.79269968
criteria:
  min_act: 1.754805692
  min_stress: 872.9720071
  min_cot: 4.618744746
  max_speed: -3.06087027
  passive_moment_integral: 94.35535869
  grf_impulse_imbalance: 0.02995895323
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.184946089
  grf_x: 3.163965861
  grf_y: 7.014752817
  hip: 0.8260522301
  knee: 2.065807984
  mean: 3.051104996
rmse_abs:
  ankle_deg: 8.833308594
  grf_x_bw: 0.05489146105
  grf_y_bw: 0.3285817106
  hip_deg: 6.64984207
  knee_deg: 14.90423007
muscles:
  BF: {energy_j: 16.13469766, peak_stress_n_per_cm2: 13.89680923, peak_sec_strain: 0.02357694571}
  GAS: {energy_j: 47.20597523, peak_stress_n_per_cm2: 19.46725693, peak_sec_strain: 0.02790502234}
  GLU: {energy_j: 31.86765561, peak_stress_n_per_cm2: 21.11141133, peak_sec_strain: 0.02905953292}
  HAM: {energy_j: 47.5410977, peak_stress_n_per_cm2: 17.90350262, peak_sec_strain: 0.0267607902}
  ILP: {energy_j: 44.09921129, peak_stress_n_per_cm2: 17.11501571, peak_sec_strain: 0.02616487394}
  RF: {energy_j: 8.901356728, peak_stress_n_per_cm2: 7.060469721, peak_sec_strain: 0.01680531992}
  SOL: {energy_j: 29.66100369, peak_stress_n_per_cm2: 18.65341007, peak_sec_strain: 0.02731549671}
  TA: {energy_j: 27.16796299, peak_stress_n_per_cm2: 16.83046374, peak_sec_strain: 0.0259463694}
  VAS: {energy_j: 49.30931123, peak_stress_n_per_cm2: 28.14506598, peak_sec_strain: 0.0335529812}
sim_wall_time_s: 0.046337935
integrator_steps: 170
optimization:
  experiment: "minstress_seed22.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 107331
  wall_time_s: 3502.39
  threads: 2
  ranks: 1
  seed: 22
  best_cost: 0.33876221292656933
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_stress: 0.3306987970232218
    periodicity: 0
    passive_moments: 0.0080634159033475348
    grf_impulse: 0
    speed_range: 0
    failure: 0
