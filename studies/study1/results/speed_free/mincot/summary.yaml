# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.352182054
target_time_s: 0.352182054
speed_m_per_s: 3.217563613
stride_length_m: 2.266336324
stride_frequency_hz: 1.419720268
stance_fraction: 0.3366834033
flight_fraction: 0.3253133065
toe_off_fraction: 0.3346115005
metabolic_power_w_per_kg: 16.88097088
cot_j_per_m_kg: 5.246507267
muscle_energy_step_j: 322.0526058
peak_vgrf_bw: 2.972772998
impact_peak_bw: 2.972772998
impact_peak_distinct: true
loading_rate_bw_per_s: 190.6345463
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 40.80432745
knee_flexion_swing_max_deg: 100.6948875
knee_rom_stance_deg: 27.47502745
knee_rom_swing_deg: 87.22663265
external_work_j_per_m_kg: 1.044784886
com_vertical_excursion_m: 0.05412926319
peak_knee_contact_bw: 11.29014292
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.931287154
    thigh_r: 1.982570961
    shank_r: 1.84361616
    foot_r: -1.858737548
    toes_r: -1.81547548
    thigh_l: 1.8188194
    shank_l: 1.841429119
    foot_l: -1.833641158
    toes_l: -1.860537377
  velocity_error_deg_per_s:
    trunk: 14.6327461
    thigh_r: 0.4382841182
    shank_r: 14.86666097
    foot_r: -1.603664783
    toes_r: 7.50663241
    thigh_l: -6.863966641
    shank_l: 14.52020753
    foot_l: -10.57648905
    toes_l: -10.82228537
criteria:
  min_act: 2.08873851
  min_stress: 1531.013088
  min_cot: 4.659106293
  max_speed: -3.217563613
  passive_moment_integral: 78.50386363
  grf_impulse_imbalance: 0.02665699967
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.683278098
  grf_x: 2.118325248
  grf_y: 5.056708929
  hip: 0.8120728312
  knee: 0.8347373132
  mean: 2.101024484
rmse_abs:
  ankle_deg: 6.805163279
  grf_x_bw: 0.03675070243
  grf_y_bw: 0.2368639513
  hip_deg: 6.537305851
  knee_deg: 6.022397559
muscles:
  BF: {energy_j: 8.921124384, peak_stress_n_per_cm2: 7.299267576, peak_sec_strain: 0.01708714802}
  GAS: {energy_j: 46.13085962, peak_stress_n_per_cm2: 25.81132843, peak_sec_strain: 0.03213180853}
  GLU: {energy_j: 42.32729769, peak_stress_n_per_cm2: 28.01449104, peak_sec_strain: 0.03347505677}
  HAM: {energy_j: 60.98371633, peak_stress_n_per_cm2: 19.63961091, peak_sec_strain: 0.02802827923}
  ILP: {energy_j: 50.45803686, peak_stress_n_per_cm2: 29.29432823, peak_sec_strain: 0.03423117129}
  RF: {energy_j: 17.64324602, peak_stress_n_per_cm2: 12.47644699, peak_sec_strain: 0.02233960336}
  SOL: {energy_j: 25.50812111, peak_stress_n_per_cm2: 25.51909786, peak_sec_strain: 0.03194939609}
  TA: {energy_j: 28.5254432, peak_stress_n_per_cm2: 15.31794348, peak_sec_strain: 0.02475298364}
  VAS: {energy_j: 41.55476055, peak_stress_n_per_cm2: 28.5783848, peak_sec_strain: 0.03381028424}
sim_wall_time_s: 0.065555907
integrator_steps: 171
optimization:
  experiment: "mincot.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 97660
  wall_time_s: 3502.21
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.68881037044497218
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_cot: 0.68210159087760436
    periodicity: 0
    passive_moments: 0.0067087795673678131
    grf_impulse: 0
    failure: 0
