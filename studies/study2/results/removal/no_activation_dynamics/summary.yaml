# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2595905548
target_time_s: 0.2595905548
speed_m_per_s: 4.657969014
stride_length_m: 2.418329521
stride_frequency_hz: 1.92611014
stance_fraction: 0.268669149
flight_fraction: 0.4610289847
toe_off_fraction: 0.2860747655
metabolic_power_w_per_kg: 19.44615863
cot_j_per_m_kg: 4.174814941
muscle_energy_step_j: 278.0021906
peak_vgrf_bw: 4.105304686
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -5.362484566
knee_flexion_stance_max_deg: 15.6912252
knee_flexion_swing_max_deg: 67.06765982
knee_rom_stance_deg: 28.28712905
knee_rom_swing_deg: 73.5205517
external_work_j_per_m_kg: 0.8390940704
com_vertical_excursion_m: 0.03698829456
peak_knee_contact_bw: 9.279063438
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.57925924
    thigh_r: 1.786791374
    shank_r: 0.4398201676
    foot_r: -1.189849696
    toes_r: -1.163509643
    thigh_l: 1.581750668
    shank_l: 1.213527507
    foot_l: 1.545423371
    toes_l: 1.480572503
  velocity_error_deg_per_s:
    trunk: 13.81743036
    thigh_r: 12.91546961
    shank_r: 12.0172076
    foot_r: -13.98474022
    toes_r: -9.104396324
    thigh_l: 9.515581722
    shank_l: 9.454170571
    foot_l: 3.241895987
    toes_l: 3.870294574
criteria:
  min_act: 4.425963187
  min_stress: 3380.309972
  min_cot: 3.7690587
  max_speed: -4.657969014
  passive_moment_integral: 264.1450205
  grf_impulse_imbalance: 0.3614563547
muscles:
  BF: {energy_j: 17.06697338, peak_stress_n_per_cm2: 34.07496018, peak_sec_strain: 0.03691874921}
  GAS: {energy_j: 33.1080641, peak_stress_n_per_cm2: 40.26822982, peak_sec_strain: 0.04013389022}
  GLU: {energy_j: 28.22046335, peak_stress_n_per_cm2: 39.37528388, peak_sec_strain: 0.03968641273}
  HAM: {energy_j: 51.60281012, peak_stress_n_per_cm2: 38.885559, peak_sec_strain: 0.03943884329}
  ILP: {energy_j: 30.82140414, peak_stress_n_per_cm2: 47.85078487, peak_sec_strain: 0.04374964363}
  RF: {energy_j: 19.97444173, peak_stress_n_per_cm2: 37.27127205, peak_sec_strain: 0.0386115382}
  SOL: {energy_j: 18.36716501, peak_stress_n_per_cm2: 22.056155, peak_sec_strain: 0.02970262951}
  TA: {energy_j: 35.3603578, peak_stress_n_per_cm2: 24.27828235, peak_sec_strain: 0.03116296916}
  VAS: {energy_j: 43.48051095, peak_stress_n_per_cm2: 14.26188309, peak_sec_strain: 0.0238838005}
sim_wall_time_s: 0.010519121
integrator_steps: 135
optimization:
  experiment: "studies/study2/removal.yaml"
  variant: "no_activation_dynamics"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 85026
  wall_time_s: 852.91
  threads: 1
  ranks: 1
  seed: 43
  best_cost: 5.0624162135099846
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.5943758391629905
    grf_impulse: 6.6291270945135272
    periodicity: 0
    passive_moments: 0.027664958159447389
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 5.0065850248555659, of_upper: 0.55628722498395178, fired: false}
  repeats: 0
  final: attempt_0
