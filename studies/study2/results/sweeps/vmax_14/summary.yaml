# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2678561078
target_time_s: 0.2678561078
speed_m_per_s: 3.867056079
stride_length_m: 2.07162918
stride_frequency_hz: 1.86667388
stance_fraction: 0.3458283881
flight_fraction: 0.3066207121
toe_off_fraction: 0.3585622318
metabolic_power_w_per_kg: 21.46040906
cot_j_per_m_kg: 5.549546896
muscle_energy_step_j: 319.7652695
peak_vgrf_bw: 3.660820647
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 3.667320094
knee_flexion_stance_max_deg: 12.32695549
knee_flexion_swing_max_deg: 81.34070849
knee_rom_stance_deg: 24.52067084
knee_rom_swing_deg: 76.34267837
external_work_j_per_m_kg: 0.8364192826
com_vertical_excursion_m: 0.02739614486
peak_knee_contact_bw: 9.598536964
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.954295416
    thigh_r: 1.856887841
    shank_r: 0.5261778151
    foot_r: -1.625959538
    toes_r: -1.579095291
    thigh_l: 1.267872598
    shank_l: 1.52524375
    foot_l: 0.849308542
    toes_l: 0.8156576745
  velocity_error_deg_per_s:
    trunk: 14.04163122
    thigh_r: 14.03156131
    shank_r: 12.53665592
    foot_r: -1.488400218
    toes_r: 2.351303703
    thigh_l: 14.15381766
    shank_l: 7.302028637
    foot_l: -10.66803722
    toes_l: -11.18761444
criteria:
  min_act: 4.101080549
  min_stress: 3199.056435
  min_cot: 5.060803014
  max_speed: -3.867056079
  passive_moment_integral: 215.9878856
  grf_impulse_imbalance: 0.2697868666
muscles:
  BF: {energy_j: 23.68428347, peak_stress_n_per_cm2: 23.87256077, peak_sec_strain: 0.03090149551}
  GAS: {energy_j: 30.97897483, peak_stress_n_per_cm2: 33.09027847, peak_sec_strain: 0.03638146691}
  GLU: {energy_j: 33.14325807, peak_stress_n_per_cm2: 21.16848254, peak_sec_strain: 0.02909878522}
  HAM: {energy_j: 57.55613884, peak_stress_n_per_cm2: 30.50235232, peak_sec_strain: 0.0349298453}
  ILP: {energy_j: 38.65986853, peak_stress_n_per_cm2: 30.35759098, peak_sec_strain: 0.0348468598}
  RF: {energy_j: 22.78837675, peak_stress_n_per_cm2: 20.63495419, peak_sec_strain: 0.02872974314}
  SOL: {energy_j: 14.80979862, peak_stress_n_per_cm2: 18.34592784, peak_sec_strain: 0.02708941468}
  TA: {energy_j: 29.01266761, peak_stress_n_per_cm2: 20.79707116, peak_sec_strain: 0.02884237899}
  VAS: {energy_j: 69.1319028, peak_stress_n_per_cm2: 14.93991363, peak_sec_strain: 0.02444578788}
sim_wall_time_s: 0.011151814
integrator_steps: 144
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "vmax_14"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 60136
  wall_time_s: 560.696
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 3.494704288437728
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.3236543141594199
    grf_impulse: 4.7957373326319352
    periodicity: 0
    passive_moments: 0.022621269965212451
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 4.0044751160980772, of_upper: 0.44494167956645303, fired: false}
  repeats: 0
  final: attempt_0
