# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.348116876
target_time_s: 0.348116876
speed_m_per_s: 3.053187537
stride_length_m: 2.125732214
stride_frequency_hz: 1.436299227
stance_fraction: 0.3529987938
flight_fraction: 0.2926856465
toe_off_fraction: 0.3514131909
metabolic_power_w_per_kg: 16.06658181
cot_j_per_m_kg: 5.262232214
muscle_energy_step_j: 301.0415497
peak_vgrf_bw: 2.863358503
impact_peak_bw: 2.863358503
impact_peak_distinct: true
loading_rate_bw_per_s: 174.4945275
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 37.38119953
knee_flexion_swing_max_deg: 100.7737236
knee_rom_stance_deg: 24.05189953
knee_rom_swing_deg: 87.95097485
external_work_j_per_m_kg: 1.00337966
com_vertical_excursion_m: 0.04990069821
peak_knee_contact_bw: 9.944678878
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.957255218
    thigh_r: 1.985704839
    shank_r: 1.905954352
    foot_r: -0.7283135127
    toes_r: -0.6814590577
    thigh_l: -1.914682089
    shank_l: 1.993862818
    foot_l: 1.912673364
    toes_l: 1.862375695
  velocity_error_deg_per_s:
    trunk: 6.043429916
    thigh_r: 13.78919933
    shank_r: 11.27980401
    foot_r: -2.741628932
    toes_r: 6.068426938
    thigh_l: 13.64078958
    shank_l: 14.1451201
    foot_l: -10.98843274
    toes_l: -11.80807439
criteria:
  min_act: 1.487982775
  min_stress: 1218.595957
  min_cot: 4.643207022
  max_speed: -3.053187537
  passive_moment_integral: 92.48955826
  grf_impulse_imbalance: 0.02956733722
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.359907361
  grf_x: 2.358944918
  grf_y: 4.969360908
  hip: 0.4678628877
  knee: 1.074563544
  mean: 2.046127924
rmse_abs:
  ankle_deg: 5.497838798
  grf_x_bw: 0.0409251992
  grf_y_bw: 0.2327724369
  hip_deg: 3.766365128
  knee_deg: 7.752677117
muscles:
  BF: {energy_j: 12.57821066, peak_stress_n_per_cm2: 10.00110878, peak_sec_strain: 0.02000110875}
  GAS: {energy_j: 37.45559755, peak_stress_n_per_cm2: 20.43457549, peak_sec_strain: 0.02858991104}
  GLU: {energy_j: 41.39919272, peak_stress_n_per_cm2: 25.25763715, peak_sec_strain: 0.03178530254}
  HAM: {energy_j: 51.59836131, peak_stress_n_per_cm2: 16.81139288, peak_sec_strain: 0.0259317478}
  ILP: {energy_j: 37.35164929, peak_stress_n_per_cm2: 21.31985263, peak_sec_strain: 0.02920263838}
  RF: {energy_j: 15.09976093, peak_stress_n_per_cm2: 16.47059856, peak_sec_strain: 0.02566756596}
  SOL: {energy_j: 23.96952606, peak_stress_n_per_cm2: 22.90964037, peak_sec_strain: 0.03027186069}
  TA: {energy_j: 32.5989298, peak_stress_n_per_cm2: 15.54867107, peak_sec_strain: 0.0249388621}
  VAS: {energy_j: 48.99032137, peak_stress_n_per_cm2: 28.21521683, peak_sec_strain: 0.03359476999}
sim_wall_time_s: 0.044221375
integrator_steps: 169
optimization:
  experiment: "minact.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 99294
  wall_time_s: 3502.12
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.4461441626512701
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 0.43824019423590416
    periodicity: 0
    passive_moments: 0.007903968415365923
    grf_impulse: 0
    speed_range: 0
    failure: 0
