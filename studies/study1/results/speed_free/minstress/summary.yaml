# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.352089831
target_time_s: 0.352089831
speed_m_per_s: 3.022017564
stride_length_m: 2.128043307
stride_frequency_hz: 1.420092136
stance_fraction: 0.3519446824
flight_fraction: 0.2949050646
toe_off_fraction: 0.3526669152
metabolic_power_w_per_kg: 16.77955519
cot_j_per_m_kg: 5.552434702
muscle_energy_step_j: 319.7901192
peak_vgrf_bw: 3.259967845
impact_peak_bw: 3.259967845
impact_peak_distinct: true
loading_rate_bw_per_s: 198.1199088
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 34.76697006
knee_flexion_swing_max_deg: 111.9906965
knee_rom_stance_deg: 21.43767006
knee_rom_swing_deg: 98.76390888
external_work_j_per_m_kg: 0.9612077853
com_vertical_excursion_m: 0.04887964906
peak_knee_contact_bw: 8.825443659
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.706526671
    thigh_r: 1.927352436
    shank_r: 1.919458005
    foot_r: 1.194555178
    toes_r: 1.23213629
    thigh_l: -1.967707619
    shank_l: 0.8014207535
    foot_l: -1.755388951
    toes_l: -1.795810411
  velocity_error_deg_per_s:
    trunk: 13.77182541
    thigh_r: -10.76761955
    shank_r: 13.87819881
    foot_r: -13.0789977
    toes_r: -6.414702725
    thigh_l: -9.750659766
    shank_l: 14.01456154
    foot_l: -12.79832012
    toes_l: -12.81200068
criteria:
  min_act: 1.807499238
  min_stress: 954.8250823
  min_cot: 4.927024703
  max_speed: -3.022017564
  passive_moment_integral: 100.7696839
  grf_impulse_imbalance: 0.02796656353
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.094596972
  grf_x: 3.030579637
  grf_y: 6.666387206
  hip: 0.641430606
  knee: 1.809068916
  mean: 2.848412667
rmse_abs:
  ankle_deg: 8.468044828
  grf_x_bw: 0.05257735115
  grf_y_bw: 0.3122637346
  hip_deg: 5.163610814
  knee_deg: 13.05192909
muscles:
  BF: {energy_j: 11.88839239, peak_stress_n_per_cm2: 6.658366797, peak_sec_strain: 0.01631976322}
  GAS: {energy_j: 47.67457792, peak_stress_n_per_cm2: 20.29835481, peak_sec_strain: 0.02849445896}
  GLU: {energy_j: 26.91592426, peak_stress_n_per_cm2: 16.60610194, peak_sec_strain: 0.02577293174}
  HAM: {energy_j: 60.04670497, peak_stress_n_per_cm2: 22.37293444, peak_sec_strain: 0.02991516969}
  ILP: {energy_j: 45.12513702, peak_stress_n_per_cm2: 18.21167603, peak_sec_strain: 0.02699012859}
  RF: {energy_j: 14.70844307, peak_stress_n_per_cm2: 8.406994199, peak_sec_strain: 0.01833793216}
  SOL: {energy_j: 27.35350896, peak_stress_n_per_cm2: 20.87538319, peak_sec_strain: 0.02889663115}
  TA: {energy_j: 29.53062576, peak_stress_n_per_cm2: 16.2951511, peak_sec_strain: 0.02553049244}
  VAS: {energy_j: 56.54680486, peak_stress_n_per_cm2: 28.49616257, peak_sec_strain: 0.03376161146}
sim_wall_time_s: 0.062703839
integrator_steps: 166
optimization:
  experiment: "minstress.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 95817
  wall_time_s: 3502.15
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.37031790700196626
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_stress: 0.36170633599120972
    periodicity: 0
    passive_moments: 0.0086115710107565364
    grf_impulse: 0
    failure: 0
