# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.36
target_time_s: 0.36
speed_m_per_s: 3.104507776
stride_length_m: 2.235245598
stride_frequency_hz: 1.388888889
stance_fraction: 0.326517485
flight_fraction: 0.3477470619
toe_off_fraction: 0.3281246863
metabolic_power_w_per_kg: 25.89416914
cot_j_per_m_kg: 8.34082921
muscle_energy_step_j: 527.1315543
peak_vgrf_bw: 2.526160515
impact_peak_bw: 2.118992533
impact_peak_distinct: true
loading_rate_bw_per_s: 98.63256346
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 44.01340215
knee_flexion_swing_max_deg: 101.2926546
knee_rom_stance_deg: 30.68410215
knee_rom_swing_deg: 86.31930937
external_work_j_per_m_kg: 1.189960614
com_vertical_excursion_m: 0.06851577175
peak_knee_contact_bw: 14.56392873
periodicity:
  ok: false
  eps_theta: 18.90763235
  eps_omega: 2369.608999
  angle_error_deg:
    trunk: -2.740259701
    thigh_r: 1.759396969
    shank_r: -1.744671799
    foot_r: 2.826094632
    toes_r: 2.835122635
    thigh_l: -2.823385172
    shank_l: -2.836138596
    foot_l: 3.083434926
    toes_l: 3.065951958
  velocity_error_deg_per_s:
    trunk: -20.69654714
    thigh_r: 15.59558139
    shank_r: 13.98534648
    foot_r: 30.23577692
    toes_r: 32.04777262
    thigh_l: 17.45484187
    shank_l: 4.634943386
    foot_l: 10.02579436
    toes_l: 9.814437973
criteria:
  min_act: 4.79672833
  min_stress: 3837.013826
  min_cot: 7.732037048
  max_speed: -3.104507776
  passive_moment_integral: 110.5602005
  grf_impulse_imbalance: 0.02209940081
reference: "data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 0.7790869387
  grf_x: 1.266126596
  grf_y: 1.948762643
  hip: 0.611336428
  knee: 0.3221400785
  mean: 0.985490537
rmse_abs:
  ankle_deg: 3.149695723
  grf_x_bw: 0.02196595722
  grf_y_bw: 0.09128301161
  hip_deg: 4.921348251
  knee_deg: 2.324151073
muscles:
  BF: {energy_j: 34.46806396, peak_stress_n_per_cm2: 33.33078689, peak_sec_strain: 0.03651344155}
  GAS: {energy_j: 50.50730702, peak_stress_n_per_cm2: 30.29773464, peak_sec_strain: 0.03481248885}
  GLU: {energy_j: 62.24211492, peak_stress_n_per_cm2: 30.02812593, peak_sec_strain: 0.0346572508}
  HAM: {energy_j: 82.48239425, peak_stress_n_per_cm2: 26.29444266, peak_sec_strain: 0.03243112249}
  ILP: {energy_j: 71.78014388, peak_stress_n_per_cm2: 35.08122567, peak_sec_strain: 0.03745996565}
  RF: {energy_j: 25.8484691, peak_stress_n_per_cm2: 30.75978535, peak_sec_strain: 0.03507693564}
  SOL: {energy_j: 32.77973881, peak_stress_n_per_cm2: 28.59001379, peak_sec_strain: 0.03381716356}
  TA: {energy_j: 61.77977781, peak_stress_n_per_cm2: 27.48734473, peak_sec_strain: 0.03315861561}
  VAS: {energy_j: 105.2435445, peak_stress_n_per_cm2: 34.67315811, peak_sec_strain: 0.03724145957}
sim_wall_time_s: 0.04176035
integrator_steps: 170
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
