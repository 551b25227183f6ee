# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2687608409
target_time_s: 0.2687608409
speed_m_per_s: 5.362232274
stride_length_m: 2.88231611
stride_frequency_hz: 1.860390071
stance_fraction: 0.2340002528
flight_fraction: 0.5319994943
toe_off_fraction: 0.3199044884
metabolic_power_w_per_kg: 22.00469142
cot_j_per_m_kg: 4.103643837
muscle_energy_step_j: 329.7685243
peak_vgrf_bw: 7.383162814
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 3.830878198
knee_flexion_stance_max_deg: 3.830878198
knee_flexion_swing_max_deg: 65.49760425
knee_rom_stance_deg: 13.72248629
knee_rom_swing_deg: 65.12569978
external_work_j_per_m_kg: 0.6699703395
com_vertical_excursion_m: 0.07811375362
peak_knee_contact_bw: 14.48102615
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: 1.988975542
    thigh_r: -1.660732646
    shank_r: 1.798241088
    foot_r: -1.639292729
    toes_r: -1.628165424
    thigh_l: -1.953309522
    shank_l: -1.396080417
    foot_l: 1.614296989
    toes_l: 1.576277892
  velocity_error_deg_per_s:
    trunk: -11.68213894
    thigh_r: -8.184100674
    shank_r: 1.053698304
    foot_r: -12.33398468
    toes_r: -12.41130531
    thigh_l: 6.881335381
    shank_l: -1.174115653
    foot_l: 7.526502344
    toes_l: 7.430931482
criteria:
  min_act: 4.875630856
  min_stress: 4060.099812
  min_cot: 3.751178687
  max_speed: -5.362232274
  passive_moment_integral: 175.7873097
  grf_impulse_imbalance: 2.705682559
muscles:
  BF: {energy_j: 21.9872544, peak_stress_n_per_cm2: 32.23701828, peak_sec_strain: 0.03590933442}
  GAS: {energy_j: 31.1309467, peak_stress_n_per_cm2: 37.65812316, peak_sec_strain: 0.038811402}
  GLU: {energy_j: 40.1894797, peak_stress_n_per_cm2: 24.02160295, peak_sec_strain: 0.03099780828}
  HAM: {energy_j: 60.34773852, peak_stress_n_per_cm2: 27.59110493, peak_sec_strain: 0.03322114082}
  ILP: {energy_j: 35.50700295, peak_stress_n_per_cm2: 41.5537792, peak_sec_strain: 0.04076948772}
  RF: {energy_j: 17.12534894, peak_stress_n_per_cm2: 20.72545606, peak_sec_strain: 0.02879267673}
  SOL: {energy_j: 15.8509336, peak_stress_n_per_cm2: 17.71970175, peak_sec_strain: 0.02662306228}
  TA: {energy_j: 31.63776359, peak_stress_n_per_cm2: 24.35745922, peak_sec_strain: 0.03121375288}
  VAS: {energy_j: 75.99205589, peak_stress_n_per_cm2: 17.76460331, peak_sec_strain: 0.02665678174}
sim_wall_time_s: 0.046917011
integrator_steps: 126
optimization:
  experiment: "sprint.yaml"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 52174
  wall_time_s: 1895.22
  threads: 2
  ranks: 1
  seed: 41
  best_cost: 52.402310151811456
  stop_reason: interrupted
  stop_detail: ""
  cost_parts:
    max_speed: -1.7272407291119658
    grf_impulse: 54.113651189274599
    periodicity: 0
    passive_moments: 0.01589969164882879
    failure: 0
