# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3938943457
target_time_s: 0.3938943457
speed_m_per_s: 2.790975573
stride_length_m: 2.198698994
stride_frequency_hz: 1.269375927
stance_fraction: 0.3166507979
flight_fraction: 0.3666984043
toe_off_fraction: 0.3604797401
metabolic_power_w_per_kg: 14.0017586
cot_j_per_m_kg: 5.016797257
muscle_energy_step_j: 291.0159469
peak_vgrf_bw: 7.415229024
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 13.35927624
knee_flexion_swing_max_deg: 114.4059733
knee_rom_stance_deg: 23.51624729
knee_rom_swing_deg: 108.3405785
external_work_j_per_m_kg: 0.5866150555
com_vertical_excursion_m: 0.11322373
peak_knee_contact_bw: 10.81193948
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 2.097360683
    thigh_r: 1.822614379
    shank_r: 0.6065212468
    foot_r: -0.7735750774
    toes_r: -0.7411721342
    thigh_l: 1.850495663
    shank_l: -0.05028632271
    foot_l: -2.186749555
    toes_l: -2.24025517
  velocity_error_deg_per_s:
    trunk: -18.4504484
    thigh_r: -16.94565264
    shank_r: 7.354936317
    foot_r: -6.330005862
    toes_r: -8.915125938
    thigh_l: -10.55891345
    shank_l: 2.793388947
    foot_l: 8.372056741
    toes_l: 8.461078979
criteria:
  min_act: 1.474588193
  min_stress: 437.8497787
  min_cot: 4.339614691
  max_speed: -2.790975573
  passive_moment_integral: 185.4315161
  grf_impulse_imbalance: 3.598816348
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 4.333548406
  grf_x: 19.02574638
  grf_y: 20.73009337
  hip: 0.8658437251
  knee: 3.242181794
  mean: 9.639482735
rmse_abs:
  ankle_deg: 17.51968644
  grf_x_bw: 0.3300765755
  grf_y_bw: 0.9710291608
  hip_deg: 6.970169463
  knee_deg: 23.39143993
muscles:
  BF: {energy_j: 21.2906549, peak_stress_n_per_cm2: 13.5462815, peak_sec_strain: 0.02327769876}
  GAS: {energy_j: 37.79975946, peak_stress_n_per_cm2: 10.72261202, peak_sec_strain: 0.02071000914}
  GLU: {energy_j: 29.33637896, peak_stress_n_per_cm2: 10.12620524, peak_sec_strain: 0.02012580425}
  HAM: {energy_j: 54.83550843, peak_stress_n_per_cm2: 13.01689338, peak_sec_strain: 0.02281831546}
  ILP: {energy_j: 29.15212149, peak_stress_n_per_cm2: 12.97067221, peak_sec_strain: 0.02277777145}
  RF: {energy_j: 11.32359239, peak_stress_n_per_cm2: 6.519708085, peak_sec_strain: 0.01614894129}
  SOL: {energy_j: 21.84127689, peak_stress_n_per_cm2: 10.39469976, peak_sec_strain: 0.02039087931}
  TA: {energy_j: 22.87922233, peak_stress_n_per_cm2: 10.16851499, peak_sec_strain: 0.0201677915}
  VAS: {energy_j: 62.5574321, peak_stress_n_per_cm2: 16.50455474, peak_sec_strain: 0.0256940067}
sim_wall_time_s: 0.038475329
integrator_steps: 228
optimization:
  experiment: "minstress.yaml"
  optimizer: cmaes
  evaluations: 39197
  wall_time_s: 3501.3
  threads: 2
  seed: 21
  best_cost: 0.13101468652723655
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_stress: 0.11446597140163332
    periodicity: 0
    passive_moments: 0.016548715125603235
    failure: 0
