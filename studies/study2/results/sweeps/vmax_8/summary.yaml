# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2677622858
target_time_s: 0.2677622858
speed_m_per_s: 3.749447186
stride_length_m: 2.007921098
stride_frequency_hz: 1.867327949
stance_fraction: 0.3440333592
flight_fraction: 0.3102039946
toe_off_fraction: 0.3674858502
metabolic_power_w_per_kg: 19.1037692
cot_j_per_m_kg: 5.095089556
muscle_energy_step_j: 281.1610894
peak_vgrf_bw: 3.630759627
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 8.82453512
knee_flexion_stance_max_deg: 11.80393179
knee_flexion_swing_max_deg: 76.61364313
knee_rom_stance_deg: 23.2318061
knee_rom_swing_deg: 64.80971135
external_work_j_per_m_kg: 0.8605282238
com_vertical_excursion_m: 0.02529854811
peak_knee_contact_bw: 9.008984197
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.869856267
    thigh_r: 1.942736765
    shank_r: -1.914946164
    foot_r: -1.234678981
    toes_r: -1.181784881
    thigh_l: -1.675040715
    shank_l: 1.232872878
    foot_l: -0.287963766
    toes_l: -0.3500244096
  velocity_error_deg_per_s:
    trunk: 14.7578242
    thigh_r: 13.56771714
    shank_r: 9.959904394
    foot_r: -12.91537788
    toes_r: -5.607977918
    thigh_l: 13.51902595
    shank_l: 12.59741255
    foot_l: 0.2719224383
    toes_l: -0.5257328542
criteria:
  min_act: 4.066098643
  min_stress: 2375.951883
  min_cot: 4.591015247
  max_speed: -3.749447186
  passive_moment_integral: 176.1583529
  grf_impulse_imbalance: 0.1767410587
muscles:
  BF: {energy_j: 18.45805298, peak_stress_n_per_cm2: 18.6296988, peak_sec_strain: 0.02729813052}
  GAS: {energy_j: 30.61909491, peak_stress_n_per_cm2: 32.13073706, peak_sec_strain: 0.03585009675}
  GLU: {energy_j: 32.06499101, peak_stress_n_per_cm2: 23.35042231, peak_sec_strain: 0.03056168995}
  HAM: {energy_j: 49.36644418, peak_stress_n_per_cm2: 29.27425766, peak_sec_strain: 0.03421944315}
  ILP: {energy_j: 37.80783077, peak_stress_n_per_cm2: 33.20160408, peak_sec_strain: 0.03644261466}
  RF: {energy_j: 17.88784842, peak_stress_n_per_cm2: 24.01192881, peak_sec_strain: 0.03099156581}
  SOL: {energy_j: 15.78977792, peak_stress_n_per_cm2: 16.60375309, peak_sec_strain: 0.02577109909}
  TA: {energy_j: 25.44166526, peak_stress_n_per_cm2: 18.20590505, peak_sec_strain: 0.02698585189}
  VAS: {energy_j: 53.72538397, peak_stress_n_per_cm2: 15.93405314, peak_sec_strain: 0.02524603188}
sim_wall_time_s: 0.01896404
integrator_steps: 137
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "vmax_8"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 60611
  wall_time_s: 560.948
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 1.6698729633440201
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2833979756552631
    grf_impulse: 2.9348211743521095
    periodicity: 0
    passive_moments: 0.018449764647173662
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 4, upper: 9, optimum: 4.0004986219798031, of_upper: 0.44449984688664479, fired: false}
  repeats: 0
  final: attempt_0
