# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2602254006
target_time_s: 0.2602254006
speed_m_per_s: 4.41452446
stride_length_m: 2.297542793
stride_frequency_hz: 1.921411203
stance_fraction: 0.3285391
flight_fraction: 0.341076024
toe_off_fraction: 0.3663935423
metabolic_power_w_per_kg: 24.31977591
cot_j_per_m_kg: 5.509036394
muscle_energy_step_j: 356.0446428
peak_vgrf_bw: 3.571010667
impact_peak_bw: 3.571010667
impact_peak_distinct: true
loading_rate_bw_per_s: 291.1531322
knee_flexion_heelstrike_deg: 4.938652269
knee_flexion_stance_max_deg: 8.691987487
knee_flexion_swing_max_deg: 92.78192296
knee_rom_stance_deg: 26.03720456
knee_rom_swing_deg: 84.30760982
external_work_j_per_m_kg: 0.9743036739
com_vertical_excursion_m: 0.02020968542
com_vertical_velocity_change_m_per_s: -0.6144964767
com_height_change_m: -0.01651005794
peak_knee_contact_bw: 8.79435097
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.971599419
    thigh_r: 1.980779596
    shank_r: -1.554881269
    foot_r: -1.824783336
    toes_r: -1.783188688
    thigh_l: -1.639983221
    shank_l: 1.96167545
    foot_l: -1.934374964
    toes_l: -1.992485115
  velocity_error_deg_per_s:
    trunk: 12.15494873
    thigh_r: 10.25601931
    shank_r: 13.26466185
    foot_r: 7.570872429
    toes_r: 14.3033466
    thigh_l: -12.85420845
    shank_l: -3.867926389
    foot_l: -12.12241907
    toes_l: -12.73269845
criteria:
  min_act: 4.086891513
  min_stress: 4295.47436
  min_cot: 5.08090421
  max_speed: -4.41452446
  passive_moment_integral: 720.8616252
  grf_impulse_imbalance: 0.028347168
muscles:
  BF: {energy_j: 26.24689517, peak_stress_n_per_cm2: 28.58366989, peak_sec_strain: 0.03381341107}
  GAS: {energy_j: 41.87714698, peak_stress_n_per_cm2: 33.49847491, peak_sec_strain: 0.0366051725}
  GLU: {energy_j: 38.75093374, peak_stress_n_per_cm2: 25.02283421, peak_sec_strain: 0.03163721493}
  HAM: {energy_j: 57.90701427, peak_stress_n_per_cm2: 36.01541147, peak_sec_strain: 0.03795545361}
  ILP: {energy_j: 37.54756548, peak_stress_n_per_cm2: 33.08894203, peak_sec_strain: 0.03638073222}
  RF: {energy_j: 24.11155152, peak_stress_n_per_cm2: 37.60606928, peak_sec_strain: 0.03878456848}
  SOL: {energy_j: 23.9463418, peak_stress_n_per_cm2: 18.88222755, peak_sec_strain: 0.02748252214}
  TA: {energy_j: 32.060544, peak_stress_n_per_cm2: 35.49546304, peak_sec_strain: 0.03768047326}
  VAS: {energy_j: 73.59664987, peak_stress_n_per_cm2: 21.53084096, peak_sec_strain: 0.02934678242}
sim_wall_time_s: 0.00752598
integrator_steps: 143
optimization:
  experiment: "studies/study2/removal_steady.yaml"
  variant: "no_fl"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 168303
  wall_time_s: 1500.48
  threads: 1
  ranks: 1
  seed: 43
  best_cost: -1.4355485184603127
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.5110472223985001
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.075498703938187403
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 4.6377880897743697, of_upper: 0.66254115568205285, fired: false}
  repeats: 0
  final: attempt_0
