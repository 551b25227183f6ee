# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2682080449
target_time_s: 0.2682080449
speed_m_per_s: 4.175909237
stride_length_m: 2.240024905
stride_frequency_hz: 1.864224469
stance_fraction: 0.3056670457
flight_fraction: 0.3872092229
toe_off_fraction: 0.3508067042
metabolic_power_w_per_kg: 23.33441235
cot_j_per_m_kg: 5.587863869
muscle_energy_step_j: 350.8453985
peak_vgrf_bw: 3.960475057
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -2.219433967
knee_flexion_stance_max_deg: 8.624127793
knee_flexion_swing_max_deg: 84.00341195
knee_rom_stance_deg: 23.69022403
knee_rom_swing_deg: 86.00550521
external_work_j_per_m_kg: 0.8896113999
com_vertical_excursion_m: 0.02974748307
peak_knee_contact_bw: 9.460476044
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -0.4646858351
    thigh_r: 1.784534065
    shank_r: 1.567193362
    foot_r: -1.824906719
    toes_r: -1.799574653
    thigh_l: 1.78798967
    shank_l: 1.201708591
    foot_l: 1.233273894
    toes_l: 1.199914781
  velocity_error_deg_per_s:
    trunk: 14.79133752
    thigh_r: 10.3001127
    shank_r: 12.39509515
    foot_r: -4.039132986
    toes_r: -3.262960887
    thigh_l: 11.67700447
    shank_l: 7.674832594
    foot_l: 6.29440156
    toes_l: 6.321879748
criteria:
  min_act: 4.237300643
  min_stress: 3102.722212
  min_cot: 5.135267825
  max_speed: -4.175909237
  passive_moment_integral: 408.0166601
  grf_impulse_imbalance: 0.1538322641
muscles:
  BF: {energy_j: 22.65919646, peak_stress_n_per_cm2: 17.16713466, peak_sec_strain: 0.02620468253}
  GAS: {energy_j: 37.83553182, peak_stress_n_per_cm2: 30.57044032, peak_sec_strain: 0.03496880912}
  GLU: {energy_j: 42.45293065, peak_stress_n_per_cm2: 28.30558452, peak_sec_strain: 0.03364852717}
  HAM: {energy_j: 61.08687328, peak_stress_n_per_cm2: 26.92082628, peak_sec_strain: 0.0328151334}
  ILP: {energy_j: 43.2273791, peak_stress_n_per_cm2: 31.64537614, peak_sec_strain: 0.03557829459}
  RF: {energy_j: 25.98886154, peak_stress_n_per_cm2: 23.60868617, peak_sec_strain: 0.03073023665}
  SOL: {energy_j: 20.2909186, peak_stress_n_per_cm2: 17.92408021, peak_sec_strain: 0.02677616857}
  TA: {energy_j: 34.81286954, peak_stress_n_per_cm2: 18.0153881, peak_sec_strain: 0.02684428289}
  VAS: {energy_j: 62.49083751, peak_stress_n_per_cm2: 12.48812875, peak_sec_strain: 0.02235004606}
sim_wall_time_s: 0.0109749
integrator_steps: 141
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "aR_0.5"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 57647
  wall_time_s: 560.516
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 1.0900068523483457
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.4293716369462319
    grf_impulse: 2.4766452823280454
    periodicity: 0
    passive_moments: 0.04273320696653217
    failure: 0
