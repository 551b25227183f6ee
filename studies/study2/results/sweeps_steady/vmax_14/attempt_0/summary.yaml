# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2638578072
target_time_s: 0.2638578072
speed_m_per_s: 5.155460171
stride_length_m: 2.720616831
stride_frequency_hz: 1.894960037
stance_fraction: 0.2975549482
flight_fraction: 0.4031096887
toe_off_fraction: 0.325230077
metabolic_power_w_per_kg: 23.52847393
cot_j_per_m_kg: 4.563797052
muscle_energy_step_j: 348.2782972
peak_vgrf_bw: 4.477644677
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -0.2303443522
knee_flexion_stance_max_deg: 8.571989879
knee_flexion_swing_max_deg: 97.80960388
knee_rom_stance_deg: 24.07365003
knee_rom_swing_deg: 98.04009752
external_work_j_per_m_kg: 0.9589519747
com_vertical_excursion_m: 0.026290118
com_vertical_velocity_change_m_per_s: -0.8047650738
com_height_change_m: -0.01952712551
peak_knee_contact_bw: 9.438154592
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.999775992
    thigh_r: 1.999195306
    shank_r: 1.999344601
    foot_r: -1.998388356
    toes_r: -1.929223555
    thigh_l: -1.671678783
    shank_l: 1.714948413
    foot_l: 1.996684767
    toes_l: 1.955937474
  velocity_error_deg_per_s:
    trunk: 14.99427981
    thigh_r: 11.44382946
    shank_r: 14.10800572
    foot_r: 7.705639079
    toes_r: 14.87348275
    thigh_l: 14.97795221
    shank_l: -14.10011644
    foot_l: 14.88312784
    toes_l: 14.01877234
criteria:
  min_act: 4.4293747
  min_stress: 2747.422229
  min_cot: 4.197195442
  max_speed: -5.155460171
  passive_moment_integral: 369.8555598
  grf_impulse_imbalance: 0.02999905275
muscles:
  BF: {energy_j: 23.01531585, peak_stress_n_per_cm2: 22.51625398, peak_sec_strain: 0.03001083058}
  GAS: {energy_j: 33.37075397, peak_stress_n_per_cm2: 30.30477912, peak_sec_strain: 0.03481653501}
  GLU: {energy_j: 41.92129714, peak_stress_n_per_cm2: 25.77598767, peak_sec_strain: 0.03210980391}
  HAM: {energy_j: 65.69284691, peak_stress_n_per_cm2: 34.35487521, peak_sec_strain: 0.03707013619}
  ILP: {energy_j: 41.59896802, peak_stress_n_per_cm2: 34.55107353, peak_sec_strain: 0.03717583814}
  RF: {energy_j: 21.16377715, peak_stress_n_per_cm2: 26.02977404, peak_sec_strain: 0.03226749058}
  SOL: {energy_j: 19.55625965, peak_stress_n_per_cm2: 18.24584099, peak_sec_strain: 0.02701541109}
  TA: {energy_j: 33.34577818, peak_stress_n_per_cm2: 20.00671819, peak_sec_strain: 0.02828902133}
  VAS: {energy_j: 68.61330029, peak_stress_n_per_cm2: 13.77436484, peak_sec_strain: 0.023472848}
sim_wall_time_s: 0.010658643
integrator_steps: 130
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_14"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 421231
  wall_time_s: 3550.85
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.7259256039460265
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.7646620471595778
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.038736443213551248
    failure: 0
