# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2628900722
target_time_s: 0.2628900722
speed_m_per_s: 4.540003531
stride_length_m: 2.387043712
stride_frequency_hz: 1.901935648
stance_fraction: 0.3144143734
flight_fraction: 0.3693600453
toe_off_fraction: 0.3441979367
metabolic_power_w_per_kg: 23.91488597
cot_j_per_m_kg: 5.267591931
muscle_energy_step_j: 353.1975556
peak_vgrf_bw: 4.009470233
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 0.4013884804
knee_flexion_stance_max_deg: 8.110093071
knee_flexion_swing_max_deg: 91.23094535
knee_rom_stance_deg: 25.33315316
knee_rom_swing_deg: 90.83029289
external_work_j_per_m_kg: 0.993758606
com_vertical_excursion_m: 0.02186686473
com_vertical_velocity_change_m_per_s: -0.6916534942
com_height_change_m: -0.0189211986
peak_knee_contact_bw: 9.02264163
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.987506719
    thigh_r: 1.989216249
    shank_r: 1.989952264
    foot_r: -1.913732314
    toes_r: -1.854004206
    thigh_l: -1.25820645
    shank_l: -0.1735170755
    foot_l: -1.879816419
    toes_l: -1.951232853
  velocity_error_deg_per_s:
    trunk: 14.94297126
    thigh_r: 13.841344
    shank_r: 14.57391102
    foot_r: -5.888058986
    toes_r: 0.5654988601
    thigh_l: 1.30573839
    shank_l: 11.06983474
    foot_l: 14.24847174
    toes_l: 13.09078228
criteria:
  min_act: 4.655545385
  min_stress: 2968.365373
  min_cot: 4.851292696
  max_speed: -4.540003531
  passive_moment_integral: 623.317086
  grf_impulse_imbalance: 0.02999691469
muscles:
  BF: {energy_j: 23.61758224, peak_stress_n_per_cm2: 24.28352178, peak_sec_strain: 0}
  GAS: {energy_j: 39.32479985, peak_stress_n_per_cm2: 33.26072096, peak_sec_strain: 0}
  GLU: {energy_j: 41.67598703, peak_stress_n_per_cm2: 22.7065778, peak_sec_strain: 0}
  HAM: {energy_j: 65.21826267, peak_stress_n_per_cm2: 31.43929498, peak_sec_strain: 0}
  ILP: {energy_j: 41.16341283, peak_stress_n_per_cm2: 31.05641968, peak_sec_strain: 0}
  RF: {energy_j: 22.36472395, peak_stress_n_per_cm2: 25.079016, peak_sec_strain: 0}
  SOL: {energy_j: 21.60243637, peak_stress_n_per_cm2: 26.68665945, peak_sec_strain: 0}
  TA: {energy_j: 30.06098951, peak_stress_n_per_cm2: 20.86089409, peak_sec_strain: 0}
  VAS: {energy_j: 68.16936119, peak_stress_n_per_cm2: 12.66787102, peak_sec_strain: 0}
sim_wall_time_s: 0.017134726
integrator_steps: 138
optimization:
  experiment: "studies/study2/removal_steady.yaml"
  variant: "rigid_sec"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 165054
  wall_time_s: 1500.64
  threads: 1
  ranks: 1
  seed: 43
  best_cost: -1.4887149667501873
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.5539974432898285
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.065282476539641199
    failure: 0
