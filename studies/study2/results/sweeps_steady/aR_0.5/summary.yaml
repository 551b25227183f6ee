# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.260330809
target_time_s: 0.260330809
speed_m_per_s: 5.357194981
stride_length_m: 2.789285807
stride_frequency_hz: 1.92063322
stance_fraction: 0.2976081725
flight_fraction: 0.403022501
toe_off_fraction: 0.3341255117
metabolic_power_w_per_kg: 25.13806679
cot_j_per_m_kg: 4.692393479
muscle_energy_step_j: 369.1834702
peak_vgrf_bw: 4.845164023
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -2.241024961
knee_flexion_stance_max_deg: 5.6235879
knee_flexion_swing_max_deg: 99.75688233
knee_rom_stance_deg: 20.25214104
knee_rom_swing_deg: 101.998885
external_work_j_per_m_kg: 0.9844576895
com_vertical_excursion_m: 0.02260875817
com_vertical_velocity_change_m_per_s: -0.7359205553
com_height_change_m: -0.01908229355
peak_knee_contact_bw: 10.47510029
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.999064441
    thigh_r: 1.99821232
    shank_r: 1.999190064
    foot_r: -1.996914109
    toes_r: -1.941460484
    thigh_l: 0.2180546096
    shank_l: 1.350736372
    foot_l: 1.260877163
    toes_l: 1.211377671
  velocity_error_deg_per_s:
    trunk: 14.9242995
    thigh_r: 14.96824871
    shank_r: 10.84576626
    foot_r: 9.778698681
    toes_r: 14.95148398
    thigh_l: 12.93734158
    shank_l: 12.83715397
    foot_l: 6.903608774
    toes_l: 6.24939813
criteria:
  min_act: 4.669413434
  min_stress: 3078.753703
  min_cot: 4.339596912
  max_speed: -5.357194981
  passive_moment_integral: 356.3290897
  grf_impulse_imbalance: 0.02999892012
muscles:
  BF: {energy_j: 24.89631215, peak_stress_n_per_cm2: 23.91492318, peak_sec_strain: 0.03092889642}
  GAS: {energy_j: 39.20673572, peak_stress_n_per_cm2: 35.52588925, peak_sec_strain: 0.03769662519}
  GLU: {energy_j: 45.68490144, peak_stress_n_per_cm2: 27.2392002, peak_sec_strain: 0.03300860506}
  HAM: {energy_j: 66.74114839, peak_stress_n_per_cm2: 29.96536416, peak_sec_strain: 0.03462101323}
  ILP: {energy_j: 41.87961426, peak_stress_n_per_cm2: 33.19319094, peak_sec_strain: 0.03643799717}
  RF: {energy_j: 21.20398824, peak_stress_n_per_cm2: 29.3918635, peak_sec_strain: 0.03428811077}
  SOL: {energy_j: 22.71913757, peak_stress_n_per_cm2: 18.47099154, peak_sec_strain: 0.02718160449}
  TA: {energy_j: 37.92134781, peak_stress_n_per_cm2: 19.57054525, peak_sec_strain: 0.02797895298}
  VAS: {energy_j: 68.93028463, peak_stress_n_per_cm2: 13.76934383, peak_sec_strain: 0.02346856948}
sim_wall_time_s: 0.006951387
integrator_steps: 133
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "aR_0.5"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 431073
  wall_time_s: 3550.83
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.7963940767330069
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.8337138389573455
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.03731976222433861
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 5.4540554228774845, of_upper: 0.77915077469678351, fired: false}
  repeats: 0
  final: attempt_0
