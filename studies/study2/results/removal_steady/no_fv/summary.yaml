# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2494334125
target_time_s: 0.2494334125
speed_m_per_s: 6.591918655
stride_length_m: 3.28848953
stride_frequency_hz: 2.004542996
stance_fraction: 0.2941769772
flight_fraction: 0.409769729
toe_off_fraction: 0.268158447
metabolic_power_w_per_kg: 35.95845702
cot_j_per_m_kg: 5.454930333
muscle_energy_step_j: 518.3665011
peak_vgrf_bw: 9.42231176
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 10.65281335
knee_flexion_stance_max_deg: 10.65281335
knee_flexion_swing_max_deg: 52.47032531
knee_rom_stance_deg: 26.38754194
knee_rom_swing_deg: 63.02538289
external_work_j_per_m_kg: 1.033291744
com_vertical_excursion_m: 0.04054841769
com_vertical_velocity_change_m_per_s: -0.5506356542
com_height_change_m: -0.009132025006
peak_knee_contact_bw: 13.84343202
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -0.8345195678
    thigh_r: -1.707826097
    shank_r: 1.682694401
    foot_r: -1.957226254
    toes_r: -1.874388852
    thigh_l: -1.439084166
    shank_l: -1.407937175
    foot_l: -1.872537112
    toes_l: -1.878034148
  velocity_error_deg_per_s:
    trunk: 14.28557458
    thigh_r: 14.33429399
    shank_r: 10.71298383
    foot_r: -11.46439664
    toes_r: 12.97371946
    thigh_l: 9.054293892
    shank_l: 14.40928204
    foot_l: 12.97444694
    toes_l: 11.96193651
criteria:
  min_act: 4.20576539
  min_stress: 4127.475511
  min_cot: 5.16821563
  max_speed: -6.591918655
  passive_moment_integral: 568.1971819
  grf_impulse_imbalance: 0.02912575211
muscles:
  BF: {energy_j: 27.62661682, peak_stress_n_per_cm2: 23.03347466, peak_sec_strain: 0.03035356624}
  GAS: {energy_j: 66.11283414, peak_stress_n_per_cm2: 25.98269103, peak_sec_strain: 0.0322382946}
  GLU: {energy_j: 66.64961353, peak_stress_n_per_cm2: 32.3912309, peak_sec_strain: 0.03599512789}
  HAM: {energy_j: 90.02222326, peak_stress_n_per_cm2: 30.6772097, peak_sec_strain: 0.03502982125}
  ILP: {energy_j: 44.78989512, peak_stress_n_per_cm2: 31.92563491, peak_sec_strain: 0.03573549207}
  RF: {energy_j: 36.88107858, peak_stress_n_per_cm2: 21.93953799, peak_sec_strain: 0.02962400232}
  SOL: {energy_j: 35.81747814, peak_stress_n_per_cm2: 16.44769618, peak_sec_strain: 0.02564971387}
  TA: {energy_j: 61.49621393, peak_stress_n_per_cm2: 25.35116947, peak_sec_strain: 0.03184410116}
  VAS: {energy_j: 88.97054759, peak_stress_n_per_cm2: 17.03635635, peak_sec_strain: 0.02610467878}
sim_wall_time_s: 0.012138372
integrator_steps: 146
optimization:
  experiment: "removal_steady.yaml"
  variant: "no_fv"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 271739
  wall_time_s: 3551.15
  threads: 1
  ranks: 1
  seed: 43
  best_cost: -2.1968377563917185
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -2.2563473062349964
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.059509549843277838
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 6.8079066142512907, of_upper: 0.97255808775018437, fired: false}
  repeats: 0
  final: attempt_0
