# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3194591839
target_time_s: 0.3194591839
speed_m_per_s: 3.05296568
stride_length_m: 1.950595849
stride_frequency_hz: 1.565145174
stance_fraction: 0.3881089161
flight_fraction: 0.2222800952
toe_off_fraction: 0.3779069768
metabolic_power_w_per_kg: 12.24465175
cot_j_per_m_kg: 4.010740057
muscle_energy_step_j: 201.7812044
peak_vgrf_bw: 3.763580111
impact_peak_bw: 3.763580111
impact_peak_distinct: true
loading_rate_bw_per_s: 319.7945485
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 37.50955981
knee_flexion_swing_max_deg: 105.2735825
knee_rom_stance_deg: 24.5780724
knee_rom_swing_deg: 94.52138832
external_work_j_per_m_kg: 1.007452592
com_vertical_excursion_m: 0.03435053124
com_vertical_velocity_change_m_per_s: -0.05283473079
com_height_change_m: -0.01279445321
peak_knee_contact_bw: 5.983843342
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 1.435342483
    thigh_r: -0.8777382425
    shank_r: 1.699367601
    foot_r: -1.305030613
    toes_r: -1.238781049
    thigh_l: -1.539060738
    shank_l: 1.700173654
    foot_l: 1.672440033
    toes_l: 1.637878565
  velocity_error_deg_per_s:
    trunk: -9.220597938
    thigh_r: 10.93952164
    shank_r: 15.85413458
    foot_r: 9.481970292
    toes_r: 15.79805703
    thigh_l: -13.07489691
    shank_l: -8.132605027
    foot_l: -11.35857616
    toes_l: -11.7360251
criteria:
  min_act: 0.9601950893
  min_stress: 861.6121542
  min_cot: 3.391669881
  max_speed: -3.05296568
  passive_moment_integral: 98.0372259
  grf_impulse_imbalance: 0.004946830537
reference: "studies/study1/../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.121911778
  grf_x: 4.531129858
  grf_y: 9.773733105
  hip: 0.8478127517
  knee: 1.319129598
  mean: 3.718743418
rmse_abs:
  ankle_deg: 8.578473235
  grf_x_bw: 0.0786103103
  grf_y_bw: 0.4578165512
  hip_deg: 6.825017473
  knee_deg: 9.517153176
muscles:
  BF: {energy_j: 7.801859379, peak_stress_n_per_cm2: 13.07012552, peak_sec_strain: 0.02286492993}
  GAS: {energy_j: 22.95257546, peak_stress_n_per_cm2: 15.17621507, peak_sec_strain: 0.0246383563}
  GLU: {energy_j: 28.4205156, peak_stress_n_per_cm2: 18.64275883, peak_sec_strain: 0.02730769525}
  HAM: {energy_j: 40.54546087, peak_stress_n_per_cm2: 20.65688619, peak_sec_strain: 0.02874500693}
  ILP: {energy_j: 28.7449383, peak_stress_n_per_cm2: 28.04714314, peak_sec_strain: 0.03349456253}
  RF: {energy_j: 3.831701975, peak_stress_n_per_cm2: 6.088942783, peak_sec_strain: 0.01560633561}
  SOL: {energy_j: 16.95215015, peak_stress_n_per_cm2: 30.79433494, peak_sec_strain: 0.03509662943}
  TA: {energy_j: 10.76261904, peak_stress_n_per_cm2: 8.33219426, peak_sec_strain: 0.01825616775}
  VAS: {energy_j: 41.7693836, peak_stress_n_per_cm2: 21.43643208, peak_sec_strain: 0.02928237154}
sim_wall_time_s: 0.021353651
integrator_steps: 160
optimization:
  experiment: "studies/study1/collocation_minact.yaml"
  optimizer: collocation
  decision_variables: 3142
  wall_time_s: 320.565
  threads: 1
  best_cost: 0.29171977076367822
  stop_reason: "Solved To Acceptable Level"
collocation:
  transcription: trapezoidal
  mesh_intervals: 50
  variables: 3142
  constraints: 2959
  jacobian_nonzeros: 69395
  differences: forward
  margins: {angle_deg: 0.5, velocity_deg_per_s: 5, speed_m_per_s: 0.0050000000000000001}
  ipopt_status: "Solved To Acceptable Level"
  converged: true
  iterations: 353
  primal_infeasibility: 0.00037627907718829068
  dual_infeasibility: 0.00331721998518521
  tolerance: 0.0001
  acceptable_tolerance: 0.20000000000000001
  constraint_tolerance: 0.0001
  acceptable_constraint_tolerance: 0.001
  acceptable_objective_change: 0.0001
  acceptable_iterations: 10
  wall_time_s: 320.565
  cpu_time_s: 88.1033
  jacobian_wall_s: 79.5408
  values_wall_s: 1.24169
  realizations: 1327828
  max_scaled_defect: 0.00010820165336306031
  max_scaled_defect_state: "mtp_l.u"
  initial_guess: "start"
  objective: 0.29171977076367822
  replay_gap_joint_angle_rms_deg: 0.17715689638727877
  replay_status: ok
  criteria:
    min_act: {collocation: 0.96202762423322585, replay: 0.96019508931276976}
    min_stress: {collocation: 871.5872465363791, replay: 861.61215416206096}
    passive_moment_integral: {collocation: 98.103371900089769, replay: 98.037225899396915}
