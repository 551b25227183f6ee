# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2686027034
target_time_s: 0.2686027034
speed_m_per_s: 3.670376171
stride_length_m: 1.971745924
stride_frequency_hz: 1.86148536
stance_fraction: 0.3528551901
flight_fraction: 0.2926122583
toe_off_fraction: 0.3661890235
metabolic_power_w_per_kg: 17.70933248
cot_j_per_m_kg: 4.824936642
muscle_energy_step_j: 259.1960436
peak_vgrf_bw: 4.032479113
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 8.948631544
knee_flexion_stance_max_deg: 12.56547125
knee_flexion_swing_max_deg: 61.873437
knee_rom_stance_deg: 22.88054077
knee_rom_swing_deg: 49.53638267
external_work_j_per_m_kg: 0.8146847292
com_vertical_excursion_m: 0.02942770836
peak_knee_contact_bw: 8.839806315
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.265035912
    thigh_r: 1.594837772
    shank_r: -1.793585014
    foot_r: -1.849657992
    toes_r: -1.809145769
    thigh_l: -1.865845244
    shank_l: 1.65995397
    foot_l: -1.199590014
    toes_l: -1.243951531
  velocity_error_deg_per_s:
    trunk: 14.7417885
    thigh_r: 14.41145219
    shank_r: 11.83858348
    foot_r: -8.620121565
    toes_r: -3.707850659
    thigh_l: 13.25932179
    shank_l: 3.778345879
    foot_l: -6.719575648
    toes_l: -7.172648213
criteria:
  min_act: 4.255568531
  min_stress: 2304.473615
  min_cot: 4.310003046
  max_speed: -3.670376171
  passive_moment_integral: 150.9174157
  grf_impulse_imbalance: 0.3603591018
muscles:
  BF: {energy_j: 18.79957461, peak_stress_n_per_cm2: 23.13893598, peak_sec_strain: 0.03042297552}
  GAS: {energy_j: 26.47329703, peak_stress_n_per_cm2: 28.65900643, peak_sec_strain: 0.03385794071}
  GLU: {energy_j: 32.5707242, peak_stress_n_per_cm2: 27.59975568, peak_sec_strain: 0.03322634839}
  HAM: {energy_j: 45.57843792, peak_stress_n_per_cm2: 28.81115275, peak_sec_strain: 0.03394769625}
  ILP: {energy_j: 29.93107802, peak_stress_n_per_cm2: 35.02051248, peak_sec_strain: 0.03742753664}
  RF: {energy_j: 18.15747078, peak_stress_n_per_cm2: 25.65812006, peak_sec_strain: 0.03203630436}
  SOL: {energy_j: 15.65700484, peak_stress_n_per_cm2: 16.12025547, peak_sec_strain: 0.02539311358}
  TA: {energy_j: 23.89127825, peak_stress_n_per_cm2: 17.3039758, peak_sec_strain: 0.026308913}
  VAS: {energy_j: 48.13717795, peak_stress_n_per_cm2: 15.63023443, peak_sec_strain: 0.02500408181}
sim_wall_time_s: 0.007258741
integrator_steps: 133
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "vmax_6"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 63043
  wall_time_s: 560.333
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 5.3666554517515239
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2563327644156916
    grf_impulse: 6.6071820352229071
    periodicity: 0
    passive_moments: 0.015806180944308745
    failure: 0
