# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2680936666
target_time_s: 0.2680936666
speed_m_per_s: 4.842464661
stride_length_m: 2.596468213
stride_frequency_hz: 1.865019813
stance_fraction: 0.3012979363
flight_fraction: 0.3956909798
toe_off_fraction: 0.3354486347
metabolic_power_w_per_kg: 22.82489973
cot_j_per_m_kg: 4.713488136
muscle_energy_step_j: 342.3633557
peak_vgrf_bw: 4.447261244
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -0.4191476864
knee_flexion_stance_max_deg: 6.771848725
knee_flexion_swing_max_deg: 96.48891718
knee_rom_stance_deg: 21.91586817
knee_rom_swing_deg: 96.93091369
external_work_j_per_m_kg: 0.9500466139
com_vertical_excursion_m: 0.02511912452
com_vertical_velocity_change_m_per_s: -0.7688585688
com_height_change_m: -0.0175615289
peak_knee_contact_bw: 9.681275075
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.997175924
    thigh_r: 1.974748995
    shank_r: 1.997597822
    foot_r: -1.823834289
    toes_r: -1.769234362
    thigh_l: -1.872294991
    shank_l: 0.08083544244
    foot_l: -1.84747894
    toes_l: -1.900137124
  velocity_error_deg_per_s:
    trunk: 13.95236499
    thigh_r: 8.912055059
    shank_r: 12.2523361
    foot_r: -7.66289865
    toes_r: -2.924638651
    thigh_l: 13.0065401
    shank_l: -6.010402426
    foot_l: 2.811009853
    toes_l: 2.029318717
criteria:
  min_act: 4.525129628
  min_stress: 2711.979008
  min_cot: 4.323191018
  max_speed: -4.842464661
  passive_moment_integral: 390.0628089
  grf_impulse_imbalance: 0.0297998953
muscles:
  BF: {energy_j: 23.22462356, peak_stress_n_per_cm2: 25.49567895, peak_sec_strain: 0.03193473277}
  GAS: {energy_j: 35.34089086, peak_stress_n_per_cm2: 34.17458092, peak_sec_strain: 0.03697273624}
  GLU: {energy_j: 44.36189507, peak_stress_n_per_cm2: 28.55062599, peak_sec_strain: 0.03379386098}
  HAM: {energy_j: 56.61009421, peak_stress_n_per_cm2: 30.62013461, peak_sec_strain: 0.03499721933}
  ILP: {energy_j: 39.57670481, peak_stress_n_per_cm2: 35.00407479, peak_sec_strain: 0.03741875187}
  RF: {energy_j: 21.36479944, peak_stress_n_per_cm2: 25.62053455, peak_sec_strain: 0.03201283151}
  SOL: {energy_j: 19.92035129, peak_stress_n_per_cm2: 16.21277814, peak_sec_strain: 0.02546587224}
  TA: {energy_j: 30.76792666, peak_stress_n_per_cm2: 18.3095486, peak_sec_strain: 0.02706213385}
  VAS: {energy_j: 71.19606977, peak_stress_n_per_cm2: 15.31076465, peak_sec_strain: 0.02474733493}
sim_wall_time_s: 0.012686287
integrator_steps: 134
optimization:
  experiment: "studies/study2/sprint_steady_frequency.yaml"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 114096
  wall_time_s: 1500.4
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.6166740104642225
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.6575268392154465
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.040852828751223931
    failure: 0
