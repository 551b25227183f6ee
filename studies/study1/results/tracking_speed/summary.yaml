# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.36
target_time_s: 0.36
speed_m_per_s: 3.205202059
stride_length_m: 2.307745483
stride_frequency_hz: 1.388888889
stance_fraction: 0.4834669407
flight_fraction: 0.03308109137
toe_off_fraction: 0.3323576309
metabolic_power_w_per_kg: 23.28411184
cot_j_per_m_kg: 7.264475503
muscle_energy_step_j: 469.8146961
peak_vgrf_bw: 2.918499198
impact_peak_bw: 2.918499198
impact_peak_distinct: true
loading_rate_bw_per_s: 153.7955249
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 43.75600266
knee_flexion_swing_max_deg: 83.69975888
knee_rom_stance_deg: 30.42670266
knee_rom_swing_deg: 66.26965266
external_work_j_per_m_kg: 0.937015228
com_vertical_excursion_m: 0.0565656828
peak_knee_contact_bw: 13.2009819
periodicity:
  ok: false
  eps_theta: 1721.410702
  eps_omega: 0
  angle_error_deg:
    trunk: -4.279964828
    thigh_r: -15.85279444
    shank_r: -30.44102844
    foot_r: -16.75515518
    toes_r: -13.38702751
    thigh_l: -8.073262547
    shank_l: -2.479861699
    foot_l: -1.879964524
    toes_l: -1.907177025
  velocity_error_deg_per_s:
    trunk: -14.55928915
    thigh_r: 11.46171192
    shank_r: -13.70564444
    foot_r: 4.495678521
    toes_r: 3.034638516
    thigh_l: 11.43368412
    shank_l: 4.350938633
    foot_l: -4.061257757
    toes_l: -3.467722667
criteria:
  min_act: 3.52152386
  min_stress: 2961.885562
  min_cot: 6.67480909
  max_speed: -3.205202059
  passive_moment_integral: 78.97140196
  grf_impulse_imbalance: 1.838997217
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.231531663
  grf_x: 7.175812342
  grf_y: 7.901917201
  hip: 0.5951626603
  knee: 1.41155323
  mean: 3.66319542
rmse_abs:
  ankle_deg: 4.978841025
  grf_x_bw: 0.124492754
  grf_y_bw: 0.3701378421
  hip_deg: 4.79114704
  knee_deg: 10.18396398
muscles:
  BF: {energy_j: 20.35247225, peak_stress_n_per_cm2: 14.44281805, peak_sec_strain: 0.02403565522}
  GAS: {energy_j: 49.36828275, peak_stress_n_per_cm2: 26.43847302, peak_sec_strain: 0.03251982324}
  GLU: {energy_j: 62.49587828, peak_stress_n_per_cm2: 28.15645347, peak_sec_strain: 0.03355976834}
  HAM: {energy_j: 89.65510045, peak_stress_n_per_cm2: 26.09837208, peak_sec_strain: 0.03230998117}
  ILP: {energy_j: 60.81655671, peak_stress_n_per_cm2: 32.26434499, peak_sec_strain: 0.03592455706}
  RF: {energy_j: 26.88768275, peak_stress_n_per_cm2: 26.23584037, peak_sec_strain: 0.03239496266}
  SOL: {energy_j: 27.70037901, peak_stress_n_per_cm2: 25.21795328, peak_sec_strain: 0.03176032253}
  TA: {energy_j: 50.27101883, peak_stress_n_per_cm2: 25.81683605, peak_sec_strain: 0.03213523671}
  VAS: {energy_j: 82.26732504, peak_stress_n_per_cm2: 31.66357267, peak_sec_strain: 0.03558852194}
sim_wall_time_s: 0.044942217
integrator_steps: 190
optimization:
  experiment: "tracking_speed.yaml"
  optimizer: cmaes
  decision_variables: 193
  evaluations: 41743
  wall_time_s: 1173.17
  threads: 2
  ranks: 1
  seed: 9
  best_cost: 3510.0632385785107
  stop_reason: interrupted
  stop_detail: ""
  cost_parts:
    tracking: 16.849497040765893
    min_act: 1.0371580411624823
    target_speed: 0.86905825749626553
    periodicity: 3455.1208321605545
    passive_moments: 0.0067487344363931692
    grf_impulse: 36.179944344095198
    failure: 0
