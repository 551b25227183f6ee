# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2674606548
target_time_s: 0.2674606548
speed_m_per_s: 5.509897729
stride_length_m: 2.947361709
stride_frequency_hz: 1.869433844
stance_fraction: 0.2690140738
flight_fraction: 0.4602847536
toe_off_fraction: 0.3212609837
metabolic_power_w_per_kg: 21.4199312
cot_j_per_m_kg: 3.887536984
muscle_energy_step_j: 318.6327794
peak_vgrf_bw: 5.250987158
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 3.829310657
knee_flexion_stance_max_deg: 4.966368396
knee_flexion_swing_max_deg: 83.33532714
knee_rom_stance_deg: 20.31599206
knee_rom_swing_deg: 80.58754517
external_work_j_per_m_kg: 0.8407737752
com_vertical_excursion_m: 0.02929305101
peak_knee_contact_bw: 11.1936914
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.997978767
    thigh_r: 0.9017574717
    shank_r: 1.983286168
    foot_r: -1.950450769
    toes_r: -1.898170598
    thigh_l: -1.740379954
    shank_l: 1.03863665
    foot_l: 0.5568418075
    toes_l: 0.4991275914
  velocity_error_deg_per_s:
    trunk: 0.1519450823
    thigh_r: 13.83983691
    shank_r: 14.65210722
    foot_r: -12.53595222
    toes_r: -7.732893422
    thigh_l: 14.95122617
    shank_l: 14.89587348
    foot_l: 6.617757834
    toes_l: 6.017382707
criteria:
  min_act: 4.28967564
  min_stress: 2553.863167
  min_cot: 3.544517913
  max_speed: -5.509897729
  passive_moment_integral: 352.0144526
  grf_impulse_imbalance: 0.5890068794
muscles:
  BF: {energy_j: 22.11775045, peak_stress_n_per_cm2: 25.60143947, peak_sec_strain: 0.03200089964}
  GAS: {energy_j: 33.4215908, peak_stress_n_per_cm2: 35.76799634, peak_sec_strain: 0.03782485749}
  GLU: {energy_j: 38.68981506, peak_stress_n_per_cm2: 26.08394488, peak_sec_strain: 0.03230104944}
  HAM: {energy_j: 59.39186451, peak_stress_n_per_cm2: 32.31763676, peak_sec_strain: 0.03595421335}
  ILP: {energy_j: 34.35163787, peak_stress_n_per_cm2: 36.3133943, peak_sec_strain: 0.03811214704}
  RF: {energy_j: 20.06244061, peak_stress_n_per_cm2: 18.27417695, peak_sec_strain: 0.02703640282}
  SOL: {energy_j: 17.92136113, peak_stress_n_per_cm2: 19.46092525, peak_sec_strain: 0.02790048397}
  TA: {energy_j: 30.5414971, peak_stress_n_per_cm2: 17.60063041, peak_sec_strain: 0.02653347351}
  VAS: {energy_j: 62.13482187, peak_stress_n_per_cm2: 15.49217501, peak_sec_strain: 0.02489351322}
sim_wall_time_s: 0.017122492
integrator_steps: 143
optimization:
  experiment: "sprint.yaml"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 241072
  wall_time_s: 3300.95
  threads: 2
  ranks: 1
  seed: 41
  best_cost: 9.3310029420000031
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.8860020438725276
    grf_impulse: 11.180137587754023
    periodicity: 0
    passive_moments: 0.03686739811850747
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 5.8000000000000007, upper: 7, optimum: 5.8000025278026799, of_upper: 0.82857178968609713, fired: false}
  repeats: 0
  final: attempt_0
