# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2687687452
target_time_s: 0.2687687452
speed_m_per_s: 3.801914193
stride_length_m: 2.043671415
stride_frequency_hz: 1.860335358
stance_fraction: 0.3231021595
flight_fraction: 0.352154142
toe_off_fraction: 0.3701718066
metabolic_power_w_per_kg: 22.21033101
cot_j_per_m_kg: 5.84188119
muscle_energy_step_j: 333.149662
peak_vgrf_bw: 3.490142319
impact_peak_bw: 3.490142319
impact_peak_distinct: true
loading_rate_bw_per_s: 216.1454732
knee_flexion_heelstrike_deg: 0.125721581
knee_flexion_stance_max_deg: 9.676181
knee_flexion_swing_max_deg: 90.9911373
knee_rom_stance_deg: 25.85857956
knee_rom_swing_deg: 90.54526601
external_work_j_per_m_kg: 0.9543691743
com_vertical_excursion_m: 0.02353996187
peak_knee_contact_bw: 8.984054947
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 1.987415411
    thigh_r: 1.478628815
    shank_r: 1.158479104
    foot_r: -0.2214080269
    toes_r: -0.1624126783
    thigh_l: 0.7005577864
    shank_l: 0.9856466248
    foot_l: 1.220680725
    toes_l: 1.159722119
  velocity_error_deg_per_s:
    trunk: 12.87177677
    thigh_r: 9.643819776
    shank_r: 10.87667602
    foot_r: -10.8923272
    toes_r: -7.829249973
    thigh_l: 12.13935181
    shank_l: 10.72519088
    foot_l: 3.435071791
    toes_l: 2.809148165
criteria:
  min_act: 4.509284811
  min_stress: 2960.572496
  min_cot: 5.344763185
  max_speed: -3.801914193
  passive_moment_integral: 489.0302439
  grf_impulse_imbalance: 0.01905109237
muscles:
  BF: {energy_j: 23.33389397, peak_stress_n_per_cm2: 20.62497263, peak_sec_strain: 0.02872279417}
  GAS: {energy_j: 34.59694235, peak_stress_n_per_cm2: 34.75526943, peak_sec_strain: 0.03728553006}
  GLU: {energy_j: 43.05092226, peak_stress_n_per_cm2: 26.08418223, peak_sec_strain: 0.03230119641}
  HAM: {energy_j: 55.45982141, peak_stress_n_per_cm2: 30.74469871, peak_sec_strain: 0.03506833247}
  ILP: {energy_j: 40.57697042, peak_stress_n_per_cm2: 33.57493422, peak_sec_strain: 0.0366469285}
  RF: {energy_j: 23.80148458, peak_stress_n_per_cm2: 22.62562548, peak_sec_strain: 0.03008363374}
  SOL: {energy_j: 18.38700023, peak_stress_n_per_cm2: 17.14044402, peak_sec_strain: 0.02618428442}
  TA: {energy_j: 28.34623858, peak_stress_n_per_cm2: 18.68212541, peak_sec_strain: 0.02733651401}
  VAS: {energy_j: 65.59638823, peak_stress_n_per_cm2: 13.84828776, peak_sec_strain: 0.02353574962}
sim_wall_time_s: 0.011159896
integrator_steps: 145
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "aR_0.3"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 51586
  wall_time_s: 560.796
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.2501388217840042
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.301356903470952
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.05121808168694781
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 4.0063466869224165, of_upper: 0.44514963188026851, fired: false}
  repeats: 0
  final: attempt_0
