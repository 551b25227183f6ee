# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3476548962
target_time_s: 0.3476548962
speed_m_per_s: 2.921469649
stride_length_m: 2.031326455
stride_frequency_hz: 1.438207848
stance_fraction: 0.3522358788
flight_fraction: 0.2941979714
toe_off_fraction: 0.352087077
metabolic_power_w_per_kg: 14.89815478
cot_j_per_m_kg: 5.099541179
muscle_energy_step_j: 275.8632707
peak_vgrf_bw: 3.026605076
impact_peak_bw: 3.026605076
impact_peak_distinct: true
loading_rate_bw_per_s: 233.1490576
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 36.25638974
knee_flexion_swing_max_deg: 105.8243165
knee_rom_stance_deg: 22.92708974
knee_rom_swing_deg: 92.85009804
external_work_j_per_m_kg: 0.9709077518
com_vertical_excursion_m: 0.04792141987
peak_knee_contact_bw: 9.508982046
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.987276263
    thigh_r: 1.965901679
    shank_r: 1.912230918
    foot_r: -1.928269887
    toes_r: -1.886815975
    thigh_l: -1.92168077
    shank_l: 1.954890554
    foot_l: 1.855424682
    toes_l: 1.824124972
  velocity_error_deg_per_s:
    trunk: 14.99507828
    thigh_r: 8.016756329
    shank_r: 14.49773301
    foot_r: -11.77019817
    toes_r: -6.150393517
    thigh_l: 6.581467578
    shank_l: 13.95394192
    foot_l: 14.20336632
    toes_l: 14.03086248
criteria:
  min_act: 1.299080385
  min_stress: 1106.802796
  min_cot: 4.45260651
  max_speed: -2.921469649
  passive_moment_integral: 95.4812302
  grf_impulse_imbalance: 0.02991736919
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 1.395677362
  grf_x: 1.844800077
  grf_y: 6.321637224
  hip: 0.728973228
  knee: 1.570118133
  mean: 2.372241205
rmse_abs:
  ankle_deg: 5.642449899
  grf_x_bw: 0.03200533003
  grf_y_bw: 0.2961151201
  hip_deg: 5.86834181
  knee_deg: 11.32796565
muscles:
  BF: {energy_j: 12.12531185, peak_stress_n_per_cm2: 10.84455747, peak_sec_strain: 0.02082744011}
  GAS: {energy_j: 31.91795352, peak_stress_n_per_cm2: 21.58215494, peak_sec_strain: 0.02938173238}
  GLU: {energy_j: 37.3133475, peak_stress_n_per_cm2: 15.84877495, peak_sec_strain: 0.02517838317}
  HAM: {energy_j: 50.03704454, peak_stress_n_per_cm2: 25.66589822, peak_sec_strain: 0.03204115988}
  ILP: {energy_j: 37.33726534, peak_stress_n_per_cm2: 20.74968743, peak_sec_strain: 0.02880949479}
  RF: {energy_j: 10.09674704, peak_stress_n_per_cm2: 14.67552566, peak_sec_strain: 0.0242285168}
  SOL: {energy_j: 24.13440403, peak_stress_n_per_cm2: 19.6598941, peak_sec_strain: 0.02804274886}
  TA: {energy_j: 23.3891893, peak_stress_n_per_cm2: 10.27781804, peak_sec_strain: 0.02027591404}
  VAS: {energy_j: 49.51200758, peak_stress_n_per_cm2: 28.24019444, peak_sec_strain: 0.03360963641}
sim_wall_time_s: 0.046838864
integrator_steps: 157
optimization:
  experiment: "minact.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 99788
  wall_time_s: 3502.05
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.39076435527794667
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_act: 0.3826047246995436
    periodicity: 0
    passive_moments: 0.0081596305784030609
    grf_impulse: 0
    failure: 0
