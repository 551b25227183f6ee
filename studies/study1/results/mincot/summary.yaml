# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3534817322
target_time_s: 0.3534817322
speed_m_per_s: 3.132686739
stride_length_m: 2.21469507
stride_frequency_hz: 1.414500254
stance_fraction: 0.340693462
flight_fraction: 0.3173077542
toe_off_fraction: 0.3393662046
metabolic_power_w_per_kg: 17.13960888
cot_j_per_m_kg: 5.471216981
muscle_energy_step_j: 328.817948
peak_vgrf_bw: 2.569584544
impact_peak_bw: 2.569584544
impact_peak_distinct: true
loading_rate_bw_per_s: 167.4618068
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 41.26442284
knee_flexion_swing_max_deg: 100.5539575
knee_rom_stance_deg: 27.93512284
knee_rom_swing_deg: 87.28979143
external_work_j_per_m_kg: 1.074924314
com_vertical_excursion_m: 0.05473218482
peak_knee_contact_bw: 11.74460014
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.973470181
    thigh_r: 1.98462981
    shank_r: 1.961017429
    foot_r: -1.940736049
    toes_r: -1.90240817
    thigh_l: 1.023608623
    shank_l: 1.691958227
    foot_l: -1.93529547
    toes_l: -1.961804031
  velocity_error_deg_per_s:
    trunk: 14.80621051
    thigh_r: -3.607271249
    shank_r: 13.34753244
    foot_r: -3.934190363
    toes_r: 1.465857338
    thigh_l: -13.58671894
    shank_l: 13.75478627
    foot_l: -8.670010377
    toes_l: -8.65210968
criteria:
  min_act: 2.139222877
  min_stress: 1632.748546
  min_cot: 4.867900992
  max_speed: -3.132686739
  passive_moment_integral: 79.05591795
  grf_impulse_imbalance: 0.02926608719
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.88344812
  grf_x: 1.698797178
  grf_y: 3.922578243
  hip: 0.8894456193
  knee: 1.007978001
  mean: 1.880449432
rmse_abs:
  ankle_deg: 7.614411426
  grf_x_bw: 0.02947233417
  grf_y_bw: 0.1837395419
  hip_deg: 7.160168186
  knee_deg: 7.272280939
muscles:
  BF: {energy_j: 11.48014402, peak_stress_n_per_cm2: 10.27822905, peak_sec_strain: 0.02027632013}
  GAS: {energy_j: 44.79145958, peak_stress_n_per_cm2: 23.8472632, peak_sec_strain: 0.03088511816}
  GLU: {energy_j: 46.76719188, peak_stress_n_per_cm2: 27.70902685, peak_sec_strain: 0.03329205716}
  HAM: {energy_j: 60.28142041, peak_stress_n_per_cm2: 19.53486952, peak_sec_strain: 0.02795343952}
  ILP: {energy_j: 51.28691841, peak_stress_n_per_cm2: 28.10006079, peak_sec_strain: 0.03352614526}
  RF: {energy_j: 16.07930279, peak_stress_n_per_cm2: 20.38940102, peak_sec_strain: 0.02855829163}
  SOL: {energy_j: 27.96999466, peak_stress_n_per_cm2: 26.2417967, peak_sec_strain: 0.03239863972}
  TA: {energy_j: 29.06441274, peak_stress_n_per_cm2: 14.03842297, peak_sec_strain: 0.02369676864}
  VAS: {energy_j: 41.09710347, peak_stress_n_per_cm2: 29.98339775, peak_sec_strain: 0.0346314295}
sim_wall_time_s: 0.041812588
integrator_steps: 171
optimization:
  experiment: "mincot.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 96254
  wall_time_s: 3502.31
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.71942546951138087
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_cot: 0.71266951251144117
    periodicity: 0
    passive_moments: 0.0067559569999396845
    grf_impulse: 0
    speed_range: 0
    failure: 0
