# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3530479739
target_time_s: 0.3530479739
speed_m_per_s: 3.050004813
stride_length_m: 2.153596039
stride_frequency_hz: 1.416238123
stance_fraction: 0.3516334302
flight_fraction: 0.2953747573
toe_off_fraction: 0.3500238161
metabolic_power_w_per_kg: 11.53740365
cot_j_per_m_kg: 3.782749327
muscle_energy_step_j: 207.7657751
peak_vgrf_bw: 5.192969269
impact_peak_bw: 5.192969269
impact_peak_distinct: true
loading_rate_bw_per_s: 408.4597369
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 25.18366418
knee_flexion_swing_max_deg: 113.2942256
knee_rom_stance_deg: 13.54426674
knee_rom_swing_deg: 101.3482861
external_work_j_per_m_kg: 0.8070282889
com_vertical_excursion_m: 0.04698514714
com_vertical_velocity_change_m_per_s: -0.5125696754
com_height_change_m: -0.01762802833
peak_knee_contact_bw: 8.559934374
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 2.000691682
    thigh_r: 1.999735405
    shank_r: 1.999628011
    foot_r: -2.000726571
    toes_r: -1.890054206
    thigh_l: -1.999088573
    shank_l: 2.000719557
    foot_l: 0.7717108308
    toes_l: 0.7404712512
  velocity_error_deg_per_s:
    trunk: 15.0002368
    thigh_r: 15.00671889
    shank_r: 14.99833802
    foot_r: -15.12444118
    toes_r: 9.211739982
    thigh_l: -15.00550939
    shank_l: 13.9480599
    foot_l: -14.75401788
    toes_l: -14.99633275
criteria:
  min_act: 1.147482152
  min_stress: 469.4830119
  min_cot: 3.163078173
  max_speed: -3.050004813
  passive_moment_integral: 98.05544224
  grf_impulse_imbalance: 0.03098109898
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.967848731
  grf_x: 3.687400506
  grf_y: 14.9452675
  hip: 1.565169675
  knee: 2.150513015
  mean: 4.863239886
rmse_abs:
  ankle_deg: 7.955626544
  grf_x_bw: 0.06397249849
  grf_y_bw: 0.7000591024
  hip_deg: 12.59984632
  knee_deg: 15.51535331
muscles:
  BF: {energy_j: 8.933692439, peak_stress_n_per_cm2: 10.96134156, peak_sec_strain: 0.02093928515}
  GAS: {energy_j: 42.36744053, peak_stress_n_per_cm2: 17.25752673, peak_sec_strain: 0.02627358119}
  GLU: {energy_j: 23.50358857, peak_stress_n_per_cm2: 12.35967061, peak_sec_strain: 0.02223481089}
  HAM: {energy_j: 35.56236323, peak_stress_n_per_cm2: 19.90796873, peak_sec_strain: 0.02821912027}
  ILP: {energy_j: 28.00712987, peak_stress_n_per_cm2: 20.81646734, peak_sec_strain: 0.02885582599}
  RF: {energy_j: 1.10398085, peak_stress_n_per_cm2: 1.147568871, peak_sec_strain: 0.006775157176}
  SOL: {energy_j: 26.25210236, peak_stress_n_per_cm2: 14.01905709, peak_sec_strain: 0.02368041983}
  TA: {energy_j: 12.13791511, peak_stress_n_per_cm2: 7.266439611, peak_sec_strain: 0.01704868278}
  VAS: {energy_j: 29.89756213, peak_stress_n_per_cm2: 18.161333, peak_sec_strain: 0.02695279798}
sim_wall_time_s: 0.158170556
integrator_steps: 350
optimization:
  experiment: "minstress_slsqp.yaml"
  optimizer: nlopt
  decision_variables: 191
  evaluations: 7877
  wall_time_s: 1009.98
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.7340208835139248
  stop_reason: converged
  stop_detail: "NLopt: FTOL_REACHED"
  cost_parts:
    min_stress: 0.72336962301847274
    passive_moments: 0.0099279391623575096
    constraints: 0.00072332133309458595
    failure: 0
  convergence:
    start_cost: 1.0110427536690787
    start_parts:
      min_stress: 1
      passive_moments: 0.01
      constraints: 0.0010427536690786508
      failure: 0
    best_cost_drop_last_10_percent: 0.0017574085280027795  # relative to the final best
    best_cost_drop_last_50_percent: 0.028846422231207758  # relative to the final best
    gradients: 41
    projected_gradient_norm: 0.52406047997821048
    variables_at_lower_bound: 102
    variables_at_upper_bound: 10
    constraints_held: true
    equality_constraints: 0
    inequality_constraints: 39
    constraint_tolerance: 0.001
    largest_constraint_violation: 0.0082960787898287425
    active_inequalities: 14
    feasible: true
