# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3580861407
target_time_s: 0.3580861407
speed_m_per_s: 3.015556091
stride_length_m: 2.159657685
stride_frequency_hz: 1.396312069
stance_fraction: 0.3355242863
flight_fraction: 0.3277533387
toe_off_fraction: 0.335682062
metabolic_power_w_per_kg: 24.2245166
cot_j_per_m_kg: 8.033183889
muscle_energy_step_j: 487.8585321
peak_vgrf_bw: 2.391663041
impact_peak_bw: 2.220002045
impact_peak_distinct: true
loading_rate_bw_per_s: 138.8418136
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 42.86376561
knee_flexion_swing_max_deg: 101.2051627
knee_rom_stance_deg: 29.53446561
knee_rom_swing_deg: 86.32429792
external_work_j_per_m_kg: 1.134837239
com_vertical_excursion_m: 0.06024398946
peak_knee_contact_bw: 13.82420675
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.806029182
    thigh_r: 1.864118702
    shank_r: -0.7359439447
    foot_r: -1.917053976
    toes_r: -1.901445857
    thigh_l: 0.2701887448
    shank_l: -0.1434322157
    foot_l: 0.5788090977
    toes_l: 0.5531807236
  velocity_error_deg_per_s:
    trunk: -3.833386768
    thigh_r: 13.9160311
    shank_r: 8.191960811
    foot_r: -8.414217881
    toes_r: -3.674624923
    thigh_l: 4.788401997
    shank_l: 2.90431944
    foot_l: 3.478434874
    toes_l: 3.678388904
criteria:
  min_act: 4.45041504
  min_stress: 3723.877095
  min_cot: 7.406433816
  max_speed: -3.015556091
  passive_moment_integral: 80.90399996
  grf_impulse_imbalance: 2.068810237e-06
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.098932811
  grf_x: 1.230614012
  grf_y: 2.89052094
  hip: 0.6711739753
  knee: 0.6354390273
  mean: 1.305336153
rmse_abs:
  ankle_deg: 4.442769868
  grf_x_bw: 0.02134985144
  grf_y_bw: 0.1353964052
  hip_deg: 5.403049317
  knee_deg: 4.584515854
muscles:
  BF: {energy_j: 33.22535183, peak_stress_n_per_cm2: 30.23827636, peak_sec_strain: 0.03477831299}
  GAS: {energy_j: 50.62716033, peak_stress_n_per_cm2: 26.82882457, peak_sec_strain: 0.03275901376}
  GLU: {energy_j: 57.76911047, peak_stress_n_per_cm2: 31.84115999, peak_sec_strain: 0.03568818287}
  HAM: {energy_j: 82.73253594, peak_stress_n_per_cm2: 30.29673032, peak_sec_strain: 0.03481191194}
  ILP: {energy_j: 64.08562315, peak_stress_n_per_cm2: 31.0504256, peak_sec_strain: 0.0352422619}
  RF: {energy_j: 34.71191659, peak_stress_n_per_cm2: 35.40330754, peak_sec_strain: 0.03763153327}
  SOL: {energy_j: 32.22587713, peak_stress_n_per_cm2: 28.36630955, peak_sec_strain: 0.03368460155}
  TA: {energy_j: 47.51688209, peak_stress_n_per_cm2: 24.81295694, peak_sec_strain: 0.03150425742}
  VAS: {energy_j: 84.96407461, peak_stress_n_per_cm2: 30.43584187, peak_sec_strain: 0.03489174207}
sim_wall_time_s: 0.048661672
integrator_steps: 161
optimization:
  experiment: "mincot.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 64904
  wall_time_s: 3502.95
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.98875084425968673
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_cot: 0.98121831327321452
    periodicity: 0
    passive_moments: 0.0074911547817386372
    grf_impulse: 4.1376204733545308e-05
    failure: 0
