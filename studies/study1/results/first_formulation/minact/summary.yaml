# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3814899761
target_time_s: 0.3814899761
speed_m_per_s: 2.537552599
stride_length_m: 1.936101761
stride_frequency_hz: 1.310650427
stance_fraction: 0.283756448
flight_fraction: 0.4324871041
toe_off_fraction: 0.3157927165
metabolic_power_w_per_kg: 15.16825992
cot_j_per_m_kg: 5.977515471
muscle_energy_step_j: 308.9969066
peak_vgrf_bw: 4.145779449
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 26.54043729
knee_flexion_swing_max_deg: 82.15818181
knee_rom_stance_deg: 23.20857063
knee_rom_swing_deg: 80.66485812
external_work_j_per_m_kg: 0.4775741154
com_vertical_excursion_m: 0.0893181272
peak_knee_contact_bw: 10.16420562
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -0.952357869
    thigh_r: -0.4853139057
    shank_r: -1.006570937
    foot_r: -1.10310357
    toes_r: -1.100032403
    thigh_l: -2.311604999
    shank_l: -1.046851969
    foot_l: 1.620780184
    toes_l: 1.594666579
  velocity_error_deg_per_s:
    trunk: -11.13651213
    thigh_r: -13.33138369
    shank_r: 9.198672069
    foot_r: -9.571300383
    toes_r: -9.793430648
    thigh_l: -19.57772778
    shank_l: -0.8453665086
    foot_l: 0.3716656963
    toes_l: 0.522640172
criteria:
  min_act: 1.258666364
  min_stress: 1212.572808
  min_cot: 5.232703324
  max_speed: -2.537552599
  passive_moment_integral: 85.87884872
  grf_impulse_imbalance: 7.679865603
reference: "data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.241492895
  grf_x: 7.807857164
  grf_y: 11.8681339
  hip: 1.493559861
  knee: 3.1917313
  mean: 5.320555024
rmse_abs:
  ankle_deg: 9.061916241
  grf_x_bw: 0.1354580632
  grf_y_bw: 0.5559214759
  hip_deg: 12.02337677
  knee_deg: 23.02745365
muscles:
  BF: {energy_j: 22.45685684, peak_stress_n_per_cm2: 15.30023254, peak_sec_strain: 0.02473882118}
  GAS: {energy_j: 33.44347724, peak_stress_n_per_cm2: 20.37566302, peak_sec_strain: 0.02854866922}
  GLU: {energy_j: 40.08618834, peak_stress_n_per_cm2: 20.73781229, peak_sec_strain: 0.02880125726}
  HAM: {energy_j: 44.68033874, peak_stress_n_per_cm2: 15.21546232, peak_sec_strain: 0.02467019442}
  ILP: {energy_j: 34.47024074, peak_stress_n_per_cm2: 19.98430366, peak_sec_strain: 0.02827316932}
  RF: {energy_j: 14.41493512, peak_stress_n_per_cm2: 13.52418224, peak_sec_strain: 0.02325870343}
  SOL: {energy_j: 16.96650309, peak_stress_n_per_cm2: 15.66703915, peak_sec_strain: 0.02503360797}
  TA: {energy_j: 29.76698284, peak_stress_n_per_cm2: 11.19379336, peak_sec_strain: 0.02116014487}
  VAS: {energy_j: 72.71138367, peak_stress_n_per_cm2: 26.31092331, peak_sec_strain: 0.03244128426}
sim_wall_time_s: 0.051439753
integrator_steps: 166
optimization:
  experiment: "minact.yaml"
  optimizer: cmaes
  evaluations: 38152
  wall_time_s: 3506.7
  threads: 2
  seed: 21
  best_cost: 0.26997486260571407
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 0.26228399903409355
    periodicity: 0
    passive_moments: 0.00769086357162054
    failure: 0
