# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2679911125
target_time_s: 0.2679911125
speed_m_per_s: 5.067762817
stride_length_m: 2.716230791
stride_frequency_hz: 1.865733514
stance_fraction: 0.274700138
flight_fraction: 0.450599724
toe_off_fraction: 0.3369040293
metabolic_power_w_per_kg: 25.96842791
cot_j_per_m_kg: 5.124239007
muscle_energy_step_j: 393.6210856
peak_vgrf_bw: 7.129447732
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 0.05251766358
knee_flexion_stance_max_deg: 0.05251766358
knee_flexion_swing_max_deg: 71.54079635
knee_rom_stance_deg: 23.09450365
knee_rom_swing_deg: 75.3350959
external_work_j_per_m_kg: 0.8633733008
com_vertical_excursion_m: 0.06068446451
peak_knee_contact_bw: 15.56323304
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 1.487264383
    thigh_r: -1.879197842
    shank_r: 1.967619372
    foot_r: 1.172637161
    toes_r: 1.196629628
    thigh_l: -1.92115948
    shank_l: 2.378810221
    foot_l: -1.567751109
    toes_l: -1.630971323
  velocity_error_deg_per_s:
    trunk: -13.07614887
    thigh_r: 0.8103220888
    shank_r: 5.56249698
    foot_r: 0.2115960699
    toes_r: 1.096139275
    thigh_l: 2.590637318
    shank_l: 11.22689085
    foot_l: 7.390608217
    toes_l: 7.00213694
criteria:
  min_act: 4.109329736
  min_stress: 4402.004217
  min_cot: 4.751293376
  max_speed: -5.067762817
  passive_moment_integral: 3472.938862
  grf_impulse_imbalance: 2.111084137
muscles:
  BF: {energy_j: 20.47394821, peak_stress_n_per_cm2: 21.80473724, peak_sec_strain: 0.02953283982}
  GAS: {energy_j: 43.7926534, peak_stress_n_per_cm2: 30.78177274, peak_sec_strain: 0.0350894617}
  GLU: {energy_j: 42.11912666, peak_stress_n_per_cm2: 27.01181556, peak_sec_strain: 0.03287054339}
  HAM: {energy_j: 74.7671818, peak_stress_n_per_cm2: 36.76653217, peak_sec_strain: 0.03834919901}
  ILP: {energy_j: 32.89915686, peak_stress_n_per_cm2: 40.51301218, peak_sec_strain: 0.04025568887}
  RF: {energy_j: 26.25575822, peak_stress_n_per_cm2: 28.77883205, peak_sec_strain: 0.03392864987}
  SOL: {energy_j: 24.92624394, peak_stress_n_per_cm2: 27.34421424, peak_sec_strain: 0.03307216164}
  TA: {energy_j: 34.53142457, peak_stress_n_per_cm2: 35.29535694, peak_sec_strain: 0.03757404395}
  VAS: {energy_j: 93.85559197, peak_stress_n_per_cm2: 28.91977, peak_sec_strain: 0.03401154539}
sim_wall_time_s: 0.006901418
integrator_steps: 145
optimization:
  experiment: "studies/study2/removal.yaml"
  variant: "no_fl"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 33232
  wall_time_s: 320.336
  threads: 1
  ranks: 1
  seed: 43
  best_cost: 51.568249448957211
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.7346441271130613
    grf_impulse: 41.621682749862302
    periodicity: 11.317476131820246
    passive_moments: 0.36373469438772404
    failure: 0
