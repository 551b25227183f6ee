# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2540603978
target_time_s: 0.2540603978
speed_m_per_s: 4.460627916
stride_length_m: 2.266537806
stride_frequency_hz: 1.968035964
stance_fraction: 0.3709524979
flight_fraction: 0.3428969035
toe_off_fraction: 0.34262528
metabolic_power_w_per_kg: 33.11589749
cot_j_per_m_kg: 7.424043906
muscle_energy_step_j: 483.9291003
peak_vgrf_bw: 6.778698421
impact_peak_bw: 6.778698421
impact_peak_distinct: true
loading_rate_bw_per_s: 886.761572
knee_flexion_heelstrike_deg: 5.929181477
knee_flexion_stance_max_deg: 9.476117764
knee_flexion_swing_max_deg: 54.01181812
knee_rom_stance_deg: 24.06905012
knee_rom_swing_deg: 64.82501517
external_work_j_per_m_kg: 1.116035412
com_vertical_excursion_m: 0.03893373229
com_vertical_velocity_change_m_per_s: -0.3671685177
com_height_change_m: -0.004390564529
peak_knee_contact_bw: 11.9440913
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.623152017
    thigh_r: -1.22550724
    shank_r: -1.069453019
    foot_r: -1.010061844
    toes_r: -1.004420946
    thigh_l: 0.09031775538
    shank_l: -0.6177021959
    foot_l: -1.193742081
    toes_l: -1.205154841
  velocity_error_deg_per_s:
    trunk: 12.26848128
    thigh_r: 3.399033663
    shank_r: 4.066478114
    foot_r: -9.278975075
    toes_r: -8.285613094
    thigh_l: 14.49407686
    shank_l: 5.298844054
    foot_l: -2.279497058
    toes_l: -3.267870015
criteria:
  min_act: 4.027586536
  min_stress: 4102.381878
  min_cot: 7.000336742
  max_speed: -4.460627916
  passive_moment_integral: 430.2712105
  grf_impulse_imbalance: 0.02351134086
muscles:
  BF: {energy_j: 28.12387325, peak_stress_n_per_cm2: 24.65582044, peak_sec_strain: 0.03140434365}
  GAS: {energy_j: 58.44163832, peak_stress_n_per_cm2: 21.32231101, peak_sec_strain: 0.02920432229}
  GLU: {energy_j: 50.61130546, peak_stress_n_per_cm2: 27.10344959, peak_sec_strain: 0.03292625067}
  HAM: {energy_j: 77.2208623, peak_stress_n_per_cm2: 28.18829457, peak_sec_strain: 0.03357873963}
  ILP: {energy_j: 41.82091178, peak_stress_n_per_cm2: 31.45994462, peak_sec_strain: 0.03547390287}
  RF: {energy_j: 36.20312706, peak_stress_n_per_cm2: 21.67169791, peak_sec_strain: 0.02944262073}
  SOL: {energy_j: 40.00318122, peak_stress_n_per_cm2: 18.05104273, peak_sec_strain: 0.02687083379}
  TA: {energy_j: 69.91715567, peak_stress_n_per_cm2: 27.19743762, peak_sec_strain: 0.03298329114}
  VAS: {energy_j: 81.58704522, peak_stress_n_per_cm2: 13.3679584, peak_sec_strain: 0.02312397572}
sim_wall_time_s: 0.011820638
integrator_steps: 134
optimization:
  experiment: "studies/study2/removal_steady.yaml"
  variant: "no_fv"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 102658
  wall_time_s: 1500.65
  threads: 1
  ranks: 1
  seed: 43
  best_cost: -1.4817639559587474
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.5268279704665673
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.045064014507819813
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 4.7281488701917702, of_upper: 0.67544983859882435, fired: false}
  repeats: 0
  final: attempt_0
