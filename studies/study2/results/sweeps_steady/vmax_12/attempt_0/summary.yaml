# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2644902519
target_time_s: 0.2644902519
speed_m_per_s: 4.935388595
stride_length_m: 2.610724345
stride_frequency_hz: 1.89042884
stance_fraction: 0.3022259569
flight_fraction: 0.3937848385
toe_off_fraction: 0.3389243637
metabolic_power_w_per_kg: 22.71439175
cot_j_per_m_kg: 4.602351227
muscle_energy_step_j: 335.9787658
peak_vgrf_bw: 4.33187792
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 1.456048562
knee_flexion_stance_max_deg: 7.663936214
knee_flexion_swing_max_deg: 91.92858967
knee_rom_stance_deg: 22.6620748
knee_rom_swing_deg: 90.48351134
external_work_j_per_m_kg: 0.9752018707
com_vertical_excursion_m: 0.02320654951
com_vertical_velocity_change_m_per_s: -0.7494962235
com_height_change_m: -0.01924036528
peak_knee_contact_bw: 9.882720506
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.990580704
    thigh_r: 1.986182357
    shank_r: 1.997152588
    foot_r: -1.969519591
    toes_r: -1.901765998
    thigh_l: -1.457354686
    shank_l: 1.980636112
    foot_l: 0.8075259873
    toes_l: 0.7465178774
  velocity_error_deg_per_s:
    trunk: 14.6657598
    thigh_r: 4.707111881
    shank_r: 11.83261057
    foot_r: 6.364694376
    toes_r: 13.76089336
    thigh_l: 14.94369598
    shank_l: -11.33350801
    foot_l: -1.45299835
    toes_l: -2.335768802
criteria:
  min_act: 4.630384266
  min_stress: 2861.314318
  min_cot: 4.219402658
  max_speed: -4.935388595
  passive_moment_integral: 345.1124747
  grf_impulse_imbalance: 0.02996179378
muscles:
  BF: {energy_j: 22.10434708, peak_stress_n_per_cm2: 27.91864869, peak_sec_strain: 0.03341772658}
  GAS: {energy_j: 35.43573666, peak_stress_n_per_cm2: 34.98246123, peak_sec_strain: 0.03740719454}
  GLU: {energy_j: 42.67980976, peak_stress_n_per_cm2: 24.8334997, peak_sec_strain: 0.03151729665}
  HAM: {energy_j: 61.72138166, peak_stress_n_per_cm2: 32.70603737, peak_sec_strain: 0.03616962112}
  ILP: {energy_j: 37.10369232, peak_stress_n_per_cm2: 35.80083616, peak_sec_strain: 0.03784221778}
  RF: {energy_j: 21.12594218, peak_stress_n_per_cm2: 29.07912611, peak_sec_strain: 0.03410520551}
  SOL: {energy_j: 19.23431735, peak_stress_n_per_cm2: 17.87176084, peak_sec_strain: 0.02673704517}
  TA: {energy_j: 29.32632679, peak_stress_n_per_cm2: 17.05658703, peak_sec_strain: 0.02612017384}
  VAS: {energy_j: 67.247212, peak_stress_n_per_cm2: 16.11405369, peak_sec_strain: 0.02538822852}
sim_wall_time_s: 0.010790713
integrator_steps: 134
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_12"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 335408
  wall_time_s: 3550.84
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.6531887635341085
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.6893337650712144
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.03614500153710587
    failure: 0
