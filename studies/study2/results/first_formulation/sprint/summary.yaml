# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2508076767
target_time_s: 0.2508076767
speed_m_per_s: 5.661625134
stride_length_m: 2.839958093
stride_frequency_hz: 1.993559394
stance_fraction: 0.3219935325
flight_fraction: 0.3543154235
toe_off_fraction: 0.2941738162
metabolic_power_w_per_kg: 20.13034294
cot_j_per_m_kg: 3.555576793
muscle_energy_step_j: 279.0639001
peak_vgrf_bw: 1.612550761
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.15590507
knee_flexion_stance_max_deg: 33.94143046
knee_flexion_swing_max_deg: 73.86344775
knee_rom_stance_deg: 20.78552539
knee_rom_swing_deg: 56.87692201
external_work_j_per_m_kg: 0.3466260872
com_vertical_excursion_m: 0.1690601143
peak_knee_contact_bw: 10.41478115
periodicity:
  ok: false
  eps_theta: 23110.53182
  eps_omega: 1126.070002
  angle_error_deg:
    trunk: -23.34291062
    thigh_r: -30.4293102
    shank_r: -79.92570096
    foot_r: -83.66457241
    toes_r: -84.04385911
    thigh_l: -32.91310601
    shank_l: 2.151437292
    foot_l: 7.272541686
    toes_l: 7.230933899
  velocity_error_deg_per_s:
    trunk: -33.55696653
    thigh_r: 15.92149414
    shank_r: 16.15116166
    foot_r: -15.79475011
    toes_r: 4.251791496
    thigh_l: 9.897949265
    shank_l: -10.0125839
    foot_l: 14.83982379
    toes_l: 14.82614704
criteria:
  min_act: 4.645172848
  min_stress: 3911.866325
  min_cot: 3.221750382
  max_speed: -5.661625134
  passive_moment_integral: 86.29995941
  grf_impulse_imbalance: 0.0001955594364
muscles:
  BF: {energy_j: 15.8128608, peak_stress_n_per_cm2: 33.48279923, peak_sec_strain: 0.03659661099}
  GAS: {energy_j: 32.99959453, peak_stress_n_per_cm2: 27.18644789, peak_sec_strain: 0.03297662678}
  GLU: {energy_j: 37.77730907, peak_stress_n_per_cm2: 25.34722502, peak_sec_strain: 0.03184162372}
  HAM: {energy_j: 59.75130002, peak_stress_n_per_cm2: 33.83381089, peak_sec_strain: 0.03678793873}
  ILP: {energy_j: 36.00150069, peak_stress_n_per_cm2: 38.31407804, peak_sec_strain: 0.03914796445}
  RF: {energy_j: 10.92260113, peak_stress_n_per_cm2: 14.88563416, peak_sec_strain: 0.02440133941}
  SOL: {energy_j: 15.71203104, peak_stress_n_per_cm2: 17.53567929, peak_sec_strain: 0.02648447035}
  TA: {energy_j: 34.6345727, peak_stress_n_per_cm2: 23.25289522, peak_sec_strain: 0.03049780006}
  VAS: {energy_j: 35.45213014, peak_stress_n_per_cm2: 22.55594039, peak_sec_strain: 0.03003727021}
sim_wall_time_s: 0.071475569
integrator_steps: 115
optimization:
  experiment: "sprint.yaml"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 74157
  wall_time_s: 3504.78
  threads: 2
  ranks: 1
  seed: 41
  best_cost: 0.61169823061934592
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.8236788384231528
    grf_impulse: 0.003911188727823145
    periodicity: 2.4236601817912904
    passive_moments: 0.0078056985233852004
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 5.8000000000000007, upper: 7, optimum: 5.8093509137987587, of_upper: 0.82990727339982262, fired: false}
  repeats: 0
  final: attempt_0
