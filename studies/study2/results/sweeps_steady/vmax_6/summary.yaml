# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2681167435
target_time_s: 0.2681167435
speed_m_per_s: 3.566469944
stride_length_m: 1.912460615
stride_frequency_hz: 1.86485929
stance_fraction: 0.3450605461
flight_fraction: 0.3081170593
toe_off_fraction: 0.3629315936
metabolic_power_w_per_kg: 17.89914991
cot_j_per_m_kg: 5.018730059
muscle_energy_step_j: 261.8315896
peak_vgrf_bw: 3.370732312
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 9.166359519
knee_flexion_stance_max_deg: 9.745789744
knee_flexion_swing_max_deg: 74.08110683
knee_rom_stance_deg: 20.32838601
knee_rom_swing_deg: 64.33531709
external_work_j_per_m_kg: 0.8666113913
com_vertical_excursion_m: 0.02346220187
com_vertical_velocity_change_m_per_s: -0.7504482883
com_height_change_m: -0.01493066293
peak_knee_contact_bw: 8.154030775
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.993325236
    thigh_r: 1.992140185
    shank_r: -1.883798233
    foot_r: -1.971296805
    toes_r: -1.928964143
    thigh_l: -1.838345327
    shank_l: -0.3700452664
    foot_l: -1.913890651
    toes_l: -1.944429365
  velocity_error_deg_per_s:
    trunk: 14.90435525
    thigh_r: 14.78452627
    shank_r: 14.55353397
    foot_r: -13.67014448
    toes_r: -8.78617917
    thigh_l: 14.81051644
    shank_l: 13.16575414
    foot_l: -4.567427224
    toes_l: -4.919649498
criteria:
  min_act: 4.408669263
  min_stress: 2436.956879
  min_cot: 4.488794288
  max_speed: -3.566469944
  passive_moment_integral: 149.8917967
  grf_impulse_imbalance: 0.02983927476
muscles:
  BF: {energy_j: 19.21901594, peak_stress_n_per_cm2: 22.25853832, peak_sec_strain: 0.02983859134}
  GAS: {energy_j: 27.68338753, peak_stress_n_per_cm2: 33.92771875, peak_sec_strain: 0.03683895689}
  GLU: {energy_j: 35.09636913, peak_stress_n_per_cm2: 26.56020177, peak_sec_strain: 0.03259460187}
  HAM: {energy_j: 43.22505424, peak_stress_n_per_cm2: 27.52926836, peak_sec_strain: 0.03318389261}
  ILP: {energy_j: 30.79235473, peak_stress_n_per_cm2: 35.4095653, peak_sec_strain: 0.037634859}
  RF: {energy_j: 17.27050128, peak_stress_n_per_cm2: 31.00019312, peak_sec_strain: 0.03521374336}
  SOL: {energy_j: 17.32323643, peak_stress_n_per_cm2: 18.70064224, peak_sec_strain: 0.02735005782}
  TA: {energy_j: 23.32641501, peak_stress_n_per_cm2: 21.85766745, peak_sec_strain: 0.02956849559}
  VAS: {energy_j: 47.89525534, peak_stress_n_per_cm2: 17.95196159, peak_sec_strain: 0.02679698609}
sim_wall_time_s: 0.007619557
integrator_steps: 142
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_6"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 157226
  wall_time_s: 1500.41
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.2050679465415746
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2207667103399251
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.01569876379835064
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 3.7925857035033133, of_upper: 0.5417979576433305, fired: false}
  repeats: 0
  final: attempt_0
