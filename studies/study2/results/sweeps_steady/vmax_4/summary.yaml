# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2670174292
target_time_s: 0.2670174292
speed_m_per_s: 2.583247573
stride_length_m: 1.379544252
stride_frequency_hz: 1.872536941
stance_fraction: 0.415730625
flight_fraction: 0.2318784973
toe_off_fraction: 0.3766301668
metabolic_power_w_per_kg: 16.37662274
cot_j_per_m_kg: 6.339548292
muscle_energy_step_j: 235.9590265
peak_vgrf_bw: 4.416602038
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 10.66464119
knee_flexion_stance_max_deg: 17.00259963
knee_flexion_swing_max_deg: 57.74634803
knee_rom_stance_deg: 17.00814092
knee_rom_swing_deg: 44.17521677
external_work_j_per_m_kg: 1.002814975
com_vertical_excursion_m: 0.03841454789
com_vertical_velocity_change_m_per_s: -0.32104768
com_height_change_m: -0.01227972945
peak_knee_contact_bw: 10.12308115
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.996128404
    thigh_r: 1.993561032
    shank_r: -0.9129290368
    foot_r: 0.6686703838
    toes_r: 0.7465932482
    thigh_l: -1.675169121
    shank_l: 1.443629286
    foot_l: 1.998477914
    toes_l: 1.962166396
  velocity_error_deg_per_s:
    trunk: 14.99634801
    thigh_r: 14.96641274
    shank_r: 14.87283974
    foot_r: -13.99678407
    toes_r: 14.97770227
    thigh_l: 14.95903932
    shank_l: 14.91029078
    foot_l: 14.71162577
    toes_l: 14.11901692
criteria:
  min_act: 4.379286644
  min_stress: 2352.280729
  min_cot: 5.6079111
  max_speed: -2.583247573
  passive_moment_integral: 53.40340115
  grf_impulse_imbalance: 0.1589828777
muscles:
  BF: {energy_j: 15.69382611, peak_stress_n_per_cm2: 26.39652299, peak_sec_strain: 0.03249401344}
  GAS: {energy_j: 24.96052609, peak_stress_n_per_cm2: 26.58620431, peak_sec_strain: 0.03261055308}
  GLU: {energy_j: 27.75848174, peak_stress_n_per_cm2: 25.69221115, peak_sec_strain: 0.03205758016}
  HAM: {energy_j: 38.59258884, peak_stress_n_per_cm2: 26.93249529, peak_sec_strain: 0.03282224568}
  ILP: {energy_j: 29.09331712, peak_stress_n_per_cm2: 32.42104836, peak_sec_strain: 0.03601169164}
  RF: {energy_j: 14.00232676, peak_stress_n_per_cm2: 28.95778632, peak_sec_strain: 0.03403397415}
  SOL: {energy_j: 14.43517864, peak_stress_n_per_cm2: 21.78076803, peak_sec_strain: 0.02951661772}
  TA: {energy_j: 24.24113197, peak_stress_n_per_cm2: 22.65608866, peak_sec_strain: 0.03010387926}
  VAS: {energy_j: 47.1816492, peak_stress_n_per_cm2: 17.42409683, peak_sec_strain: 0.02640003411}
sim_wall_time_s: 0.007166411
integrator_steps: 136
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "vmax_4"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 187873
  wall_time_s: 1500.35
  threads: 1
  ranks: 1
  seed: 42
  best_cost: 1.7010310997352009
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -0.88421960392003951
    grf_impulse: 2.5796575531371206
    periodicity: 0
    passive_moments: 0.0055931505181199036
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 2, upper: 7, optimum: 2.8398888443891286, of_upper: 0.40569840634130411, fired: false}
  repeats: 0
  final: attempt_0
