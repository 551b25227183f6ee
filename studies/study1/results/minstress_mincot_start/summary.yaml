# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3530064842
target_time_s: 0.3530064842
speed_m_per_s: 3.049949576
stride_length_m: 2.153303954
stride_frequency_hz: 1.416404577
stance_fraction: 0.3587563311
flight_fraction: 0.2811133971
toe_off_fraction: 0.3526432673
metabolic_power_w_per_kg: 14.14356988
cot_j_per_m_kg: 4.637312694
muscle_energy_step_j: 263.8609671
peak_vgrf_bw: 3.799616117
impact_peak_bw: 3.799616117
impact_peak_distinct: true
loading_rate_bw_per_s: 252.4751721
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 31.78982441
knee_flexion_swing_max_deg: 105.0692523
knee_rom_stance_deg: 19.07532173
knee_rom_swing_deg: 91.74087109
external_work_j_per_m_kg: 0.9518697273
com_vertical_excursion_m: 0.04482302827
com_vertical_velocity_change_m_per_s: -0.4341564081
com_height_change_m: -0.02003906118
peak_knee_contact_bw: 8.160562071
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.195129115
    thigh_r: 1.995522483
    shank_r: 1.996297235
    foot_r: -0.7696798592
    toes_r: -0.6540261982
    thigh_l: -1.957158319
    shank_l: 1.988493987
    foot_l: -1.855034978
    toes_l: -1.887595481
  velocity_error_deg_per_s:
    trunk: 6.17423464
    thigh_r: 14.9444895
    shank_r: 14.82264166
    foot_r: -14.93801649
    toes_r: -0.08012212133
    thigh_l: -14.90658994
    shank_l: 14.35069877
    foot_l: -14.76302922
    toes_l: -14.77594653
criteria:
  min_act: 1.306730206
  min_stress: 665.2811262
  min_cot: 4.017630318
  max_speed: -3.049949576
  passive_moment_integral: 98.26539853
  grf_impulse_imbalance: 0.02993756614
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.417241441
  grf_x: 3.6402868
  grf_y: 8.937901073
  hip: 0.7739694816
  knee: 1.591176738
  mean: 3.472115107
rmse_abs:
  ankle_deg: 9.77243315
  grf_x_bw: 0.06315512553
  grf_y_bw: 0.4186649053
  hip_deg: 6.230568277
  knee_deg: 11.47989763
muscles:
  BF: {energy_j: 9.995934119, peak_stress_n_per_cm2: 6.291174072, peak_sec_strain: 0.01586338435}
  GAS: {energy_j: 43.8747187, peak_stress_n_per_cm2: 19.24737106, peak_sec_strain: 0.0277469789}
  GLU: {energy_j: 21.3255307, peak_stress_n_per_cm2: 13.44527373, peak_sec_strain: 0.02319075046}
  HAM: {energy_j: 48.01395399, peak_stress_n_per_cm2: 17.63889921, peak_sec_strain: 0.02656230323}
  ILP: {energy_j: 37.62242002, peak_stress_n_per_cm2: 19.12222021, peak_sec_strain: 0.02765662323}
  RF: {energy_j: 5.347474893, peak_stress_n_per_cm2: 2.996987732, peak_sec_strain: 0.01094895008}
  SOL: {energy_j: 27.25776844, peak_stress_n_per_cm2: 17.50393652, peak_sec_strain: 0.02646048833}
  TA: {energy_j: 22.06357493, peak_stress_n_per_cm2: 14.31373951, peak_sec_strain: 0.02392797782}
  VAS: {energy_j: 48.35959126, peak_stress_n_per_cm2: 27.21946882, peak_sec_strain: 0.03299664654}
sim_wall_time_s: 0.014215585
integrator_steps: 174
optimization:
  experiment: "minstress_mincot_start.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 316579
  wall_time_s: 3500.45
  threads: 1
  ranks: 1
  seed: 21
  best_cost: 0.41989326215025763
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_stress: 0.40746085964258716
    periodicity: 0
    passive_moments: 0.012429859911653424
    grf_impulse: 0
    speed_range: 2.5425960170757068e-06
    failure: 0
