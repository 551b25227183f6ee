# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2569178465
target_time_s: 0.2569178465
speed_m_per_s: 5.190270063
stride_length_m: 2.666946015
stride_frequency_hz: 1.946147404
stance_fraction: 0.5067785291
flight_fraction: 0.05634118037
toe_off_fraction: 0.3321234927
metabolic_power_w_per_kg: 1.89
cot_j_per_m_kg: 0.3641429014
muscle_energy_step_j: 0
peak_vgrf_bw: 5.777872703
impact_peak_bw: 0.9426103773
impact_peak_distinct: true
loading_rate_bw_per_s: 938.5913697
knee_flexion_heelstrike_deg: -0.4727413453
knee_flexion_stance_max_deg: 11.15518713
knee_flexion_swing_max_deg: 56.7624144
knee_rom_stance_deg: 33.58007841
knee_rom_swing_deg: 69.6148301
external_work_j_per_m_kg: 2.031338659
com_vertical_excursion_m: 0.1099491531
peak_knee_contact_bw: 4.920947086
periodicity:
  ok: false
  eps_theta: 22075.15842
  eps_omega: 1374.113727
  angle_error_deg:
    trunk: 0.7682609231
    thigh_r: 2.575925367
    shank_r: -30.65187053
    foot_r: -98.19801247
    toes_r: -98.91032695
    thigh_l: -13.9743204
    shank_l: 38.9132007
    foot_l: -2.587479817
    toes_l: -2.693421537
  velocity_error_deg_per_s:
    trunk: -11.15321045
    thigh_r: -8.675962159
    shank_r: 13.19393857
    foot_r: -14.18764635
    toes_r: -37.06904001
    thigh_l: -5.613706839
    shank_l: -11.08729456
    foot_l: -1.245515466
    toes_l: -11.78397001
criteria:
  min_act: 0
  min_stress: 0
  min_cot: 0
  max_speed: -5.190270063
  passive_moment_integral: 3001.983397
  grf_impulse_imbalance: 0.2177587224
muscles:
sim_wall_time_s: 0.012918398
integrator_steps: 224
optimization:
  experiment: "studies/study2/removal.yaml"
  variant: "torque_driven"
  optimizer: cmaes
  decision_variables: 140
  evaluations: 14365
  wall_time_s: 321.992
  threads: 1
  ranks: 1
  seed: 43
  best_cost: 46942.007221753367
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.7765771223872384
    grf_impulse: 3.755174447321195
    periodicity: 46939.714214772262
    passive_moments: 0.31440965617409222
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 5.61635792116705, of_upper: 0.62403976901856106, fired: false}
  repeats: 0
  final: attempt_0
