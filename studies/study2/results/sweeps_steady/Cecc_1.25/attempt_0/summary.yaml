# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2623880809
target_time_s: 0.2623880809
speed_m_per_s: 4.751249782
stride_length_m: 2.493342624
stride_frequency_hz: 1.905574363
stance_fraction: 0.3149872224
flight_fraction: 0.3682050191
toe_off_fraction: 0.3382411961
metabolic_power_w_per_kg: 22.35387792
cot_j_per_m_kg: 4.704841662
muscle_energy_step_j: 327.538137
peak_vgrf_bw: 4.2131815
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 0.5611864636
knee_flexion_stance_max_deg: 8.011296203
knee_flexion_swing_max_deg: 82.0482494
knee_rom_stance_deg: 22.25029952
knee_rom_swing_deg: 81.47892037
external_work_j_per_m_kg: 0.9442238275
com_vertical_excursion_m: 0.02383526807
com_vertical_velocity_change_m_per_s: -0.7677885522
com_height_change_m: -0.01986855357
peak_knee_contact_bw: 9.442474654
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.99623389
    thigh_r: 1.980694632
    shank_r: 1.972552067
    foot_r: -1.47745349
    toes_r: -1.429077964
    thigh_l: -1.756986178
    shank_l: 0.3409602117
    foot_l: -1.466813532
    toes_l: -1.496572304
  velocity_error_deg_per_s:
    trunk: 14.96192336
    thigh_r: 14.25547234
    shank_r: 14.04684186
    foot_r: 7.72104868
    toes_r: 12.47515861
    thigh_l: 5.985754513
    shank_l: -6.293548199
    foot_l: 14.70009561
    toes_l: 14.25525922
criteria:
  min_act: 4.645797497
  min_stress: 3005.305023
  min_cot: 4.307051588
  max_speed: -4.751249782
  passive_moment_integral: 294.2606259
  grf_impulse_imbalance: 0.02996591055
muscles:
  BF: {energy_j: 22.41849335, peak_stress_n_per_cm2: 26.74617403, peak_sec_strain: 0.0327085059}
  GAS: {energy_j: 35.34485351, peak_stress_n_per_cm2: 32.97589682, peak_sec_strain: 0.03631853343}
  GLU: {energy_j: 43.71462734, peak_stress_n_per_cm2: 29.42024543, peak_sec_strain: 0.03430466174}
  HAM: {energy_j: 57.75229778, peak_stress_n_per_cm2: 29.59082832, peak_sec_strain: 0.0344039693}
  ILP: {energy_j: 39.00702227, peak_stress_n_per_cm2: 34.98568042, peak_sec_strain: 0.03740891895}
  RF: {energy_j: 22.12678846, peak_stress_n_per_cm2: 28.13550285, peak_sec_strain: 0.03354728177}
  SOL: {energy_j: 18.45057554, peak_stress_n_per_cm2: 18.76552985, peak_sec_strain: 0.02739745989}
  TA: {energy_j: 30.99587489, peak_stress_n_per_cm2: 19.37984983, peak_sec_strain: 0.0278423058}
  VAS: {energy_j: 57.72760384, peak_stress_n_per_cm2: 13.51838375, peak_sec_strain: 0.02325371691}
sim_wall_time_s: 0.01259229
integrator_steps: 140
optimization:
  experiment: "studies/study2/sweeps_steady.yaml"
  variant: "Cecc_1.25"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 174079
  wall_time_s: 1500.4
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.5954858206194356
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.626304905861286
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.030819085241850494
    failure: 0
