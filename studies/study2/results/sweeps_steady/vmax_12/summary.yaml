# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2626062359
target_time_s: 0.2626062359
speed_m_per_s: 4.796212265
stride_length_m: 2.519030499
stride_frequency_hz: 1.903991344
stance_fraction: 0.3033646087
flight_fraction: 0.3914759613
toe_off_fraction: 0.3412188841
metabolic_power_w_per_kg: 22.26242249
cot_j_per_m_kg: 4.641667479
muscle_energy_step_j: 326.3454364
peak_vgrf_bw: 4.162375412
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 1.165448335
knee_flexion_stance_max_deg: 6.332662087
knee_flexion_swing_max_deg: 91.24685235
knee_rom_stance_deg: 21.52527204
knee_rom_swing_deg: 90.08431578
external_work_j_per_m_kg: 0.9650919674
com_vertical_excursion_m: 0.02346684001
com_vertical_velocity_change_m_per_s: -0.7850476954
com_height_change_m: -0.01877165605
peak_knee_contact_bw: 9.661605236
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.999075934
    thigh_r: 1.991810214
    shank_r: 1.994721973
    foot_r: -1.998722145
    toes_r: -1.943453815
    thigh_l: -1.909775608
    shank_l: 1.524254921
    foot_l: 1.48605107
    toes_l: 1.444655492
  velocity_error_deg_per_s:
    trunk: 14.97615793
    thigh_r: 14.74484632
    shank_r: 14.85067059
    foot_r: 4.366424304
    toes_r: 9.916280853
    thigh_l: 14.90928754
    shank_l: 10.68161054
    foot_l: -10.86166162
    toes_l: -11.67586191
criteria:
  min_act: 4.531907066
  min_stress: 2826.130431
  min_cot: 4.247606521
  max_speed: -4.796212265
  passive_moment_integral: 362.9745229
  grf_impulse_imbalance: 0.029986994
muscles:
  BF: {energy_j: 22.94452868, peak_stress_n_per_cm2: 26.9920216, peak_sec_strain: 0.03285849101}
  GAS: {energy_j: 34.25887385, peak_stress_n_per_cm2: 35.01309753, peak_sec_strain: 0.03742357289}
  GLU: {energy_j: 41.16095986, peak_stress_n_per_cm2: 26.42958506, peak_sec_strain: 0.03251435687}
  HAM: {energy_j: 57.06239016, peak_stress_n_per_cm2: 32.08238941, peak_sec_strain: 0.03582311498}
  ILP: {energy_j: 36.63203022, peak_stress_n_per_cm2: 33.41824599, peak_sec_strain: 0.03656131616}
  RF: {energy_j: 21.36844987, peak_stress_n_per_cm2: 27.89276767, peak_sec_strain: 0.03340225587}
  SOL: {energy_j: 19.22073201, peak_stress_n_per_cm2: 18.57158527, peak_sec_strain: 0.02725551583}
  TA: {energy_j: 30.1671069, peak_stress_n_per_cm2: 18.49846427, peak_sec_strain: 0.02720181191}
  VAS: {energy_j: 63.53036486, peak_stress_n_per_cm2: 14.74716354, peak_sec_strain: 0.02428757999}
sim_wall_time_s: 0.016446201
integrator_steps: 140
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_12"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 138359
  wall_time_s: 1500.8
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.6036793456059575
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.6416951104663888
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.03801576486043131
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 4.9292473435654856, of_upper: 0.70417819193792652, fired: false}
  repeats: 0
  final: attempt_0
