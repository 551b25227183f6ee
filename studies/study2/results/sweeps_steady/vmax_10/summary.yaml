# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.26209671
target_time_s: 0.26209671
speed_m_per_s: 4.711342887
stride_length_m: 2.469654941
stride_frequency_hz: 1.907692775
stance_fraction: 0.3173234423
flight_fraction: 0.363567584
toe_off_fraction: 0.3433306851
metabolic_power_w_per_kg: 21.82307219
cot_j_per_m_kg: 4.632028004
muscle_energy_step_j: 318.6879511
peak_vgrf_bw: 3.953337115
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 3.349433462
knee_flexion_stance_max_deg: 6.989884528
knee_flexion_swing_max_deg: 95.07348748
knee_rom_stance_deg: 21.48638702
knee_rom_swing_deg: 91.72459648
external_work_j_per_m_kg: 0.9147625801
com_vertical_excursion_m: 0.02288326787
com_vertical_velocity_change_m_per_s: -0.733236402
com_height_change_m: -0.01929719212
peak_knee_contact_bw: 8.772416602
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.998387743
    thigh_r: 1.99785453
    shank_r: 1.998396994
    foot_r: -1.995352214
    toes_r: -1.939993077
    thigh_l: -1.000773144
    shank_l: 1.99485646
    foot_l: -1.103038992
    toes_l: -1.150685193
  velocity_error_deg_per_s:
    trunk: 14.96920378
    thigh_r: 14.89818585
    shank_r: 14.70832304
    foot_r: -0.3307616849
    toes_r: 4.01557719
    thigh_l: 7.530331616
    shank_l: -14.68792479
    foot_l: 3.511391237
    toes_l: 3.030670388
criteria:
  min_act: 4.820204348
  min_stress: 2786.436318
  min_cot: 4.230868495
  max_speed: -4.711342887
  passive_moment_integral: 318.3542991
  grf_impulse_imbalance: 0.02999587581
muscles:
  BF: {energy_j: 22.55710201, peak_stress_n_per_cm2: 26.42383048, peak_sec_strain: 0.03251081619}
  GAS: {energy_j: 32.47445841, peak_stress_n_per_cm2: 32.69694385, peak_sec_strain: 0.03616459248}
  GLU: {energy_j: 44.16786426, peak_stress_n_per_cm2: 30.26782817, peak_sec_strain: 0.03479530323}
  HAM: {energy_j: 56.10067906, peak_stress_n_per_cm2: 33.758949, peak_sec_strain: 0.03674721487}
  ILP: {energy_j: 37.45500247, peak_stress_n_per_cm2: 35.45557994, peak_sec_strain: 0.03765930426}
  RF: {energy_j: 20.13761821, peak_stress_n_per_cm2: 28.13360066, peak_sec_strain: 0.03354614771}
  SOL: {energy_j: 18.50396194, peak_stress_n_per_cm2: 15.88887971, peak_sec_strain: 0.02521021144}
  TA: {energy_j: 26.38622939, peak_stress_n_per_cm2: 19.24483461, peak_sec_strain: 0.02774513521}
  VAS: {energy_j: 60.90503535, peak_stress_n_per_cm2: 16.66374029, peak_sec_strain: 0.02581762211}
sim_wall_time_s: 0.007399962
integrator_steps: 137
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_10"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 352717
  wall_time_s: 3551.01
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.5793026663004084
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.6126451777222579
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.033342511421849415
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 4.9089919098374786, of_upper: 0.70128455854821126, fired: false}
  repeats: 0
  final: attempt_0
