# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2659607943
target_time_s: 0.2659607943
speed_m_per_s: 3.851895817
stride_length_m: 2.048906542
stride_frequency_hz: 1.879976338
stance_fraction: 0.4137582218
flight_fraction: 0.2562004373
toe_off_fraction: 0.3935398564
metabolic_power_w_per_kg: 31.66888248
cot_j_per_m_kg: 8.221635264
muscle_energy_step_j: 483.1209294
peak_vgrf_bw: 5.8876408
impact_peak_bw: 5.8876408
impact_peak_distinct: true
loading_rate_bw_per_s: 627.2192685
knee_flexion_heelstrike_deg: 10.49240273
knee_flexion_stance_max_deg: 14.76529342
knee_flexion_swing_max_deg: 54.58972704
knee_rom_stance_deg: 26.61934258
knee_rom_swing_deg: 68.47033377
external_work_j_per_m_kg: 0.9274287983
com_vertical_excursion_m: 0.03468962726
peak_knee_contact_bw: 11.07833948
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.347006104
    thigh_r: -0.1097594785
    shank_r: -0.7581523341
    foot_r: -1.600406227
    toes_r: -1.52044683
    thigh_l: 1.314033029
    shank_l: 1.571587899
    foot_l: 1.294631446
    toes_l: 1.267106025
  velocity_error_deg_per_s:
    trunk: 11.99549053
    thigh_r: 4.448201251
    shank_r: 9.977588672
    foot_r: -14.30117759
    toes_r: -8.45777176
    thigh_l: 14.06470088
    shank_l: -8.073214627
    foot_l: 7.604967584
    toes_l: 8.973941805
criteria:
  min_act: 3.967525759
  min_stress: 4133.292089
  min_cot: 7.730967788
  max_speed: -3.851895817
  passive_moment_integral: 383.138081
  grf_impulse_imbalance: 0.1829134964
muscles:
  BF: {energy_j: 28.05374488, peak_stress_n_per_cm2: 23.59163421, peak_sec_strain: 0.03071913682}
  GAS: {energy_j: 59.89609973, peak_stress_n_per_cm2: 24.06323788, peak_sec_strain: 0.03102465974}
  GLU: {energy_j: 45.25860609, peak_stress_n_per_cm2: 24.02805882, peak_sec_strain: 0.03100197278}
  HAM: {energy_j: 70.2116426, peak_stress_n_per_cm2: 23.09515397, peak_sec_strain: 0.03039417969}
  ILP: {energy_j: 46.66390115, peak_stress_n_per_cm2: 33.0083115, peak_sec_strain: 0.03633637921}
  RF: {energy_j: 42.78398143, peak_stress_n_per_cm2: 19.88950378, peak_sec_strain: 0.02820603023}
  SOL: {energy_j: 32.46092441, peak_stress_n_per_cm2: 11.14545942, peak_sec_strain: 0.02111441159}
  TA: {energy_j: 61.88602104, peak_stress_n_per_cm2: 23.15782216, peak_sec_strain: 0.03043538868}
  VAS: {energy_j: 95.90600809, peak_stress_n_per_cm2: 15.26227428, peak_sec_strain: 0.0247081152}
sim_wall_time_s: 0.014313658
integrator_steps: 144
optimization:
  experiment: "studies/study2/removal.yaml"
  variant: "no_fv"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 109194
  wall_time_s: 1660.91
  threads: 1
  ranks: 1
  seed: 43
  best_cost: 1.7799323923342243
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.3184651092320372
    grf_impulse: 3.0582699270977147
    periodicity: 0
    passive_moments: 0.040127574468546839
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 4.1185176930897676, of_upper: 0.45761307700997417, fired: false}
  repeats: 0
  final: attempt_0
