# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2674276611
target_time_s: 0.2674276611
speed_m_per_s: 5.510400863
stride_length_m: 2.94726723
stride_frequency_hz: 1.869664484
stance_fraction: 0.2693866869
flight_fraction: 0.4595345576
toe_off_fraction: 0.3213088282
metabolic_power_w_per_kg: 21.42603474
cot_j_per_m_kg: 3.888289668
muscle_energy_step_j: 318.6930408
peak_vgrf_bw: 5.242192758
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 3.831222222
knee_flexion_stance_max_deg: 4.954155645
knee_flexion_swing_max_deg: 83.39493966
knee_rom_stance_deg: 20.30487417
knee_rom_swing_deg: 80.59684063
external_work_j_per_m_kg: 0.8409255717
com_vertical_excursion_m: 0.0291593388
peak_knee_contact_bw: 11.18681868
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.996955821
    thigh_r: 0.9658972347
    shank_r: 1.999020423
    foot_r: -1.946419569
    toes_r: -1.893750711
    thigh_l: -1.767412156
    shank_l: 1.085695509
    foot_l: 0.6006320506
    toes_l: 0.5430642386
  velocity_error_deg_per_s:
    trunk: 0.09676422647
    thigh_r: 13.7717915
    shank_r: 14.934328
    foot_r: -13.70618548
    toes_r: -8.816663388
    thigh_l: 14.99628235
    shank_l: 14.96625855
    foot_l: 6.815310944
    toes_l: 6.2153072
criteria:
  min_act: 4.291164621
  min_stress: 2554.537431
  min_cot: 3.545301917
  max_speed: -5.510400863
  passive_moment_integral: 352.2394777
  grf_impulse_imbalance: 0.5872385184
muscles:
  BF: {energy_j: 22.11692199, peak_stress_n_per_cm2: 25.59637879, peak_sec_strain: 0.03199773666}
  GAS: {energy_j: 33.42665502, peak_stress_n_per_cm2: 35.78395925, peak_sec_strain: 0.03783329697}
  GLU: {energy_j: 38.69556441, peak_stress_n_per_cm2: 26.07128571, peak_sec_strain: 0.03229321025}
  HAM: {energy_j: 59.39701206, peak_stress_n_per_cm2: 32.3468593, peak_sec_strain: 0.03597046511}
  ILP: {energy_j: 34.36648754, peak_stress_n_per_cm2: 36.31087491, peak_sec_strain: 0.03811082496}
  RF: {energy_j: 20.06068913, peak_stress_n_per_cm2: 18.28078939, peak_sec_strain: 0.02704129389}
  SOL: {energy_j: 17.92831093, peak_stress_n_per_cm2: 19.47279064, peak_sec_strain: 0.02790898818}
  TA: {energy_j: 30.54366986, peak_stress_n_per_cm2: 17.59417331, peak_sec_strain: 0.02652860593}
  VAS: {energy_j: 62.15772989, peak_stress_n_per_cm2: 15.49620598, peak_sec_strain: 0.02489675158}
sim_wall_time_s: 0.009773369
integrator_steps: 143
optimization:
  experiment: "sprint.yaml"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 477490
  wall_time_s: 3500.41
  threads: 2
  ranks: 1
  seed: 41
  best_cost: 9.2954870706490702
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.8861742632970988
    grf_impulse: 11.144770368363677
    periodicity: 0
    passive_moments: 0.036890965582492469
    failure: 0
