# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2646422249
target_time_s: 0.2646422249
speed_m_per_s: 5.234239935
stride_length_m: 2.770401804
stride_frequency_hz: 1.889343245
stance_fraction: 0.2315735202
flight_fraction: 0.5368529597
toe_off_fraction: 0.3222021768
metabolic_power_w_per_kg: 1.89
cot_j_per_m_kg: 0.3610839441
muscle_energy_step_j: 0
peak_vgrf_bw: 7.552877086
impact_peak_bw: 0.4758554493
impact_peak_distinct: true
loading_rate_bw_per_s: 93.72378649
knee_flexion_heelstrike_deg: 3.235483603
knee_flexion_stance_max_deg: 3.235483603
knee_flexion_swing_max_deg: 90.12855139
knee_rom_stance_deg: 25.55160301
knee_rom_swing_deg: 91.04151131
external_work_j_per_m_kg: 1.15759198
com_vertical_excursion_m: 0.1132844113
com_vertical_velocity_change_m_per_s: -0.2578205525
com_height_change_m: 0.08748906039
peak_knee_contact_bw: 6.889910074
periodicity:
  ok: false
  eps_theta: 508.8027755
  eps_omega: 0
  angle_error_deg:
    trunk: -1.344238534
    thigh_r: 0.5345369334
    shank_r: 0.2000165666
    foot_r: -0.5485676871
    toes_r: -0.3861555479
    thigh_l: 1.651181073
    shank_l: 18.31327263
    foot_l: -9.337870878
    toes_l: -9.28606421
  velocity_error_deg_per_s:
    trunk: 11.13301046
    thigh_r: 7.364315876
    shank_r: 7.958985303
    foot_r: 5.564409891
    toes_r: 0.4289176481
    thigh_l: -2.545742628
    shank_l: -12.57246721
    foot_l: 11.80139941
    toes_l: 7.008465412
criteria:
  min_act: 0
  min_stress: 0
  min_cot: 0
  max_speed: -5.234239935
  passive_moment_integral: 1665.397369
  grf_impulse_imbalance: 0.6899540508
muscles:
sim_wall_time_s: 0.008144663
integrator_steps: 186
optimization:
  experiment: "studies/study2/removal_steady.yaml"
  variant: "torque_driven"
  optimizer: cmaes
  decision_variables: 140
  evaluations: 174925
  wall_time_s: 1500.15
  threads: 1
  ranks: 1
  seed: 43
  best_cost: 1029.1874281816997
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.791627566150388
    grf_impulse: 13.199081016520333
    periodicity: 1017.6055510437434
    passive_moments: 0.17442368758628021
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 5.5350024535837452, of_upper: 0.79071463622624927, fired: false}
  repeats: 0
  final: attempt_0
