# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3176621266
target_time_s: 0.3176621266
speed_m_per_s: 3.05426686
stride_length_m: 1.940449812
stride_frequency_hz: 1.57399941
stance_fraction: 0.4797927604
flight_fraction: 0.09763929083
toe_off_fraction: 0.3913317634
metabolic_power_w_per_kg: 15.19295881
cot_j_per_m_kg: 4.974339017
muscle_energy_step_j: 257.7766174
peak_vgrf_bw: 4.153754477
impact_peak_bw: 4.153754477
impact_peak_distinct: true
loading_rate_bw_per_s: 348.5751982
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 32.38755415
knee_flexion_swing_max_deg: 107.0251999
knee_rom_stance_deg: 20.27019257
knee_rom_swing_deg: 94.29415321
external_work_j_per_m_kg: 1.016389359
com_vertical_excursion_m: 0.02424365274
com_vertical_velocity_change_m_per_s: -0.05166933759
com_height_change_m: -0.01864914773
peak_knee_contact_bw: 6.790772106
periodicity:
  ok: false
  eps_theta: 0
  eps_omega: 495.4315252
  angle_error_deg:
    trunk: 1.463874963
    thigh_r: 1.382111228
    shank_r: 1.980364558
    foot_r: -1.033707429
    toes_r: -0.9570681345
    thigh_l: 1.680313369
    shank_l: 1.739465154
    foot_l: 1.789155453
    toes_l: 1.757841917
  velocity_error_deg_per_s:
    trunk: -5.495498876
    thigh_r: 8.787766453
    shank_r: 12.29209578
    foot_r: 16.73275589
    toes_r: 22.25829116
    thigh_l: -9.591474477
    shank_l: -4.393617767
    foot_l: -2.869210913
    toes_l: -3.294476055
criteria:
  min_act: 1.42391545
  min_stress: 630.2531274
  min_cot: 4.355532578
  max_speed: -3.05426686
  passive_moment_integral: 105.4639198
  grf_impulse_imbalance: 0.006119453821
reference: "studies/study1/../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.71308436
  grf_x: 5.906044668
  grf_y: 11.13711363
  hip: 0.6410738194
  knee: 1.580873472
  mean: 4.395637989
rmse_abs:
  ankle_deg: 10.96846806
  grf_x_bw: 0.102463628
  grf_y_bw: 0.5216793722
  hip_deg: 5.16073863
  knee_deg: 11.40556243
muscles:
  BF: {energy_j: 9.743235468, peak_stress_n_per_cm2: 11.97458773, peak_sec_strain: 0.02188569188}
  GAS: {energy_j: 38.91185357, peak_stress_n_per_cm2: 16.15083867, peak_sec_strain: 0.02541718985}
  GLU: {energy_j: 27.62189893, peak_stress_n_per_cm2: 13.39555041, peak_sec_strain: 0.02314782956}
  HAM: {energy_j: 49.49331874, peak_stress_n_per_cm2: 17.20031653, peak_sec_strain: 0.02622999482}
  ILP: {energy_j: 32.2311369, peak_stress_n_per_cm2: 18.73616606, peak_sec_strain: 0.02737602276}
  RF: {energy_j: 6.169729835, peak_stress_n_per_cm2: 4.400076829, peak_sec_strain: 0.01326661496}
  SOL: {energy_j: 27.43716345, peak_stress_n_per_cm2: 19.20958263, peak_sec_strain: 0.02771972769}
  TA: {energy_j: 13.85053447, peak_stress_n_per_cm2: 10.40998053, peak_sec_strain: 0.02040586235}
  VAS: {energy_j: 52.31774604, peak_stress_n_per_cm2: 22.25221307, peak_sec_strain: 0.02983434705}
sim_wall_time_s: 0.02677097
integrator_steps: 167
optimization:
  experiment: "studies/study1/collocation_minstress.yaml"
  optimizer: collocation
  decision_variables: 3142
  wall_time_s: 117.397
  threads: 1
  best_cost: 0.25013402328371431
  stop_reason: "Solved To Acceptable Level"
collocation:
  transcription: trapezoidal
  mesh_intervals: 50
  variables: 3142
  constraints: 2959
  jacobian_nonzeros: 69395
  differences: forward
  margins: {angle_deg: 0.5, velocity_deg_per_s: 8, speed_m_per_s: 0.0050000000000000001}
  ipopt_status: "Solved To Acceptable Level"
  converged: true
  iterations: 215
  primal_infeasibility: 0.0002215020325934984
  dual_infeasibility: 0.021457281305813286
  tolerance: 0.0001
  acceptable_tolerance: 0.20000000000000001
  constraint_tolerance: 0.0001
  acceptable_constraint_tolerance: 0.001
  acceptable_objective_change: 0.0001
  acceptable_iterations: 10
  wall_time_s: 117.397
  cpu_time_s: 50.4972
  jacobian_wall_s: 30.1975
  values_wall_s: 0.708821
  realizations: 813819
  max_scaled_defect: 0.0002215020325934984
  max_scaled_defect_state: "RF_r.fiber_length"
  initial_guess: "start"
  objective: 0.25013402328371431
  replay_gap_joint_angle_rms_deg: 0.20388472307335073
  replay_status: ok
  criteria:
    min_act: {collocation: 1.4261492689432749, replay: 1.4239154503794671}
    min_stress: {collocation: 636.15816642849961, replay: 630.2531274425387}
    passive_moment_integral: {collocation: 107.01076386931871, replay: 105.46391975827073}
