# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.36
target_time_s: 0.36
speed_m_per_s: 3.304271723
stride_length_m: 2.37907564
stride_frequency_hz: 1.388888889
stance_fraction: 0.3667106326
flight_fraction: 0.2665787349
toe_off_fraction: 0.3200401604
metabolic_power_w_per_kg: 24.71782283
cot_j_per_m_kg: 7.480566038
muscle_energy_step_j: 501.2989893
peak_vgrf_bw: 2.257138591
impact_peak_bw: 1.960951731
impact_peak_distinct: true
loading_rate_bw_per_s: 118.1088914
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 45.37862616
knee_flexion_swing_max_deg: 99.13325195
knee_rom_stance_deg: 32.04932616
knee_rom_swing_deg: 85.28979346
external_work_j_per_m_kg: 0.8412600704
com_vertical_excursion_m: 0.0468874865
peak_knee_contact_bw: 13.78102976
periodicity:
  ok: false
  eps_theta: 17804.36135
  eps_omega: 0
  angle_error_deg:
    trunk: -24.00912675
    thigh_r: -36.70052292
    shank_r: -63.72624395
    foot_r: -73.72329209
    toes_r: -73.73703445
    thigh_l: -29.53674917
    shank_l: -4.896123179
    foot_l: 5.071776708
    toes_l: 5.056885242
  velocity_error_deg_per_s:
    trunk: -6.560065573
    thigh_r: 8.846318925
    shank_r: -7.131845013
    foot_r: -1.910924743
    toes_r: -0.1329795465
    thigh_l: 2.314574329
    shank_l: -8.132548902
    foot_l: -18.08755879
    toes_l: -18.07194834
criteria:
  min_act: 5.072483383
  min_stress: 4624.292301
  min_cot: 6.90857918
  max_speed: -3.304271723
  passive_moment_integral: 79.51845217
  grf_impulse_imbalance: 0.4364752736
reference: "data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.9544592
  grf_x: 2.565697072
  grf_y: 3.742070152
  hip: 1.195645998
  knee: 1.632787816
  mean: 2.218132047
rmse_abs:
  ankle_deg: 7.901495297
  grf_x_bw: 0.04451213037
  grf_y_bw: 0.1752842678
  hip_deg: 9.625126314
  knee_deg: 11.78010998
muscles:
  BF: {energy_j: 37.49287134, peak_stress_n_per_cm2: 31.98920332, peak_sec_strain: 0.0357710516}
  GAS: {energy_j: 42.90531705, peak_stress_n_per_cm2: 25.41028066, peak_sec_strain: 0.0318812049}
  GLU: {energy_j: 67.51541683, peak_stress_n_per_cm2: 28.89970098, peak_sec_strain: 0.03399982362}
  HAM: {energy_j: 83.37423628, peak_stress_n_per_cm2: 29.81116152, peak_sec_strain: 0.03453181809}
  ILP: {energy_j: 60.81071543, peak_stress_n_per_cm2: 29.0249546, peak_sec_strain: 0.03407342342}
  RF: {energy_j: 29.95470275, peak_stress_n_per_cm2: 26.97536912, peak_sec_strain: 0.03284836013}
  SOL: {energy_j: 38.93301349, peak_stress_n_per_cm2: 29.89295676, peak_sec_strain: 0.03457915906}
  TA: {energy_j: 49.68858841, peak_stress_n_per_cm2: 26.5038663, peak_sec_strain: 0.03256001616}
  VAS: {energy_j: 90.62412777, peak_stress_n_per_cm2: 33.47871474, peak_sec_strain: 0.0365943789}
sim_wall_time_s: 0.071878915
integrator_steps: 179
optimization:
  experiment: "studies/study1/tracking.yaml"
  optimizer: cmaes
  evaluations: 6289
  wall_time_s: 3002.16
  threads: 2
  seed: 1
  best_cost: 0.07337099145547038
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    tracking: 0.053876825200831112
    periodicity: 0.014379921208842792
    passive_moments: 0.0051142450457964837
    failure: 0
