# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.3474594554
target_time_s: 0.3474594554
speed_m_per_s: 3.050126663
stride_length_m: 2.119590699
stride_frequency_hz: 1.439016818
stance_fraction: 0.3547399768
flight_fraction: 0.2891737584
toe_off_fraction: 0.3527606511
metabolic_power_w_per_kg: 16.04801829
cot_j_per_m_kg: 5.261426838
muscle_energy_step_j: 300.0795768
peak_vgrf_bw: 3.632895654
impact_peak_bw: 3.632895654
impact_peak_distinct: true
loading_rate_bw_per_s: 245.4522833
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 33.26354234
knee_flexion_swing_max_deg: 111.7664896
knee_rom_stance_deg: 19.93424234
knee_rom_swing_deg: 98.33332327
external_work_j_per_m_kg: 0.9391870795
com_vertical_excursion_m: 0.04860644336
peak_knee_contact_bw: 8.286899094
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 1.559643799
    thigh_r: 1.920848614
    shank_r: 1.816982317
    foot_r: 1.227629183
    toes_r: 1.290986858
    thigh_l: -1.530831249
    shank_l: -0.6459531422
    foot_l: -1.91533833
    toes_l: -1.946839669
  velocity_error_deg_per_s:
    trunk: 13.88108793
    thigh_r: 2.382051339
    shank_r: 14.92170095
    foot_r: -14.03947496
    toes_r: -0.250889205
    thigh_l: -14.50687467
    shank_l: 9.147443978
    foot_l: -8.521968746
    toes_l: -8.497265794
criteria:
  min_act: 1.778942964
  min_stress: 795.2027129
  min_cot: 4.64178044
  max_speed: -3.050126663
  passive_moment_integral: 108.4700798
  grf_impulse_imbalance: 0.02770520646
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.04739046
  grf_x: 3.29961272
  grf_y: 8.316628248
  hip: 0.5748095166
  knee: 1.897575717
  mean: 3.227203332
rmse_abs:
  ankle_deg: 8.277198161
  grf_x_bw: 0.05724479058
  grf_y_bw: 0.3895635395
  hip_deg: 4.627301237
  knee_deg: 13.69048105
muscles:
  BF: {energy_j: 15.0950258, peak_stress_n_per_cm2: 12.0530481, peak_sec_strain: 0.02195727497}
  GAS: {energy_j: 48.13049746, peak_stress_n_per_cm2: 18.43077035, peak_sec_strain: 0.02715199465}
  GLU: {energy_j: 27.76696852, peak_stress_n_per_cm2: 17.57194574, peak_sec_strain: 0.02651184274}
  HAM: {energy_j: 57.19894131, peak_stress_n_per_cm2: 19.72632439, peak_sec_strain: 0.02809006598}
  ILP: {energy_j: 39.4327254, peak_stress_n_per_cm2: 19.82949407, peak_sec_strain: 0.02816344728}
  RF: {energy_j: 8.883748631, peak_stress_n_per_cm2: 5.389914671, peak_sec_strain: 0.0146832075}
  SOL: {energy_j: 27.37336156, peak_stress_n_per_cm2: 18.31016602, peak_sec_strain: 0.02706301237}
  TA: {energy_j: 24.24161233, peak_stress_n_per_cm2: 12.80708304, peak_sec_strain: 0.02263367485}
  VAS: {energy_j: 51.95669575, peak_stress_n_per_cm2: 27.2440407, peak_sec_strain: 0.03301153701}
sim_wall_time_s: 0.045644324
integrator_steps: 169
optimization:
  experiment: "minstress.yaml"
  optimizer: cmaes
  decision_variables: 191
  evaluations: 98211
  wall_time_s: 3501.98
  threads: 2
  ranks: 1
  seed: 21
  best_cost: 0.31050790496658093
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_stress: 0.30123827388023999
    periodicity: 0
    passive_moments: 0.0092696310863409192
    grf_impulse: 0
    speed_range: 0
    failure: 0
