# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3654640406
target_time_s: 0.3654640406
speed_m_per_s: 3.04733698
stride_length_m: 2.227384171
stride_frequency_hz: 1.368123658
stance_fraction: 0.3387872078
flight_fraction: 0.3234844644
toe_off_fraction: 0.3517235158
metabolic_power_w_per_kg: 15.12740758
cot_j_per_m_kg: 4.96414006
muscle_energy_step_j: 295.105584
peak_vgrf_bw: 3.135672392
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 27.70929748
knee_flexion_swing_max_deg: 92.14780347
knee_rom_stance_deg: 15.33189407
knee_rom_swing_deg: 76.87364992
external_work_j_per_m_kg: 0.6815931722
com_vertical_excursion_m: 0.05332389485
peak_knee_contact_bw: 8.396803407
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -0.83161483
    thigh_r: 1.827052929
    shank_r: -0.9316662721
    foot_r: -0.04119560535
    toes_r: -0.0363112061
    thigh_l: -0.396871301
    shank_l: 0.07714407713
    foot_l: 0.6078120975
    toes_l: 0.5786133987
  velocity_error_deg_per_s:
    trunk: 14.16793665
    thigh_r: -0.01849991966
    shank_r: -9.294041394
    foot_r: -10.58629489
    toes_r: -9.798777229
    thigh_l: 6.595687974
    shank_l: -4.38980484
    foot_l: -2.17613071
    toes_l: -2.069667309
criteria:
  min_act: 2.147456342
  min_stress: 1365.873788
  min_cot: 4.343926407
  max_speed: -3.04733698
  passive_moment_integral: 109.7705425
  grf_impulse_imbalance: 1.100706345
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.485687757
  grf_x: 4.342997431
  grf_y: 7.969832756
  hip: 0.3905019085
  knee: 1.42592428
  mean: 3.122988827
rmse_abs:
  ankle_deg: 6.006344275
  grf_x_bw: 0.07534641169
  grf_y_bw: 0.3733191102
  hip_deg: 3.143597856
  knee_deg: 10.28764711
muscles:
  BF: {energy_j: 13.84796662, peak_stress_n_per_cm2: 13.20053276, peak_sec_strain: 0.02373231376}
  GAS: {energy_j: 36.49167153, peak_stress_n_per_cm2: 22.03237034, peak_sec_strain: 0.03066019897}
  GLU: {energy_j: 38.44000348, peak_stress_n_per_cm2: 21.34112408, peak_sec_strain: 0.03017537724}
  HAM: {energy_j: 56.39950286, peak_stress_n_per_cm2: 18.80797659, peak_sec_strain: 0.02832796618}
  ILP: {energy_j: 37.68424922, peak_stress_n_per_cm2: 25.62196407, peak_sec_strain: 0.03306363259}
  RF: {energy_j: 16.69042751, peak_stress_n_per_cm2: 13.92927016, peak_sec_strain: 0.02437858619}
  SOL: {energy_j: 17.74102515, peak_stress_n_per_cm2: 21.47983893, peak_sec_strain: 0.03027330716}
  TA: {energy_j: 33.80318162, peak_stress_n_per_cm2: 19.90269007, peak_sec_strain: 0.0291407127}
  VAS: {energy_j: 44.00755605, peak_stress_n_per_cm2: 23.91470791, peak_sec_strain: 0.03194308766}
sim_wall_time_s: 0.035192892
integrator_steps: 165
optimization:
  experiment: "older_half.yaml"
  optimizer: cmaes
  decision_variables: 194
  evaluations: 43567
  wall_time_s: 1502.07
  threads: 2
  ranks: 1
  seed: 31
  best_cost: 23.228683847846781
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 1.4601859316816463
    periodicity: 0
    passive_moments: 0.012080808813212192
    grf_impulse: 21.414126890233131
    target_speed: 0.34229021711879132
    failure: 0
