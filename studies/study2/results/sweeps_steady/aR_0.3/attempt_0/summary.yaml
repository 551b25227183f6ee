# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2644068649
target_time_s: 0.2644068649
speed_m_per_s: 4.836957649
stride_length_m: 2.557849616
stride_frequency_hz: 1.891025031
stance_fraction: 0.3041236353
flight_fraction: 0.3900053954
toe_off_fraction: 0.3413809562
metabolic_power_w_per_kg: 22.34660824
cot_j_per_m_kg: 4.619971863
muscle_energy_step_j: 329.9409268
peak_vgrf_bw: 4.308879197
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -0.596100069
knee_flexion_stance_max_deg: 6.246163119
knee_flexion_swing_max_deg: 92.40456007
knee_rom_stance_deg: 22.00151464
knee_rom_swing_deg: 92.99786474
external_work_j_per_m_kg: 0.9750025467
com_vertical_excursion_m: 0.02334865465
com_vertical_velocity_change_m_per_s: -0.7262495778
com_height_change_m: -0.01812443563
peak_knee_contact_bw: 9.659027554
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.982179096
    thigh_r: 1.983657843
    shank_r: 1.980862443
    foot_r: -1.952277167
    toes_r: -1.901604591
    thigh_l: -1.664017876
    shank_l: 1.983050421
    foot_l: -0.8668926336
    toes_l: -0.9078919837
  velocity_error_deg_per_s:
    trunk: 14.51988824
    thigh_r: 13.46218448
    shank_r: 14.64732441
    foot_r: 1.82292242
    toes_r: 6.362005287
    thigh_l: 14.3443658
    shank_l: -9.6932378
    foot_l: -12.49996535
    toes_l: -13.15366098
criteria:
  min_act: 4.42643084
  min_stress: 2684.247738
  min_cot: 4.229230381
  max_speed: -4.836957649
  passive_moment_integral: 425.2699955
  grf_impulse_imbalance: 0.02991059652
muscles:
  BF: {energy_j: 21.37517407, peak_stress_n_per_cm2: 25.73367212, peak_sec_strain: 0.03208343513}
  GAS: {energy_j: 34.7136664, peak_stress_n_per_cm2: 35.65578992, peak_sec_strain: 0.03776548043}
  GLU: {energy_j: 42.06111583, peak_stress_n_per_cm2: 27.12136644, peak_sec_strain: 0.0329371319}
  HAM: {energy_j: 58.06432729, peak_stress_n_per_cm2: 29.68071469, peak_sec_strain: 0.0344561825}
  ILP: {energy_j: 39.95014746, peak_stress_n_per_cm2: 35.15819577, peak_sec_strain: 0.03750103773}
  RF: {energy_j: 20.19988839, peak_stress_n_per_cm2: 26.37829052, peak_sec_strain: 0.03248278961}
  SOL: {energy_j: 19.9873945, peak_stress_n_per_cm2: 17.85063577, peak_sec_strain: 0.02672124611}
  TA: {energy_j: 31.82205077, peak_stress_n_per_cm2: 17.38227497, peak_sec_strain: 0.02636837118}
  VAS: {energy_j: 61.76716206, peak_stress_n_per_cm2: 13.69007531, peak_sec_strain: 0.02340091905}
sim_wall_time_s: 0.013626308
integrator_steps: 137
optimization:
  experiment: "studies/study2/sweeps_steady.yaml"
  variant: "aR_0.3"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 159753
  wall_time_s: 1500.46
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.6111016272414669
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.6556418446121872
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.04454021737072035
    failure: 0
