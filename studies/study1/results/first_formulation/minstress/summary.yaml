# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3938943457
target_time_s: 0.3938943457
speed_m_per_s: 2.790697236
stride_length_m: 2.198479724
stride_frequency_hz: 1.269375927
stance_fraction: 0.3175138942
flight_fraction: 0.3649722115
toe_off_fraction: 0.361344452
metabolic_power_w_per_kg: 14.01300764
cot_j_per_m_kg: 5.021328524
muscle_energy_step_j: 291.2862338
peak_vgrf_bw: 7.383124727
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 13.33850392
knee_flexion_swing_max_deg: 114.4229639
knee_rom_stance_deg: 23.49744136
knee_rom_swing_deg: 108.3719419
external_work_j_per_m_kg: 0.5870990043
com_vertical_excursion_m: 0.1132304951
peak_knee_contact_bw: 10.77165631
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 2.165211328
    thigh_r: 1.686281284
    shank_r: 0.7361492106
    foot_r: -0.576247277
    toes_r: -0.5378122292
    thigh_l: 1.892800739
    shank_l: 0.05793255973
    foot_l: -2.050516822
    toes_l: -2.103590667
  velocity_error_deg_per_s:
    trunk: -18.48110814
    thigh_r: -14.53517176
    shank_r: 3.429829284
    foot_r: -12.38187563
    toes_r: -15.16519237
    thigh_l: -11.03543663
    shank_l: 5.744472974
    foot_l: 9.779334186
    toes_l: 9.766953307
criteria:
  min_act: 1.474766096
  min_stress: 437.22149
  min_cot: 4.344078418
  max_speed: -2.790697236
  passive_moment_integral: 185.2710957
  grf_impulse_imbalance: 3.579951275
reference: "data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 4.33193931
  grf_x: 18.71300107
  grf_y: 20.68621669
  hip: 0.8651273201
  knee: 3.241836092
  mean: 9.567624095
rmse_abs:
  ankle_deg: 17.51318119
  grf_x_bw: 0.3246507751
  grf_y_bw: 0.9689739101
  hip_deg: 6.964402298
  knee_deg: 23.38894579
muscles:
  BF: {energy_j: 21.24201487, peak_stress_n_per_cm2: 13.3807272, peak_sec_strain: 0.02313501847}
  GAS: {energy_j: 37.87074903, peak_stress_n_per_cm2: 10.72251954, peak_sec_strain: 0.02070991988}
  GLU: {energy_j: 29.30308483, peak_stress_n_per_cm2: 10.13105982, peak_sec_strain: 0.02013062785}
  HAM: {energy_j: 54.83324745, peak_stress_n_per_cm2: 13.01495644, peak_sec_strain: 0.02281661672}
  ILP: {energy_j: 29.36725979, peak_stress_n_per_cm2: 12.84902115, peak_sec_strain: 0.02267070408}
  RF: {energy_j: 11.3287972, peak_stress_n_per_cm2: 6.518135904, peak_sec_strain: 0.016146994}
  SOL: {energy_j: 21.83846128, peak_stress_n_per_cm2: 10.35801161, peak_sec_strain: 0.0203548593}
  TA: {energy_j: 22.91363704, peak_stress_n_per_cm2: 10.00904828, peak_sec_strain: 0.02000904057}
  VAS: {energy_j: 62.58898228, peak_stress_n_per_cm2: 16.49020421, peak_sec_strain: 0.02568283404}
sim_wall_time_s: 0.06662915
integrator_steps: 181
optimization:
  experiment: "minstress.yaml"
  optimizer: cmaes
  evaluations: 39197
  wall_time_s: 3501.3
  threads: 2
  seed: 21
  best_cost: 0.13101468652723655
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_stress: 0.11446597140163332
    periodicity: 0
    passive_moments: 0.016548715125603235
    failure: 0
