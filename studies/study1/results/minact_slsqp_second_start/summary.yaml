# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3368686766
target_time_s: 0.3368686766
speed_m_per_s: 3.049999808
stride_length_m: 2.054898798
stride_frequency_hz: 1.484257916
stance_fraction: 0.3470412874
flight_fraction: 0.304529641
toe_off_fraction: 0.3473218944
metabolic_power_w_per_kg: 10.47217031
cot_j_per_m_kg: 3.43349868
muscle_energy_step_j: 176.3549257
peak_vgrf_bw: 3.645210748
impact_peak_bw: 3.645210748
impact_peak_distinct: true
loading_rate_bw_per_s: 265.3037281
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 32.49181552
knee_flexion_swing_max_deg: 107.7954567
knee_rom_stance_deg: 19.16251552
knee_rom_swing_deg: 95.27987285
external_work_j_per_m_kg: 0.8203277403
com_vertical_excursion_m: 0.04376609152
com_vertical_velocity_change_m_per_s: -0.4097001707
com_height_change_m: -0.01808867923
peak_knee_contact_bw: 7.022722905
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.999952157
    thigh_r: 1.999871275
    shank_r: 1.999907469
    foot_r: -2.000155985
    toes_r: -1.943011726
    thigh_l: -2.000056922
    shank_l: 1.999985146
    foot_l: 1.999990178
    toes_l: 1.966528066
  velocity_error_deg_per_s:
    trunk: -4.602399772
    thigh_r: 14.99927273
    shank_r: 14.99940147
    foot_r: -15.05918733
    toes_r: -3.470992219
    thigh_l: -14.9992575
    shank_l: 15.00002177
    foot_l: 12.64019622
    toes_l: 12.29955777
criteria:
  min_act: 0.7323336259
  min_stress: 656.9620647
  min_cot: 2.81382651
  max_speed: -3.049999808
  passive_moment_integral: 97.5272687
  grf_impulse_imbalance: 0.0309426414
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.308202638
  grf_x: 2.926414647
  grf_y: 8.437398474
  hip: 1.026800852
  knee: 1.388147789
  mean: 3.01739288
rmse_abs:
  ankle_deg: 5.288806741
  grf_x_bw: 0.05077019876
  grf_y_bw: 0.3952206009
  hip_deg: 8.265898035
  knee_deg: 10.01510023
muscles:
  BF: {energy_j: 6.834828301, peak_stress_n_per_cm2: 7.037611793, peak_sec_strain: 0.01677809499}
  GAS: {energy_j: 24.75975866, peak_stress_n_per_cm2: 16.84542429, peak_sec_strain: 0.02595798473}
  GLU: {energy_j: 21.72027839, peak_stress_n_per_cm2: 17.95823897, peak_sec_strain: 0.02680167073}
  HAM: {energy_j: 32.41791504, peak_stress_n_per_cm2: 23.42195139, peak_sec_strain: 0.03060846379}
  ILP: {energy_j: 26.71009932, peak_stress_n_per_cm2: 25.93219562, peak_sec_strain: 0.03220695305}
  RF: {energy_j: 0.3579323437, peak_stress_n_per_cm2: 1.076831488, peak_sec_strain: 0.006563022073}
  SOL: {energy_j: 15.53566303, peak_stress_n_per_cm2: 20.62782782, peak_sec_strain: 0.02872478208}
  TA: {energy_j: 9.146275465, peak_stress_n_per_cm2: 4.798757781, peak_sec_strain: 0.01385461336}
  VAS: {energy_j: 38.87217518, peak_stress_n_per_cm2: 25.18785796, peak_sec_strain: 0.03174136603}
sim_wall_time_s: 0.148389674
integrator_steps: 350
optimization:
  experiment: "minact_slsqp_second_start.yaml"
  optimizer: nlopt
  decision_variables: 191
  evaluations: 6723
  wall_time_s: 742.025
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.35473488643871104
  stop_reason: converged
  stop_detail: "NLopt: FTOL_REACHED"
  cost_parts:
    min_act: 0.34228561482363989
    passive_moments: 0.012291347472653041
    constraints: 0.00015792414241809274
    failure: 0
  convergence:
    start_cost: 106.49225111433528
    start_parts:
      min_act: 1
      passive_moments: 0.010000000000000011
      constraints: 105.48225111433527
      failure: 0
    best_cost_drop_last_10_percent: 0.0010664511899023238  # relative to the final best
    best_cost_drop_last_50_percent: 0.043662275506558101  # relative to the final best
    gradients: 35
    projected_gradient_norm: 0.228002589062098
    variables_at_lower_bound: 107
    variables_at_upper_bound: 6
    constraints_held: true
    equality_constraints: 0
    inequality_constraints: 39
    constraint_tolerance: 0.001
    largest_constraint_violation: 0.00394582211753991
    active_inequalities: 14
    feasible: true
