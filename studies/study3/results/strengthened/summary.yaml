# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3348582942
target_time_s: 0.3348582942
speed_m_per_s: 3.053154254
stride_length_m: 2.04474805
stride_frequency_hz: 1.493168928
stance_fraction: 0.3427315696
flight_fraction: 0.3131014564
toe_off_fraction: 0.3473253599
metabolic_power_w_per_kg: 11.45570286
cot_j_per_m_kg: 3.752087811
muscle_energy_step_j: 195.3924515
peak_vgrf_bw: 2.644569691
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 25.32050969
knee_flexion_swing_max_deg: 103.6388958
knee_rom_stance_deg: 11.99120969
knee_rom_swing_deg: 90.30958436
external_work_j_per_m_kg: 0.6893140275
com_vertical_excursion_m: 0.0419606828
peak_knee_contact_bw: 6.985216836
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.990915396
    thigh_r: 1.994184962
    shank_r: 1.99417355
    foot_r: -1.974113818
    toes_r: -1.877400989
    thigh_l: -0.5801911474
    shank_l: 1.999499167
    foot_l: 1.98159543
    toes_l: 1.946318473
  velocity_error_deg_per_s:
    trunk: 14.39182249
    thigh_r: 14.60912957
    shank_r: 14.52582014
    foot_r: -12.42987763
    toes_r: 7.746485092
    thigh_l: -14.74400998
    shank_l: -14.10261384
    foot_l: 12.65401071
    toes_l: 12.0483919
criteria:
  min_act: 1.464385825
  min_stress: 850.400303
  min_cot: 3.133055872
  max_speed: -3.053154254
  passive_moment_integral: 139.6531383
  grf_impulse_imbalance: 0.02949351726
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.99095657
  grf_x: 3.656490206
  grf_y: 7.527324363
  hip: 0.7540464826
  knee: 1.904570736
  mean: 3.166677672
rmse_abs:
  ankle_deg: 8.049047008
  grf_x_bw: 0.06343623748
  grf_y_bw: 0.3525913428
  hip_deg: 6.070185202
  knee_deg: 13.74094816
muscles:
  BF: {energy_j: 9.693217172, peak_stress_n_per_cm2: 10.83619455, peak_sec_strain: 0.02225688405}
  GAS: {energy_j: 27.53974901, peak_stress_n_per_cm2: 17.81623152, peak_sec_strain: 0.02669549139}
  GLU: {energy_j: 24.7047405, peak_stress_n_per_cm2: 15.4968742, peak_sec_strain: 0.02661631806}
  HAM: {energy_j: 38.23129894, peak_stress_n_per_cm2: 23.34126808, peak_sec_strain: 0.03055569568}
  ILP: {energy_j: 22.40124691, peak_stress_n_per_cm2: 24.48104925, peak_sec_strain: 0.03345345543}
  RF: {energy_j: 9.109462301, peak_stress_n_per_cm2: 5.836968566, peak_sec_strain: 0.01633501821}
  SOL: {energy_j: 17.23611682, peak_stress_n_per_cm2: 20.67301412, peak_sec_strain: 0.028756226}
  TA: {energy_j: 18.54633319, peak_stress_n_per_cm2: 13.65931626, peak_sec_strain: 0.02498851508}
  VAS: {energy_j: 27.93028665, peak_stress_n_per_cm2: 21.5613453, peak_sec_strain: 0.03139524288}
sim_wall_time_s: 0.008249428
integrator_steps: 154
optimization:
  experiment: "strengthened.yaml"
  optimizer: cmaes
  decision_variables: 194
  evaluations: 365371
  wall_time_s: 1800.28
  threads: 2
  ranks: 1
  seed: 41
  best_cost: 0.65900746920267983
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 0.64907030500468799
    periodicity: 0
    passive_moments: 0.0099260864863260252
    grf_impulse: 0
    target_speed: 1.1077711665808406e-05
    failure: 0
