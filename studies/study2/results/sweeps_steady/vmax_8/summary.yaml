# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2639795603
target_time_s: 0.2639795603
speed_m_per_s: 4.142970086
stride_length_m: 2.187318843
stride_frequency_hz: 1.89408604
stance_fraction: 0.3341522231
flight_fraction: 0.3299163784
toe_off_fraction: 0.3585148276
metabolic_power_w_per_kg: 19.71265071
cot_j_per_m_kg: 4.758096317
muscle_energy_step_j: 286.9937453
peak_vgrf_bw: 3.876959098
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 4.676271988
knee_flexion_stance_max_deg: 11.40154428
knee_flexion_swing_max_deg: 82.37011686
knee_rom_stance_deg: 24.73350745
knee_rom_swing_deg: 73.80893109
external_work_j_per_m_kg: 0.891844893
com_vertical_excursion_m: 0.02385007063
com_vertical_velocity_change_m_per_s: -0.6767294765
com_height_change_m: -0.01322911065
peak_knee_contact_bw: 8.461980816
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.998520158
    thigh_r: 1.973749724
    shank_r: -1.911164055
    foot_r: -1.999377823
    toes_r: -1.951488191
    thigh_l: -1.977407193
    shank_l: -1.449840746
    foot_l: -1.344462188
    toes_l: -1.393753586
  velocity_error_deg_per_s:
    trunk: 12.69173322
    thigh_r: 14.54258377
    shank_r: 14.44131905
    foot_r: -11.81066368
    toes_r: -6.81693985
    thigh_l: -1.911093405
    shank_l: -6.025578383
    foot_l: 1.871546404
    toes_l: 1.123229997
criteria:
  min_act: 4.201984571
  min_stress: 2347.354212
  min_cot: 4.301901857
  max_speed: -4.142970086
  passive_moment_integral: 245.4939508
  grf_impulse_imbalance: 0.0299816828
muscles:
  BF: {energy_j: 19.54766622, peak_stress_n_per_cm2: 25.35392425, peak_sec_strain: 0.03184583069}
  GAS: {energy_j: 30.26893607, peak_stress_n_per_cm2: 33.30005327, peak_sec_strain: 0.03649660435}
  GLU: {energy_j: 35.65316926, peak_stress_n_per_cm2: 27.93155314, peak_sec_strain: 0.03342547121}
  HAM: {energy_j: 50.80110332, peak_stress_n_per_cm2: 28.92686411, peak_sec_strain: 0.03401579775}
  ILP: {energy_j: 35.36993653, peak_stress_n_per_cm2: 35.47241629, peak_sec_strain: 0.03766824461}
  RF: {energy_j: 15.10411487, peak_stress_n_per_cm2: 30.53314297, peak_sec_strain: 0.03494747078}
  SOL: {energy_j: 16.70890467, peak_stress_n_per_cm2: 14.86032091, peak_sec_strain: 0.02438058104}
  TA: {energy_j: 26.99948439, peak_stress_n_per_cm2: 16.99517453, peak_sec_strain: 0.02607307806}
  VAS: {energy_j: 56.54043001, peak_stress_n_per_cm2: 15.15276921, peak_sec_strain: 0.02461931698}
sim_wall_time_s: 0.007087649
integrator_steps: 136
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_8"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 174725
  wall_time_s: 1500.41
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.3923853401309578
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.4180968976049513
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.025711557473993511
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 4.3010214444081933, of_upper: 0.61443163491545616, fired: false}
  repeats: 0
  final: attempt_0
