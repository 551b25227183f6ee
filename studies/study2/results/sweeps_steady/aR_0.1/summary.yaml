# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2649322836
target_time_s: 0.2649322836
speed_m_per_s: 3.880065735
stride_length_m: 2.055909351
stride_frequency_hz: 1.887274715
stance_fraction: 0.3483221419
flight_fraction: 0.3015554715
toe_off_fraction: 0.3624681841
metabolic_power_w_per_kg: 18.01295727
cot_j_per_m_kg: 4.642436107
muscle_energy_step_j: 260.561005
peak_vgrf_bw: 3.531882448
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 9.884557736
knee_flexion_stance_max_deg: 9.884557736
knee_flexion_swing_max_deg: 78.27666985
knee_rom_stance_deg: 21.1029989
knee_rom_swing_deg: 70.05206144
external_work_j_per_m_kg: 0.8729820123
com_vertical_excursion_m: 0.02478760872
com_vertical_velocity_change_m_per_s: -0.7702661282
com_height_change_m: -0.01762795656
peak_knee_contact_bw: 7.967248718
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.997070846
    thigh_r: 1.995722803
    shank_r: 0.6597192324
    foot_r: -1.980044813
    toes_r: -1.916082294
    thigh_l: -1.999754645
    shank_l: 1.995351348
    foot_l: -1.206651006
    toes_l: -1.25109183
  velocity_error_deg_per_s:
    trunk: 14.99496384
    thigh_r: 14.91206693
    shank_r: 14.93367259
    foot_r: -14.63520817
    toes_r: -7.274880518
    thigh_l: -14.81690427
    shank_l: -11.70386813
    foot_l: 8.011574056
    toes_l: 7.349387639
criteria:
  min_act: 4.574997001
  min_stress: 2352.300477
  min_cot: 4.155330957
  max_speed: -3.880065735
  passive_moment_integral: 164.1143596
  grf_impulse_imbalance: 0.02987763165
muscles:
  BF: {energy_j: 18.1762844, peak_stress_n_per_cm2: 26.33456539, peak_sec_strain: 0.03245582983}
  GAS: {energy_j: 27.28516531, peak_stress_n_per_cm2: 31.39085804, peak_sec_strain: 0.03543492985}
  GLU: {energy_j: 32.66681049, peak_stress_n_per_cm2: 28.87433332, peak_sec_strain: 0.0339848986}
  HAM: {energy_j: 42.41718103, peak_stress_n_per_cm2: 32.50969213, peak_sec_strain: 0.03606088659}
  ILP: {energy_j: 30.60119626, peak_stress_n_per_cm2: 36.1553501, peak_sec_strain: 0.03802912047}
  RF: {energy_j: 15.09983417, peak_stress_n_per_cm2: 33.41894119, peak_sec_strain: 0.03656169644}
  SOL: {energy_j: 18.30488085, peak_stress_n_per_cm2: 18.30287709, peak_sec_strain: 0.02705761415}
  TA: {energy_j: 23.69663172, peak_stress_n_per_cm2: 19.18770606, peak_sec_strain: 0.02770393134}
  VAS: {energy_j: 52.31302081, peak_stress_n_per_cm2: 18.42316277, peak_sec_strain: 0.02714639038}
sim_wall_time_s: 0.007356913
integrator_steps: 138
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "aR_0.1"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 403751
  wall_time_s: 3551
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.3109190390030527
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.3281073883487395
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.017188349345686822
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 4.0889284816945244, of_upper: 0.5841326402420749, fired: false}
  repeats: 0
  final: attempt_0
