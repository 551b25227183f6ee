# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2663740426
target_time_s: 0.2663740426
speed_m_per_s: 2.583213571
stride_length_m: 1.376202084
stride_frequency_hz: 1.877059773
stance_fraction: 0.3840340914
flight_fraction: 0.2301366921
toe_off_fraction: 0.3759855568
metabolic_power_w_per_kg: 16.40658239
cot_j_per_m_kg: 6.351229558
muscle_energy_step_j: 235.8772849
peak_vgrf_bw: 4.417459685
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 10.66542274
knee_flexion_stance_max_deg: 16.99935082
knee_flexion_swing_max_deg: 58.48817677
knee_rom_stance_deg: 17.2140385
knee_rom_swing_deg: 44.82423458
external_work_j_per_m_kg: 1.01410046
com_vertical_excursion_m: 0.03826840486
com_vertical_velocity_change_m_per_s: -0.3238661699
com_height_change_m: -0.01293546786
peak_knee_contact_bw: 10.07350627
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.998252849
    thigh_r: 1.999642845
    shank_r: -0.9988766022
    foot_r: 0.7838473901
    toes_r: 0.8803323359
    thigh_l: -1.521052942
    shank_l: 1.449107688
    foot_l: 1.999312922
    toes_l: 1.962691402
  velocity_error_deg_per_s:
    trunk: 14.99992297
    thigh_r: 14.99746836
    shank_r: 14.98928008
    foot_r: -14.85964022
    toes_r: 14.97292847
    thigh_l: 14.99625736
    shank_l: 14.99718658
    foot_l: 14.12710642
    toes_l: 13.50498911
criteria:
  min_act: 4.392471614
  min_stress: 2332.049001
  min_cot: 5.619582735
  max_speed: -2.583213571
  passive_moment_integral: 54.07145778
  grf_impulse_imbalance: 0.1261726277
muscles:
  BF: {energy_j: 15.7189682, peak_stress_n_per_cm2: 26.52224777, peak_sec_strain: 0.03257130453}
  GAS: {energy_j: 24.98630253, peak_stress_n_per_cm2: 26.45019861, peak_sec_strain: 0.03252703398}
  GLU: {energy_j: 27.76895924, peak_stress_n_per_cm2: 25.71737661, peak_sec_strain: 0.03207327648}
  HAM: {energy_j: 38.48015087, peak_stress_n_per_cm2: 26.44514707, peak_sec_strain: 0.03252392785}
  ILP: {energy_j: 29.14488224, peak_stress_n_per_cm2: 32.62761265, peak_sec_strain: 0.03612623016}
  RF: {energy_j: 13.95631979, peak_stress_n_per_cm2: 29.15561758, peak_sec_strain: 0.03415003192}
  SOL: {energy_j: 14.43091983, peak_stress_n_per_cm2: 21.95858268, peak_sec_strain: 0.02963685723}
  TA: {energy_j: 24.34321168, peak_stress_n_per_cm2: 22.66309466, peak_sec_strain: 0.03010853345}
  VAS: {energy_j: 47.04757048, peak_stress_n_per_cm2: 17.24377429, peak_sec_strain: 0.02626306935}
sim_wall_time_s: 0.01364989
integrator_steps: 136
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_4"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 389691
  wall_time_s: 3501.03
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 1.0449077070167194
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -0.88420796541049307
    grf_impulse: 1.9234525536817419
    periodicity: 0
    passive_moments: 0.0056631187454706505
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 2, upper: 7, optimum: 2.8329147475652698, of_upper: 0.40470210679503854, fired: false}
  repeats: 0
  final: attempt_0
