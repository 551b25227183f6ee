# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2631406954
target_time_s: 0.2631406954
speed_m_per_s: 4.550694925
stride_length_m: 2.394946054
stride_frequency_hz: 1.900124188
stance_fraction: 0.3198272277
flight_fraction: 0.3585545796
toe_off_fraction: 0.3456706443
metabolic_power_w_per_kg: 21.57893332
cot_j_per_m_kg: 4.741898473
muscle_energy_step_j: 316.0385358
peak_vgrf_bw: 3.885729747
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 4.412326709
knee_flexion_stance_max_deg: 9.648249549
knee_flexion_swing_max_deg: 93.98228749
knee_rom_stance_deg: 23.91298446
knee_rom_swing_deg: 89.50653374
external_work_j_per_m_kg: 0.9010543205
com_vertical_excursion_m: 0.0222796056
com_vertical_velocity_change_m_per_s: -0.740874783
com_height_change_m: -0.01897204896
peak_knee_contact_bw: 8.765931302
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.996736544
    thigh_r: 1.999169724
    shank_r: 1.935742681
    foot_r: -1.981453368
    toes_r: -1.922275635
    thigh_l: -1.429011223
    shank_l: 1.793705186
    foot_l: -1.920101486
    toes_l: -1.968581462
  velocity_error_deg_per_s:
    trunk: 14.95641855
    thigh_r: 14.22157524
    shank_r: 14.43328504
    foot_r: -7.862376114
    toes_r: -1.057089622
    thigh_l: 7.602046689
    shank_l: -13.86087702
    foot_l: 14.30953684
    toes_l: 13.44957293
criteria:
  min_act: 4.712698056
  min_stress: 2778.476933
  min_cot: 4.32657729
  max_speed: -4.550694925
  passive_moment_integral: 300.8893113
  grf_impulse_imbalance: 0.02970809301
muscles:
  BF: {energy_j: 22.67560557, peak_stress_n_per_cm2: 26.11404864, peak_sec_strain: 0.03231968127}
  GAS: {energy_j: 31.7690573, peak_stress_n_per_cm2: 32.52561123, peak_sec_strain: 0.0360697164}
  GLU: {energy_j: 42.76083685, peak_stress_n_per_cm2: 29.32821512, peak_sec_strain: 0.03425096502}
  HAM: {energy_j: 55.06249741, peak_stress_n_per_cm2: 33.31795366, peak_sec_strain: 0.0365064119}
  ILP: {energy_j: 37.4028852, peak_stress_n_per_cm2: 34.07599077, peak_sec_strain: 0.03691936661}
  RF: {energy_j: 20.64882926, peak_stress_n_per_cm2: 27.29573701, peak_sec_strain: 0.03304284311}
  SOL: {energy_j: 18.52671193, peak_stress_n_per_cm2: 16.30634394, peak_sec_strain: 0.02553923916}
  TA: {energy_j: 25.77689645, peak_stress_n_per_cm2: 19.89398233, peak_sec_strain: 0.02820918969}
  VAS: {energy_j: 61.41521587, peak_stress_n_per_cm2: 16.93740708, peak_sec_strain: 0.02602875877}
sim_wall_time_s: 0.012578514
integrator_steps: 140
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_10"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 159753
  wall_time_s: 1500.48
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.5261436659456349
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.5576569997623677
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.031513333816732832
    failure: 0
