# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3402947097
target_time_s: 0.3402947097
speed_m_per_s: 3.055471114
stride_length_m: 2.079521311
stride_frequency_hz: 1.469314643
stance_fraction: 0.3515344942
flight_fraction: 0.2955227705
toe_off_fraction: 0.3486846242
metabolic_power_w_per_kg: 9.046664265
cot_j_per_m_kg: 2.96080831
muscle_energy_step_j: 148.5578743
peak_vgrf_bw: 3.605565714
impact_peak_bw: 3.605565714
impact_peak_distinct: true
loading_rate_bw_per_s: 271.2297403
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 33.02138873
knee_flexion_swing_max_deg: 105.8608883
knee_rom_stance_deg: 19.69208873
knee_rom_swing_deg: 92.60476187
external_work_j_per_m_kg: 0.7614253529
com_vertical_excursion_m: 0.04244163368
com_vertical_velocity_change_m_per_s: -0.3739041537
com_height_change_m: -0.02049740517
peak_knee_contact_bw: 5.566610176
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -2.00071342
    thigh_r: 2.006152059
    shank_r: 1.999633073
    foot_r: -1.996603453
    toes_r: -1.921668643
    thigh_l: 1.928988622
    shank_l: 2.000877019
    foot_l: 1.996825045
    toes_l: 1.974912286
  velocity_error_deg_per_s:
    trunk: -15.01155771
    thigh_r: 14.95188672
    shank_r: 15.13550034
    foot_r: -14.07427783
    toes_r: -0.7315011267
    thigh_l: -14.97956117
    shank_l: 14.85493449
    foot_l: 14.74197905
    toes_l: 14.75661823
criteria:
  min_act: 0.8583439527
  min_stress: 819.1263745
  min_cot: 2.342245761
  max_speed: -3.055471114
  passive_moment_integral: 83.78596365
  grf_impulse_imbalance: 0.03091560814
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.434443556
  grf_x: 3.168112306
  grf_y: 8.404656637
  hip: 1.349365989
  knee: 0.9813322579
  mean: 3.267582149
rmse_abs:
  ankle_deg: 9.841977929
  grf_x_bw: 0.05496339749
  grf_y_bw: 0.3936869234
  hip_deg: 10.86259487
  knee_deg: 7.080039314
muscles:
  BF: {energy_j: 6.049348807, peak_stress_n_per_cm2: 8.194757897, peak_sec_strain: 0.01810498041}
  GAS: {energy_j: 24.2343576, peak_stress_n_per_cm2: 15.69855528, peak_sec_strain: 0.02505877512}
  GLU: {energy_j: 35.80819344, peak_stress_n_per_cm2: 35.96597157, peak_sec_strain: 0.03792939269}
  HAM: {energy_j: 12.27026447, peak_stress_n_per_cm2: 22.95797296, peak_sec_strain: 0.03030377729}
  ILP: {energy_j: 28.32525426, peak_stress_n_per_cm2: 33.73644748, peak_sec_strain: 0.03673496834}
  RF: {energy_j: 0.2986211147, peak_stress_n_per_cm2: 1.072476887, peak_sec_strain: 0.006549738516}
  SOL: {energy_j: 17.4433016, peak_stress_n_per_cm2: 21.37603067, peak_sec_strain: 0.02924108796}
  TA: {energy_j: 5.832653799, peak_stress_n_per_cm2: 3.533627889, peak_sec_strain: 0.01188884735}
  VAS: {energy_j: 18.2958792, peak_stress_n_per_cm2: 20.43799247, peak_sec_strain: 0.02859230138}
sim_wall_time_s: 0.123486515
integrator_steps: 350
optimization:
  experiment: "mincot_slsqp.yaml"
  optimizer: nlopt
  decision_variables: 191
  evaluations: 6922
  wall_time_s: 949.474
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.84179299389386031
  stop_reason: converged
  stop_detail: "NLopt: FTOL_REACHED"
  cost_parts:
    min_cot: 0.83239004700948549
    passive_moments: 0.0084831798297853953
    constraints: 0.00091976705458936107
    failure: 0
  convergence:
    start_cost: 1.0110427536690787
    start_parts:
      min_cot: 1
      passive_moments: 0.01
      constraints: 0.0010427536690786508
      failure: 0
    best_cost_drop_last_10_percent: 0  # relative to the final best
    best_cost_drop_last_50_percent: 0.08617249955926394  # relative to the final best
    gradients: 36
    projected_gradient_norm: 0.86323706357257146
    variables_at_lower_bound: 121
    variables_at_upper_bound: 10
    constraints_held: true
    equality_constraints: 0
    inequality_constraints: 39
    constraint_tolerance: 0.001
    largest_constraint_violation: 0.0090333562279796276
    active_inequalities: 12
    feasible: true
