# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3564965189
target_time_s: 0.3564965189
speed_m_per_s: 3.028473136
stride_length_m: 2.159280261
stride_frequency_hz: 1.40253824
stance_fraction: 0.3300964769
flight_fraction: 0.3387814307
toe_off_fraction: 0.3318336051
metabolic_power_w_per_kg: 24.48446881
cot_j_per_m_kg: 8.08475681
muscle_energy_step_j: 491.3458181
peak_vgrf_bw: 2.422054887
impact_peak_bw: 2.331937188
impact_peak_distinct: true
loading_rate_bw_per_s: 141.1795374
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 40.44715633
knee_flexion_swing_max_deg: 105.2516018
knee_rom_stance_deg: 27.11785633
knee_rom_swing_deg: 92.47317839
external_work_j_per_m_kg: 1.155874974
com_vertical_excursion_m: 0.06258486702
peak_knee_contact_bw: 13.54264526
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 0.880043634
    thigh_r: 1.418631443
    shank_r: 0.9205929197
    foot_r: 1.763328485
    toes_r: 1.77272004
    thigh_l: -1.454324434
    shank_l: -0.8350229894
    foot_l: -0.5920889026
    toes_l: -0.6222342929
  velocity_error_deg_per_s:
    trunk: 3.614400165
    thigh_r: 7.248724327
    shank_r: 0.4770139775
    foot_r: 2.375615795
    toes_r: 4.228431901
    thigh_l: 11.35999256
    shank_l: -8.435580319
    foot_l: -3.271191436
    toes_l: -2.594703031
criteria:
  min_act: 4.270806803
  min_stress: 3344.845949
  min_cot: 7.460679952
  max_speed: -3.028473136
  passive_moment_integral: 97.63022666
  grf_impulse_imbalance: 1.48695489e-05
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 0.9802407041
  grf_x: 1.443594598
  grf_y: 3.090887506
  hip: 0.6915082165
  knee: 0.7017846952
  mean: 1.381603144
rmse_abs:
  ankle_deg: 3.962920952
  grf_x_bw: 0.02504483933
  grf_y_bw: 0.1447818805
  hip_deg: 5.566742952
  knee_deg: 5.063181396
muscles:
  BF: {energy_j: 34.69505477, peak_stress_n_per_cm2: 28.69272349, peak_sec_strain: 0.03387785323}
  GAS: {energy_j: 50.10102143, peak_stress_n_per_cm2: 27.28723194, peak_sec_strain: 0.03303769479}
  GLU: {energy_j: 59.31229976, peak_stress_n_per_cm2: 28.81447662, peak_sec_strain: 0.03394965375}
  HAM: {energy_j: 81.37748156, peak_stress_n_per_cm2: 27.83729472, peak_sec_strain: 0.03336902439}
  ILP: {energy_j: 60.18047163, peak_stress_n_per_cm2: 30.10228489, peak_sec_strain: 0.03470001096}
  RF: {energy_j: 32.45603199, peak_stress_n_per_cm2: 29.82374327, peak_sec_strain: 0.03453910383}
  SOL: {energy_j: 31.68007632, peak_stress_n_per_cm2: 28.1822474, peak_sec_strain: 0.03357513756}
  TA: {energy_j: 49.78117772, peak_stress_n_per_cm2: 24.56376493, peak_sec_strain: 0.03134566313}
  VAS: {energy_j: 91.76220291, peak_stress_n_per_cm2: 31.23799897, peak_sec_strain: 0.03534854959}
sim_wall_time_s: 0.049370893
integrator_steps: 158
optimization:
  experiment: "minstress.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 65531
  wall_time_s: 3502.79
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.93615584832259857
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_stress: 0.9268185688387226
    periodicity: 0
    passive_moments: 0.0090398885058235526
    grf_impulse: 0.0002973909780523698
    failure: 0
