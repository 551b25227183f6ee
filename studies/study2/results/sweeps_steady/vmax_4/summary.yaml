# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2677203933
target_time_s: 0.2677203933
speed_m_per_s: 2.689895683
stride_length_m: 1.44027986
stride_frequency_hz: 1.867620146
stance_fraction: 0.366010891
flight_fraction: 0.266189664
toe_off_fraction: 0.3667864688
metabolic_power_w_per_kg: 16.67833812
cot_j_per_m_kg: 6.200366144
muscle_energy_step_j: 241.5075216
peak_vgrf_bw: 4.420576099
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 8.401098938
knee_flexion_stance_max_deg: 14.68818725
knee_flexion_swing_max_deg: 59.44791194
knee_rom_stance_deg: 19.79448678
knee_rom_swing_deg: 47.05179123
external_work_j_per_m_kg: 0.9922870417
com_vertical_excursion_m: 0.03644936867
com_vertical_velocity_change_m_per_s: -0.3395194933
com_height_change_m: -0.01489116927
peak_knee_contact_bw: 9.311234498
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.99698773
    thigh_r: 1.9990655
    shank_r: -1.995956276
    foot_r: -1.728679981
    toes_r: -1.646381964
    thigh_l: -1.883190376
    shank_l: 1.718038926
    foot_l: 1.994715721
    toes_l: 1.971594955
  velocity_error_deg_per_s:
    trunk: 14.98449672
    thigh_r: 14.90778587
    shank_r: 14.78898078
    foot_r: -14.20607101
    toes_r: 14.24768405
    thigh_l: 14.97490971
    shank_l: 14.96569006
    foot_l: 14.74016172
    toes_l: 14.27700182
criteria:
  min_act: 4.472955165
  min_stress: 2295.232722
  min_cot: 5.497736666
  max_speed: -2.689895683
  passive_moment_integral: 74.90411093
  grf_impulse_imbalance: 0.1306951453
muscles:
  BF: {energy_j: 15.29911514, peak_stress_n_per_cm2: 24.362556, peak_sec_strain: 0.0312170005}
  GAS: {energy_j: 24.22786303, peak_stress_n_per_cm2: 30.46581309, peak_sec_strain: 0.03490891578}
  GLU: {energy_j: 27.30478304, peak_stress_n_per_cm2: 27.55132747, peak_sec_strain: 0.0331971851}
  HAM: {energy_j: 41.2446593, peak_stress_n_per_cm2: 28.04717137, peak_sec_strain: 0.03349457949}
  ILP: {energy_j: 28.12598069, peak_stress_n_per_cm2: 30.14709091, peak_sec_strain: 0.03472583478}
  RF: {energy_j: 13.57875897, peak_stress_n_per_cm2: 29.62947707, peak_sec_strain: 0.03442642985}
  SOL: {energy_j: 15.42520928, peak_stress_n_per_cm2: 24.1682931, peak_sec_strain: 0.03109230915}
  TA: {energy_j: 26.40235902, peak_stress_n_per_cm2: 25.33099449, peak_sec_strain: 0.03183142754}
  VAS: {energy_j: 49.89879314, peak_stress_n_per_cm2: 15.75723821, peak_sec_strain: 0.02510556768}
sim_wall_time_s: 0.008215326
integrator_steps: 144
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_4"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 147707
  wall_time_s: 1500.47
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 1.1010237350496761
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -0.92072417688836272
    grf_impulse: 2.0139029066037488
    periodicity: 0
    passive_moments: 0.0078450053342899381
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 3.0000462746979459, of_upper: 0.42857803924256371, fired: false}
  repeats: 0
  final: attempt_0
