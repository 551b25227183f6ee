# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2606934648
target_time_s: 0.2606934648
speed_m_per_s: 5.783930671
stride_length_m: 3.015665853
stride_frequency_hz: 1.91796139
stance_fraction: 0.2474856641
flight_fraction: 0.5033554722
toe_off_fraction: 0.2646630968
metabolic_power_w_per_kg: 22.03633565
cot_j_per_m_kg: 3.809923892
muscle_energy_step_j: 320.3731007
peak_vgrf_bw: 4.021827738
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -4.808796652
knee_flexion_stance_max_deg: 8.289049841
knee_flexion_swing_max_deg: 72.52506377
knee_rom_stance_deg: 22.61266793
knee_rom_swing_deg: 77.21678327
external_work_j_per_m_kg: 0.9309924336
com_vertical_excursion_m: 0.03888827631
com_vertical_velocity_change_m_per_s: -0.9278232862
com_height_change_m: -0.01535301346
peak_knee_contact_bw: 9.19592159
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.93290203
    thigh_r: 1.977129569
    shank_r: 1.860052418
    foot_r: -1.756736877
    toes_r: -1.729056597
    thigh_l: -1.863230054
    shank_l: -1.242394821
    foot_l: -1.192399717
    toes_l: -1.23045637
  velocity_error_deg_per_s:
    trunk: 14.71795018
    thigh_r: 13.0711787
    shank_r: 13.87468209
    foot_r: -10.30261754
    toes_r: -4.177865007
    thigh_l: 11.31808275
    shank_l: 12.54262668
    foot_l: 11.41936482
    toes_l: 11.31067743
criteria:
  min_act: 5.359421685
  min_stress: 3643.070452
  min_cot: 3.48315649
  max_speed: -5.783930671
  passive_moment_integral: 289.1217901
  grf_impulse_imbalance: 0.02863519457
muscles:
  BF: {energy_j: 23.00426798, peak_stress_n_per_cm2: 38.19109114, peak_sec_strain: 0.03908508173}
  GAS: {energy_j: 32.23963353, peak_stress_n_per_cm2: 42.36158709, peak_sec_strain: 0.04116385997}
  GLU: {energy_j: 42.14667944, peak_stress_n_per_cm2: 32.12159854, peak_sec_strain: 0.0358449529}
  HAM: {energy_j: 56.29157696, peak_stress_n_per_cm2: 35.58212023, peak_sec_strain: 0.03772644708}
  ILP: {energy_j: 38.72848074, peak_stress_n_per_cm2: 39.61507826, peak_sec_strain: 0.03980707387}
  RF: {energy_j: 14.88705193, peak_stress_n_per_cm2: 43.26559304, peak_sec_strain: 0.04160076574}
  SOL: {energy_j: 20.76478562, peak_stress_n_per_cm2: 24.22177816, peak_sec_strain: 0.03112669476}
  TA: {energy_j: 30.16281322, peak_stress_n_per_cm2: 35.89902137, peak_sec_strain: 0.03789407414}
  VAS: {energy_j: 62.14781126, peak_stress_n_per_cm2: 12.41628043, peak_sec_strain: 0.02228566668}
sim_wall_time_s: 0.00717772
integrator_steps: 125
optimization:
  experiment: "studies/study2/removal_steady.yaml"
  variant: "no_activation_dynamics"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 157891
  wall_time_s: 1500.48
  threads: 1
  ranks: 1
  seed: 43
  best_cost: -1.949500289512345
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.9797811640515341
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.030280874539189064
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 5.972601257577594, of_upper: 0.85322875108251339, fired: false}
  repeats: 0
  final: attempt_0
