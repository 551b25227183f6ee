# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.36
target_time_s: 0.36
speed_m_per_s: 3.200336411
stride_length_m: 2.304242216
stride_frequency_hz: 1.388888889
stance_fraction: 0.3470446476
flight_fraction: 0.3062008188
toe_off_fraction: 0.3262080585
metabolic_power_w_per_kg: 25.53247865
cot_j_per_m_kg: 7.978060858
muscle_energy_step_j: 519.1888312
peak_vgrf_bw: 2.345700807
impact_peak_bw: 1.967485031
impact_peak_distinct: true
loading_rate_bw_per_s: 111.8358687
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 44.52328215
knee_flexion_swing_max_deg: 98.02854026
knee_rom_stance_deg: 31.19398215
knee_rom_swing_deg: 83.78972399
external_work_j_per_m_kg: 0.9222324529
com_vertical_excursion_m: 0.05842128237
peak_knee_contact_bw: 13.89024821
periodicity:
  ok: false
  eps_theta: 11900.70192
  eps_omega: 565.9917634
  angle_error_deg:
    trunk: -24.8809427
    thigh_r: -39.78898853
    shank_r: -55.11893461
    foot_r: -54.9800424
    toes_r: -54.94652386
    thigh_l: -21.94869524
    shank_l: -1.781221414
    foot_l: 8.275141753
    toes_l: 8.260224401
  velocity_error_deg_per_s:
    trunk: -23.7905814
    thigh_r: 5.333846882
    shank_r: -14.78900651
    foot_r: -8.833433665
    toes_r: -7.762945129
    thigh_l: -2.713306201
    shank_l: -8.16721896
    foot_l: -10.31278108
    toes_l: -10.57607254
criteria:
  min_act: 4.977793114
  min_stress: 4681.649945
  min_cot: 7.387497943
  max_speed: -3.200336411
  passive_moment_integral: 74.92693673
  grf_impulse_imbalance: 0.1308613503
reference: "data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.402665159
  grf_x: 1.683500189
  grf_y: 3.020841927
  hip: 1.320870409
  knee: 1.236344923
  mean: 1.732844522
rmse_abs:
  ankle_deg: 5.670700191
  grf_x_bw: 0.02920694759
  grf_y_bw: 0.1415008388
  hip_deg: 10.63320126
  knee_deg: 8.91988477
muscles:
  BF: {energy_j: 33.86951973, peak_stress_n_per_cm2: 35.95536117, peak_sec_strain: 0.03792379325}
  GAS: {energy_j: 45.00503233, peak_stress_n_per_cm2: 24.74744806, peak_sec_strain: 0.03146264325}
  GLU: {energy_j: 59.88608772, peak_stress_n_per_cm2: 28.71860299, peak_sec_strain: 0.03389312784}
  HAM: {energy_j: 78.95475685, peak_stress_n_per_cm2: 25.91071592, peak_sec_strain: 0.03219361164}
  ILP: {energy_j: 65.8904855, peak_stress_n_per_cm2: 32.07615195, peak_sec_strain: 0.03581963258}
  RF: {energy_j: 27.89893269, peak_stress_n_per_cm2: 27.83739495, peak_sec_strain: 0.0333690844}
  SOL: {energy_j: 37.92182012, peak_stress_n_per_cm2: 29.62810629, peak_sec_strain: 0.03442563362}
  TA: {energy_j: 61.91645503, peak_stress_n_per_cm2: 28.54411544, peak_sec_strain: 0.03379000766}
  VAS: {energy_j: 107.8457413, peak_stress_n_per_cm2: 33.56596172, peak_sec_strain: 0.03664203133}
sim_wall_time_s: 0.054849617
integrator_steps: 180
optimization:
  experiment: "studies/study1/tracking_stage2.yaml"
  optimizer: cmaes
  evaluations: 7201
  wall_time_s: 3309.24
  threads: 2
  seed: 2
  best_cost: 1.2864521984281478
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    tracking: 0.57609706600433619
    periodicity: 0.70091438817088325
    passive_moments: 0.0094407442529283875
    failure: 0
