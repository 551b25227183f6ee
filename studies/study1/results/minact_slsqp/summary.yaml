# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.338906296
target_time_s: 0.338906296
speed_m_per_s: 3.04999935
stride_length_m: 2.067327965
stride_frequency_hz: 1.475334055
stance_fraction: 0.3474320863
flight_fraction: 0.3037540179
toe_off_fraction: 0.3471484094
metabolic_power_w_per_kg: 10.47233238
cot_j_per_m_kg: 3.43355233
muscle_energy_step_j: 177.424995
peak_vgrf_bw: 3.667216657
impact_peak_bw: 3.667216657
impact_peak_distinct: true
loading_rate_bw_per_s: 276.2975847
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 32.70926754
knee_flexion_swing_max_deg: 107.2884802
knee_rom_stance_deg: 19.37996754
knee_rom_swing_deg: 94.36700274
external_work_j_per_m_kg: 0.8291572895
com_vertical_excursion_m: 0.04477662452
com_vertical_velocity_change_m_per_s: -0.4121952743
com_height_change_m: -0.01804272168
peak_knee_contact_bw: 6.994823506
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.999362697
    thigh_r: 1.998643694
    shank_r: 1.998006267
    foot_r: -2.005209028
    toes_r: -1.945582582
    thigh_l: -1.999587962
    shank_l: 1.996524847
    foot_l: 1.995885873
    toes_l: 1.962398203
  velocity_error_deg_per_s:
    trunk: -5.493634572
    thigh_r: 14.99170045
    shank_r: 14.99806778
    foot_r: -15.14762601
    toes_r: -2.004760745
    thigh_l: -15.01188621
    shank_l: 14.94452182
    foot_l: -1.80704296
    toes_l: -2.122900792
criteria:
  min_act: 0.7342894776
  min_stress: 649.0222937
  min_cot: 2.813880067
  max_speed: -3.04999935
  passive_moment_integral: 98.76716672
  grf_impulse_imbalance: 0.03091215448
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.247544175
  grf_x: 2.864216588
  grf_y: 8.425793881
  hip: 1.038941918
  knee: 1.349321177
  mean: 2.985163548
rmse_abs:
  ankle_deg: 5.043576471
  grf_x_bw: 0.04969112823
  grf_y_bw: 0.3946770241
  hip_deg: 8.363635404
  knee_deg: 9.734977023
muscles:
  BF: {energy_j: 6.873924392, peak_stress_n_per_cm2: 7.34504346, peak_sec_strain: 0.01714064578}
  GAS: {energy_j: 25.48235009, peak_stress_n_per_cm2: 17.07153576, peak_sec_strain: 0.02613161745}
  GLU: {energy_j: 22.50893043, peak_stress_n_per_cm2: 19.39736482, peak_sec_strain: 0.02785488429}
  HAM: {energy_j: 32.00862253, peak_stress_n_per_cm2: 21.74158828, peak_sec_strain: 0.02949005817}
  ILP: {energy_j: 26.83434777, peak_stress_n_per_cm2: 25.62500361, peak_sec_strain: 0.03201562344}
  RF: {energy_j: 1.065229711, peak_stress_n_per_cm2: 1.08639445, peak_sec_strain: 0.006592099636}
  SOL: {energy_j: 15.45752226, peak_stress_n_per_cm2: 20.56491038, peak_sec_strain: 0.02868094166}
  TA: {energy_j: 9.285009232, peak_stress_n_per_cm2: 4.394872065, peak_sec_strain: 0.01325873145}
  VAS: {energy_j: 37.90905865, peak_stress_n_per_cm2: 25.37784202, peak_sec_strain: 0.03186084855}
sim_wall_time_s: 0.350439884
integrator_steps: 350
optimization:
  experiment: "minact_slsqp.yaml"
  optimizer: nlopt
  decision_variables: 191
  evaluations: 4993
  wall_time_s: 567.198
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.22568542200443822
  stop_reason: converged
  stop_detail: "NLopt: FTOL_REACHED"
  cost_parts:
    min_act: 0.21622584234880854
    passive_moments: 0.0084168259865510259
    constraints: 0.0010427536690786508
    failure: 0
  convergence:
    start_cost: 1.1041996431162557
    start_parts:
      min_act: 1
      passive_moments: 0.0099999999999999534
      constraints: 0.094199643116255685
      failure: 0
    best_cost_drop_last_10_percent: 0.0023938031434464703  # relative to the final best
    best_cost_drop_last_50_percent: 0.16867377918771201  # relative to the final best
    gradients: 26
    projected_gradient_norm: 0.1468761306737949
    variables_at_lower_bound: 98
    variables_at_upper_bound: 5
    constraints_held: true
    equality_constraints: 0
    inequality_constraints: 39
    constraint_tolerance: 0.001
    largest_constraint_violation: 0.0098417342823835519
    active_inequalities: 14
    feasible: true
