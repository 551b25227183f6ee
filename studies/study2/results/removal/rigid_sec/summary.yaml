# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2647181019
target_time_s: 0.2647181019
speed_m_per_s: 3.755440935
stride_length_m: 1.988266392
stride_frequency_hz: 1.888801697
stance_fraction: 0.3561445804
flight_fraction: 0.2859828852
toe_off_fraction: 0.3559197668
metabolic_power_w_per_kg: 22.40939516
cot_j_per_m_kg: 5.967180831
muscle_energy_step_j: 331.3431757
peak_vgrf_bw: 4.984203026
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 5.504400799
knee_flexion_stance_max_deg: 12.04966073
knee_flexion_swing_max_deg: 70.44795451
knee_rom_stance_deg: 26.42807361
knee_rom_swing_deg: 64.32114545
external_work_j_per_m_kg: 1.001267696
com_vertical_excursion_m: 0.03113235501
peak_knee_contact_bw: 10.98199277
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 0.9135753145
    thigh_r: 1.477406372
    shank_r: 0.8549981181
    foot_r: -1.377147678
    toes_r: -1.347744707
    thigh_l: 1.301343118
    shank_l: 1.597481228
    foot_l: 1.102320443
    toes_l: 1.053762633
  velocity_error_deg_per_s:
    trunk: 13.07993703
    thigh_r: 10.38470297
    shank_r: 2.709201833
    foot_r: -9.487211886
    toes_r: -8.036037764
    thigh_l: 14.34568042
    shank_l: -2.239435589
    foot_l: 2.471530857
    toes_l: 2.00697129
criteria:
  min_act: 4.319955457
  min_stress: 3166.709023
  min_cot: 5.463911033
  max_speed: -3.755440935
  passive_moment_integral: 332.7515549
  grf_impulse_imbalance: 0.4689149822
muscles:
  BF: {energy_j: 22.15902267, peak_stress_n_per_cm2: 22.49570243, peak_sec_strain: 0}
  GAS: {energy_j: 39.47395244, peak_stress_n_per_cm2: 32.27793371, peak_sec_strain: 0}
  GLU: {energy_j: 33.51684448, peak_stress_n_per_cm2: 19.51050599, peak_sec_strain: 0}
  HAM: {energy_j: 63.43006603, peak_stress_n_per_cm2: 30.12829421, peak_sec_strain: 0}
  ILP: {energy_j: 34.31999562, peak_stress_n_per_cm2: 35.16182635, peak_sec_strain: 0}
  RF: {energy_j: 26.01308576, peak_stress_n_per_cm2: 18.70490832, peak_sec_strain: 0}
  SOL: {energy_j: 22.00540145, peak_stress_n_per_cm2: 25.38294571, peak_sec_strain: 0}
  TA: {energy_j: 29.95800345, peak_stress_n_per_cm2: 22.0614353, peak_sec_strain: 0}
  VAS: {energy_j: 60.46680374, peak_stress_n_per_cm2: 18.49798643, peak_sec_strain: 0}
sim_wall_time_s: 0.010101438
integrator_steps: 141
optimization:
  experiment: "studies/study2/removal.yaml"
  variant: "rigid_sec"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 36538
  wall_time_s: 320.584
  threads: 1
  ranks: 1
  seed: 43
  best_cost: 7.5277004618292587
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2854495756920945
    grf_impulse: 8.7782996442589791
    periodicity: 0
    passive_moments: 0.034850393262374421
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 4.0328682430232732, of_upper: 0.44809647144703035, fired: false}
  repeats: 0
  final: attempt_0
