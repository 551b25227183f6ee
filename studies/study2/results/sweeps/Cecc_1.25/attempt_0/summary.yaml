# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2672407337
target_time_s: 0.2672407337
speed_m_per_s: 3.74209139
stride_length_m: 2.000078497
stride_frequency_hz: 1.870972262
stance_fraction: 0.3260389435
flight_fraction: 0.3463322723
toe_off_fraction: 0.3592073305
metabolic_power_w_per_kg: 20.66510416
cot_j_per_m_kg: 5.522340853
muscle_energy_step_j: 306.0658292
peak_vgrf_bw: 3.620862654
impact_peak_bw: 3.620862654
impact_peak_distinct: true
loading_rate_bw_per_s: 217.9445814
knee_flexion_heelstrike_deg: 2.630100014
knee_flexion_stance_max_deg: 9.897666732
knee_flexion_swing_max_deg: 82.2985607
knee_rom_stance_deg: 25.57596093
knee_rom_swing_deg: 79.49106707
external_work_j_per_m_kg: 0.9860277972
com_vertical_excursion_m: 0.02637015754
peak_knee_contact_bw: 9.312935112
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 0.9170602204
    thigh_r: 1.329269241
    shank_r: 1.15187563
    foot_r: -1.164249632
    toes_r: -1.120567836
    thigh_l: -0.7013574742
    shank_l: 1.726655651
    foot_l: 0.5164485123
    toes_l: 0.4839356619
  velocity_error_deg_per_s:
    trunk: 13.80444233
    thigh_r: 13.26370518
    shank_r: 11.58381716
    foot_r: -4.883842323
    toes_r: -2.382001771
    thigh_l: 10.49574734
    shank_l: 10.16119903
    foot_l: 7.736178681
    toes_l: 7.313494812
criteria:
  min_act: 4.106647767
  min_stress: 2593.982339
  min_cot: 5.017275689
  max_speed: -3.74209139
  passive_moment_integral: 407.4649726
  grf_impulse_imbalance: 0.08596753083
muscles:
  BF: {energy_j: 21.41229161, peak_stress_n_per_cm2: 19.82157979, peak_sec_strain: 0.02815782647}
  GAS: {energy_j: 34.67815096, peak_stress_n_per_cm2: 32.64994164, peak_sec_strain: 0.03613858963}
  GLU: {energy_j: 35.90148319, peak_stress_n_per_cm2: 24.28682094, peak_sec_strain: 0.03116845902}
  HAM: {energy_j: 51.44012285, peak_stress_n_per_cm2: 32.04973414, peak_sec_strain: 0.03580487907}
  ILP: {energy_j: 37.00630015, peak_stress_n_per_cm2: 31.25806845, peak_sec_strain: 0.03535990297}
  RF: {energy_j: 24.22606871, peak_stress_n_per_cm2: 15.53163878, peak_sec_strain: 0.02492519726}
  SOL: {energy_j: 18.25980356, peak_stress_n_per_cm2: 18.07033029, peak_sec_strain: 0.02688518415}
  TA: {energy_j: 28.8341001, peak_stress_n_per_cm2: 19.21988312, peak_sec_strain: 0.02772715781}
  VAS: {energy_j: 54.30750805, peak_stress_n_per_cm2: 13.42488633, peak_sec_strain: 0.02317305976}
sim_wall_time_s: 0.010642786
integrator_steps: 143
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "Cecc_1.25"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 59243
  wall_time_s: 560.506
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -0.11885411762362717
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.2808801607562339
    grf_impulse: 1.1193506165888283
    periodicity: 0
    passive_moments: 0.042675426543778441
    failure: 0
