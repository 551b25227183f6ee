# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2667202497
target_time_s: 0.2667202497
speed_m_per_s: 3.589725323
stride_length_m: 1.914904869
stride_frequency_hz: 1.87462332
stance_fraction: 0.3538056721
flight_fraction: 0.2906447321
toe_off_fraction: 0.3728360008
metabolic_power_w_per_kg: 17.81018403
cot_j_per_m_kg: 4.961433655
muscle_energy_step_j: 259.020363
peak_vgrf_bw: 3.419602527
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 8.702533477
knee_flexion_stance_max_deg: 10.83071077
knee_flexion_swing_max_deg: 76.73566357
knee_rom_stance_deg: 22.19807609
knee_rom_swing_deg: 65.9049528
external_work_j_per_m_kg: 0.8765840216
com_vertical_excursion_m: 0.02205612776
com_vertical_velocity_change_m_per_s: -0.7120849315
com_height_change_m: -0.01389393437
peak_knee_contact_bw: 7.907829808
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.996675686
    thigh_r: 1.996231302
    shank_r: -1.774379723
    foot_r: -1.998628376
    toes_r: -1.945967147
    thigh_l: -1.983579202
    shank_l: -0.3084197949
    foot_l: -1.954227608
    toes_l: -1.998944034
  velocity_error_deg_per_s:
    trunk: 14.96726059
    thigh_r: 14.90621022
    shank_r: 14.94874369
    foot_r: -14.70536822
    toes_r: -8.444163681
    thigh_l: -9.324845498
    shank_l: -10.25928268
    foot_l: 12.83239229
    toes_l: 12.18958647
criteria:
  min_act: 4.547152767
  min_stress: 2482.354502
  min_cot: 4.434930976
  max_speed: -3.589725323
  passive_moment_integral: 170.5770902
  grf_impulse_imbalance: 0.02995519065
muscles:
  BF: {energy_j: 18.98933552, peak_stress_n_per_cm2: 26.54195973, peak_sec_strain: 0.03258340241}
  GAS: {energy_j: 26.55362711, peak_stress_n_per_cm2: 32.57001006, peak_sec_strain: 0.03609432561}
  GLU: {energy_j: 31.00661181, peak_stress_n_per_cm2: 27.53684965, peak_sec_strain: 0.03318846164}
  HAM: {energy_j: 42.09474871, peak_stress_n_per_cm2: 31.0378771, peak_sec_strain: 0.0352351399}
  ILP: {energy_j: 30.59567623, peak_stress_n_per_cm2: 34.01109729, peak_sec_strain: 0.03688419569}
  RF: {energy_j: 15.87555583, peak_stress_n_per_cm2: 33.39328547, peak_sec_strain: 0.03654765903}
  SOL: {energy_j: 17.6930049, peak_stress_n_per_cm2: 18.73617552, peak_sec_strain: 0.02737602322}
  TA: {energy_j: 24.67736148, peak_stress_n_per_cm2: 20.74229977, peak_sec_strain: 0.02880433213}
  VAS: {energy_j: 51.53444142, peak_stress_n_per_cm2: 17.41411391, peak_sec_strain: 0.02639250948}
sim_wall_time_s: 0.018463114
integrator_steps: 141
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "aR_0.1"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 158290
  wall_time_s: 1500.66
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.2108615751611012
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2287267919831268
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.017865216822025753
    failure: 0
