# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2613469657
target_time_s: 0.2613469657
speed_m_per_s: 5.242009492
stride_length_m: 2.739966549
stride_frequency_hz: 1.913165507
stance_fraction: 0.2916165191
flight_fraction: 0.4150499538
toe_off_fraction: 0.3340448088
metabolic_power_w_per_kg: 24.83586475
cot_j_per_m_kg: 4.737851922
muscle_energy_step_j: 365.8067597
peak_vgrf_bw: 4.842737714
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -2.004429635
knee_flexion_stance_max_deg: 5.708792247
knee_flexion_swing_max_deg: 96.43184843
knee_rom_stance_deg: 20.38296056
knee_rom_swing_deg: 98.43525219
external_work_j_per_m_kg: 0.980480218
com_vertical_excursion_m: 0.02512006729
com_vertical_velocity_change_m_per_s: -0.7398857296
com_height_change_m: -0.01683967982
peak_knee_contact_bw: 10.49709002
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.988579489
    thigh_r: 1.990754651
    shank_r: 1.989728783
    foot_r: -1.985000612
    toes_r: -1.934565976
    thigh_l: -1.19985308
    shank_l: -1.418830173
    foot_l: -1.457453726
    toes_l: -1.503773684
  velocity_error_deg_per_s:
    trunk: 14.96933347
    thigh_r: 12.95232659
    shank_r: 14.06422789
    foot_r: 7.083862362
    toes_r: 10.94679171
    thigh_l: 12.84465653
    shank_l: 14.0974502
    foot_l: 13.27041154
    toes_l: 12.63494869
criteria:
  min_act: 4.583176967
  min_stress: 3084.740208
  min_cot: 4.377303166
  max_speed: -5.242009492
  passive_moment_integral: 351.9930451
  grf_impulse_imbalance: 0.0299093841
muscles:
  BF: {energy_j: 24.81436632, peak_stress_n_per_cm2: 23.18493175, peak_sec_strain: 0.03045319532}
  GAS: {energy_j: 39.24198673, peak_stress_n_per_cm2: 35.5345738, peak_sec_strain: 0.03770123232}
  GLU: {energy_j: 44.28890379, peak_stress_n_per_cm2: 26.95870789, peak_sec_strain: 0.03283821426}
  HAM: {energy_j: 65.55858435, peak_stress_n_per_cm2: 29.66324179, peak_sec_strain: 0.03444603993}
  ILP: {energy_j: 41.18601936, peak_stress_n_per_cm2: 32.54400298, peak_sec_strain: 0.03607991296}
  RF: {energy_j: 21.15582827, peak_stress_n_per_cm2: 29.72645204, peak_sec_strain: 0.03448272148}
  SOL: {energy_j: 22.702156, peak_stress_n_per_cm2: 18.48082997, peak_sec_strain: 0.0271888425}
  TA: {energy_j: 37.72944629, peak_stress_n_per_cm2: 19.94408604, peak_sec_strain: 0.02824470637}
  VAS: {energy_j: 69.12946857, peak_stress_n_per_cm2: 13.70603602, peak_sec_strain: 0.02341455617}
sim_wall_time_s: 0.011195974
integrator_steps: 134
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "aR_0.5"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 171609
  wall_time_s: 1500.37
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.7574213762572115
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.7942870072930446
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.036865631035832992
    failure: 0
