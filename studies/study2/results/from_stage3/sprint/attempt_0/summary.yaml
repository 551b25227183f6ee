# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2687890029
target_time_s: 0.2687890029
speed_m_per_s: 5.488609338
stride_length_m: 2.950555662
stride_frequency_hz: 1.860195152
stance_fraction: 0.2598457991
flight_fraction: 0.4787647215
toe_off_fraction: 0.3297294362
metabolic_power_w_per_kg: 22.49602087
cot_j_per_m_kg: 4.098674087
muscle_energy_step_j: 337.8589799
peak_vgrf_bw: 5.625559503
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 3.832345235
knee_flexion_stance_max_deg: 3.981423745
knee_flexion_swing_max_deg: 72.62676302
knee_rom_stance_deg: 17.27099474
knee_rom_swing_deg: 70.06573545
external_work_j_per_m_kg: 0.7677422137
com_vertical_excursion_m: 0.03100186559
peak_knee_contact_bw: 12.56421833
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.936047078
    thigh_r: 0.2247321354
    shank_r: 1.496049805
    foot_r: -0.6122544172
    toes_r: -0.5908798107
    thigh_l: -1.954512093
    shank_l: -1.934737973
    foot_l: 1.960220813
    toes_l: 1.909788089
  velocity_error_deg_per_s:
    trunk: -14.28947127
    thigh_r: 14.80985606
    shank_r: 14.11482241
    foot_r: -7.053377316
    toes_r: -6.100166953
    thigh_l: 13.58276402
    shank_l: 0.2166354098
    foot_l: -7.13819713
    toes_l: -7.138316053
criteria:
  min_act: 4.864657752
  min_stress: 3704.446274
  min_cot: 3.754324565
  max_speed: -5.488609338
  passive_moment_integral: 242.9008311
  grf_impulse_imbalance: 0.8557868533
muscles:
  BF: {energy_j: 23.39633147, peak_stress_n_per_cm2: 33.20435745, peak_sec_strain: 0.03644412561}
  GAS: {energy_j: 31.99745093, peak_stress_n_per_cm2: 37.99270439, peak_sec_strain: 0.03898343457}
  GLU: {energy_j: 37.533204, peak_stress_n_per_cm2: 23.52662135, peak_sec_strain: 0.03067678022}
  HAM: {energy_j: 61.97908586, peak_stress_n_per_cm2: 29.92983298, peak_sec_strain: 0.03460048149}
  ILP: {energy_j: 36.08093415, peak_stress_n_per_cm2: 42.15533416, peak_sec_strain: 0.04106352832}
  RF: {energy_j: 18.64627055, peak_stress_n_per_cm2: 24.56608323, peak_sec_strain: 0.03134714214}
  SOL: {energy_j: 16.77931693, peak_stress_n_per_cm2: 18.94908788, peak_sec_strain: 0.02753112678}
  TA: {energy_j: 34.79052067, peak_stress_n_per_cm2: 25.13642689, peak_sec_strain: 0.03170894315}
  VAS: {energy_j: 76.65586536, peak_stress_n_per_cm2: 17.55670158, peak_sec_strain: 0.02650033799}
sim_wall_time_s: 0.018808233
integrator_steps: 151
optimization:
  experiment: "sprint.yaml"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 158213
  wall_time_s: 4274.61
  threads: 2
  ranks: 1
  seed: 41
  best_cost: 15.369758742300359
  stop_reason: interrupted
  stop_detail: ""
  cost_parts:
    max_speed: -1.767948330102098
    grf_impulse: 17.115737066024284
    periodicity: 0
    passive_moments: 0.021970006378171921
    failure: 0
