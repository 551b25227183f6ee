# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2683850165
target_time_s: 0.2683850165
speed_m_per_s: 3.741240414
stride_length_m: 2.00818574
stride_frequency_hz: 1.86299521
stance_fraction: 0.3256089859
flight_fraction: 0.3472475042
toe_off_fraction: 0.3604398531
metabolic_power_w_per_kg: 20.96538753
cot_j_per_m_kg: 5.603860008
muscle_energy_step_j: 312.29244
peak_vgrf_bw: 3.480001468
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 7.24022155
knee_flexion_stance_max_deg: 10.54835243
knee_flexion_swing_max_deg: 84.89804759
knee_rom_stance_deg: 20.58624534
knee_rom_swing_deg: 77.40697792
external_work_j_per_m_kg: 0.8436626495
com_vertical_excursion_m: 0.02584063135
peak_knee_contact_bw: 8.965939604
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.096654675
    thigh_r: 1.787108419
    shank_r: 1.536260292
    foot_r: -1.637934078
    toes_r: -1.587099822
    thigh_l: -1.480596559
    shank_l: 1.458838137
    foot_l: 1.57277527
    toes_l: 1.519560568
  velocity_error_deg_per_s:
    trunk: 14.09406233
    thigh_r: 13.10727403
    shank_r: 11.3215443
    foot_r: -2.39083657
    toes_r: 2.426260442
    thigh_l: 11.93588828
    shank_l: 9.075212091
    foot_l: 8.622080061
    toes_l: 8.036014044
criteria:
  min_act: 4.441618893
  min_stress: 2826.237805
  min_cot: 5.098679963
  max_speed: -3.741240414
  passive_moment_integral: 149.814598
  grf_impulse_imbalance: 0.1114263201
muscles:
  BF: {energy_j: 22.51718543, peak_stress_n_per_cm2: 27.19028962, peak_sec_strain: 0.03297895467}
  GAS: {energy_j: 33.84459626, peak_stress_n_per_cm2: 33.0238248, peak_sec_strain: 0.03634491618}
  GLU: {energy_j: 36.66805715, peak_stress_n_per_cm2: 25.18422267, peak_sec_strain: 0.03173907539}
  HAM: {energy_j: 53.89267315, peak_stress_n_per_cm2: 31.34018991, peak_sec_strain: 0.03540632097}
  ILP: {energy_j: 36.97370692, peak_stress_n_per_cm2: 30.31005733, peak_sec_strain: 0.03481956767}
  RF: {energy_j: 20.95098228, peak_stress_n_per_cm2: 24.61004569, peak_sec_strain: 0.03137517851}
  SOL: {energy_j: 18.18100766, peak_stress_n_per_cm2: 19.25328238, peak_sec_strain: 0.02775123861}
  TA: {energy_j: 27.85162587, peak_stress_n_per_cm2: 19.06653252, peak_sec_strain: 0.02761632294}
  VAS: {energy_j: 61.41260532, peak_stress_n_per_cm2: 17.01973032, peak_sec_strain: 0.0260919377}
sim_wall_time_s: 0.010318542
integrator_steps: 137
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "vmax_10"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 55880
  wall_time_s: 560.57
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 0.36362820112893246
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2805888802368299
    grf_impulse: 1.6285264028974038
    periodicity: 0
    passive_moments: 0.01569067846835857
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 4.0014254084345744, of_upper: 0.44460282315939714, fired: false}
  repeats: 0
  final: attempt_0
