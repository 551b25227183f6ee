# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2684507056
target_time_s: 0.2684507056
speed_m_per_s: 3.545528361
stride_length_m: 1.90359918
stride_frequency_hz: 1.86253934
stance_fraction: 0.30343432
flight_fraction: 0.4035593749
toe_off_fraction: 0.300797968
metabolic_power_w_per_kg: 15.9078297
cot_j_per_m_kg: 4.48673035
muscle_energy_step_j: 229.5488727
peak_vgrf_bw: 3.428452373
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 12.93561728
knee_flexion_stance_max_deg: 13.545261
knee_flexion_swing_max_deg: 52.66983313
knee_rom_stance_deg: 4.03125239
knee_rom_swing_deg: 41.64760786
external_work_j_per_m_kg: 0.6944360065
com_vertical_excursion_m: 0.05301151592
peak_knee_contact_bw: 9.533851283
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.97372228
    thigh_r: 0.9965414191
    shank_r: 0.8876051678
    foot_r: -1.73084909
    toes_r: -1.71424255
    thigh_l: -1.892584926
    shank_l: 1.100655402
    foot_l: -0.217877844
    toes_l: -0.251415794
  velocity_error_deg_per_s:
    trunk: -14.12532591
    thigh_r: -11.86543597
    shank_r: -1.536635745
    foot_r: -4.017999011
    toes_r: -4.335608786
    thigh_l: -9.216111075
    shank_l: 0.8902643121
    foot_l: -2.385896689
    toes_l: -2.972334615
criteria:
  min_act: 4.470150435
  min_stress: 2610.0642
  min_cot: 3.953664525
  max_speed: -3.545528361
  passive_moment_integral: 68.93569578
  grf_impulse_imbalance: 2.219930184
muscles:
  BF: {energy_j: 14.01734615, peak_stress_n_per_cm2: 26.99670547, peak_sec_strain: 0.03286134835}
  GAS: {energy_j: 26.34569324, peak_stress_n_per_cm2: 33.94907929, peak_sec_strain: 0.03685055153}
  GLU: {energy_j: 30.34322886, peak_stress_n_per_cm2: 25.07809171, peak_sec_strain: 0.03167212763}
  HAM: {energy_j: 40.90524243, peak_stress_n_per_cm2: 29.71185105, peak_sec_strain: 0.03447425166}
  ILP: {energy_j: 22.92201493, peak_stress_n_per_cm2: 42.88110363, peak_sec_strain: 0.04141550555}
  RF: {energy_j: 9.316137238, peak_stress_n_per_cm2: 9.306980367, peak_sec_strain: 0.01929453841}
  SOL: {energy_j: 16.87441204, peak_stress_n_per_cm2: 27.8019112, peak_sec_strain: 0.03334781023}
  TA: {energy_j: 23.79704902, peak_stress_n_per_cm2: 23.19623129, peak_sec_strain: 0.03046038857}
  VAS: {energy_j: 45.0277488, peak_stress_n_per_cm2: 19.00031565, peak_sec_strain: 0.02756828044}
sim_wall_time_s: 0.011338022
integrator_steps: 130
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "vmax_4"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 58749
  wall_time_s: 560.688
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 42.592224962749228
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2135986174038249
    grf_impulse: 43.798603670666147
    periodicity: 0
    passive_moments: 0.0072199094869032625
    failure: 0
