# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2679833474
target_time_s: 0.2679833474
speed_m_per_s: 3.80041579
stride_length_m: 2.03689629
stride_frequency_hz: 1.865787576
stance_fraction: 0.3582655192
flight_fraction: 0.284758117
toe_off_fraction: 0.3715929975
metabolic_power_w_per_kg: 21.06385959
cot_j_per_m_kg: 5.542514492
muscle_energy_step_j: 313.4347796
peak_vgrf_bw: 3.485724196
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 4.462285482
knee_flexion_stance_max_deg: 11.87236701
knee_flexion_swing_max_deg: 83.62833693
knee_rom_stance_deg: 26.70626436
knee_rom_swing_deg: 77.28062498
external_work_j_per_m_kg: 0.9320566796
com_vertical_excursion_m: 0.02295686608
peak_knee_contact_bw: 8.805879853
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.798088226
    thigh_r: 1.706468292
    shank_r: -0.1789581743
    foot_r: -1.944598555
    toes_r: -1.905281011
    thigh_l: -0.8887930522
    shank_l: 1.60080312
    foot_l: -0.1315241942
    toes_l: -0.1730176124
  velocity_error_deg_per_s:
    trunk: 14.87423505
    thigh_r: 14.33838136
    shank_r: 13.29619773
    foot_r: -8.140793881
    toes_r: -5.014215466
    thigh_l: 14.80758532
    shank_l: 14.77473085
    foot_l: 10.11763966
    toes_l: 9.617988312
criteria:
  min_act: 4.088845738
  min_stress: 2791.628118
  min_cot: 5.045200486
  max_speed: -3.80041579
  passive_moment_integral: 339.1084862
  grf_impulse_imbalance: 0.03190368947
muscles:
  BF: {energy_j: 19.4499907, peak_stress_n_per_cm2: 21.25730779, peak_sec_strain: 0.02915976979}
  GAS: {energy_j: 33.61283696, peak_stress_n_per_cm2: 31.20694155, peak_sec_strain: 0.0353309728}
  GLU: {energy_j: 31.98574099, peak_stress_n_per_cm2: 23.76106286, peak_sec_strain: 0.03082924771}
  HAM: {energy_j: 58.27843963, peak_stress_n_per_cm2: 31.35332698, peak_sec_strain: 0.03541373989}
  ILP: {energy_j: 39.05665489, peak_stress_n_per_cm2: 32.16721799, peak_sec_strain: 0.03587044345}
  RF: {energy_j: 19.38249639, peak_stress_n_per_cm2: 19.62263302, peak_sec_strain: 0.02801616172}
  SOL: {energy_j: 18.28187459, peak_stress_n_per_cm2: 18.14140155, peak_sec_strain: 0.026938003}
  TA: {energy_j: 28.4875506, peak_stress_n_per_cm2: 18.51259461, peak_sec_strain: 0.02721201129}
  VAS: {energy_j: 64.89919487, peak_stress_n_per_cm2: 13.50963969, peak_sec_strain: 0.02324619512}
sim_wall_time_s: 0.011325333
integrator_steps: 146
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "Cecc_1.45"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 53942
  wall_time_s: 560.473
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.2272540457892305
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.3008440151245009
    grf_impulse: 0.038073789378035294
    periodicity: 0
    passive_moments: 0.035516179957235265
    failure: 0
