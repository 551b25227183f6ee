# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2660368532
target_time_s: 0.2660368532
speed_m_per_s: 4.975886246
stride_length_m: 2.647538237
stride_frequency_hz: 1.87943886
stance_fraction: 0.2954597452
flight_fraction: 0.4073073669
toe_off_fraction: 0.3254600255
metabolic_power_w_per_kg: 23.30288434
cot_j_per_m_kg: 4.683162595
muscle_energy_step_j: 347.4935984
peak_vgrf_bw: 4.342058242
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 0.6082874633
knee_flexion_stance_max_deg: 8.604443313
knee_flexion_swing_max_deg: 95.73121398
knee_rom_stance_deg: 23.83838915
knee_rom_swing_deg: 95.13304972
external_work_j_per_m_kg: 0.9400515181
com_vertical_excursion_m: 0.02734360989
com_vertical_velocity_change_m_per_s: -0.8483062261
com_height_change_m: -0.01860177913
peak_knee_contact_bw: 9.339103584
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.99532225
    thigh_r: 1.979005659
    shank_r: 1.989128855
    foot_r: -1.955792383
    toes_r: -1.883455478
    thigh_l: -1.976798483
    shank_l: -1.338783608
    foot_l: -1.071462946
    toes_l: -1.113519815
  velocity_error_deg_per_s:
    trunk: 14.87609311
    thigh_r: 4.897586268
    shank_r: 13.84632056
    foot_r: 6.480946954
    toes_r: 13.73424058
    thigh_l: 14.70474423
    shank_l: -9.148302706
    foot_l: 14.32851927
    toes_l: 13.6383731
criteria:
  min_act: 4.32209671
  min_stress: 2736.680734
  min_cot: 4.303330761
  max_speed: -4.975886246
  passive_moment_integral: 347.3582421
  grf_impulse_imbalance: 0.02984643921
muscles:
  BF: {energy_j: 23.0569216, peak_stress_n_per_cm2: 22.74552233, peak_sec_strain: 0.0301632368}
  GAS: {energy_j: 33.77512174, peak_stress_n_per_cm2: 29.87835773, peak_sec_strain: 0.03457071459}
  GLU: {energy_j: 40.75492508, peak_stress_n_per_cm2: 25.55057561, peak_sec_strain: 0.03196909483}
  HAM: {energy_j: 64.49389945, peak_stress_n_per_cm2: 34.26571349, peak_sec_strain: 0.0370219992}
  ILP: {energy_j: 42.44254688, peak_stress_n_per_cm2: 34.16193428, peak_sec_strain: 0.0369658947}
  RF: {energy_j: 21.48178502, peak_stress_n_per_cm2: 25.44426453, peak_sec_strain: 0.03190251683}
  SOL: {energy_j: 19.1991525, peak_stress_n_per_cm2: 18.63483536, peak_sec_strain: 0.02730189397}
  TA: {energy_j: 32.54347999, peak_stress_n_per_cm2: 19.6599344, peak_sec_strain: 0.02804277761}
  VAS: {energy_j: 69.74576619, peak_stress_n_per_cm2: 13.96964064, peak_sec_strain: 0.02363864686}
sim_wall_time_s: 0.007754293
integrator_steps: 131
optimization:
  experiment: "studies/study2/sweeps_steady.yaml"
  variant: "vmax_14"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 157188
  wall_time_s: 1500.43
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.6668154932490649
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.7031957029420477
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.036380209692982855
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 5.1175587233349829, of_upper: 0.73107981761928331, fired: false}
  repeats: 0
  final: attempt_0
