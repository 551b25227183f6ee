# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.263225878
target_time_s: 0.263225878
speed_m_per_s: 4.927480306
stride_length_m: 2.594080659
stride_frequency_hz: 1.899509288
stance_fraction: 0.3067451846
flight_fraction: 0.3847467652
toe_off_fraction: 0.3409690685
metabolic_power_w_per_kg: 22.46851053
cot_j_per_m_kg: 4.559837714
muscle_energy_step_j: 330.4245867
peak_vgrf_bw: 4.350854585
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: -0.7807676513
knee_flexion_stance_max_deg: 6.054122378
knee_flexion_swing_max_deg: 93.12871378
knee_rom_stance_deg: 21.89578259
knee_rom_swing_deg: 93.909207
external_work_j_per_m_kg: 0.9825319685
com_vertical_excursion_m: 0.02220092063
com_vertical_velocity_change_m_per_s: -0.7151147692
com_height_change_m: -0.01861316026
peak_knee_contact_bw: 9.677128481
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.999011813
    thigh_r: 1.999366735
    shank_r: 1.999092301
    foot_r: -1.998359337
    toes_r: -1.947742668
    thigh_l: -1.842610115
    shank_l: 1.999946785
    foot_l: -1.380614475
    toes_l: -1.421787316
  velocity_error_deg_per_s:
    trunk: 14.99659371
    thigh_r: 14.97444518
    shank_r: 14.95167069
    foot_r: -1.055087559
    toes_r: 3.045778164
    thigh_l: 14.9867249
    shank_l: -7.388086316
    foot_l: -12.30124661
    toes_l: -12.71744174
criteria:
  min_act: 4.48052933
  min_stress: 2702.31168
  min_cot: 4.176274537
  max_speed: -4.927480306
  passive_moment_integral: 433.7396291
  grf_impulse_imbalance: 0.0299979145
muscles:
  BF: {energy_j: 21.38130516, peak_stress_n_per_cm2: 26.21068453, peak_sec_strain: 0.03237942629}
  GAS: {energy_j: 34.5773513, peak_stress_n_per_cm2: 35.4948734, peak_sec_strain: 0.03768016466}
  GLU: {energy_j: 42.81276087, peak_stress_n_per_cm2: 27.43300078, peak_sec_strain: 0.03312582122}
  HAM: {energy_j: 58.84333612, peak_stress_n_per_cm2: 30.12027012, peak_sec_strain: 0.03471038361}
  ILP: {energy_j: 39.61501952, peak_stress_n_per_cm2: 35.26452107, peak_sec_strain: 0.03755770018}
  RF: {energy_j: 20.02136804, peak_stress_n_per_cm2: 26.66838463, peak_sec_strain: 0.03266091525}
  SOL: {energy_j: 19.90223883, peak_stress_n_per_cm2: 17.75352977, peak_sec_strain: 0.0266484642}
  TA: {energy_j: 31.70432788, peak_stress_n_per_cm2: 17.39638011, peak_sec_strain: 0.02637906754}
  VAS: {energy_j: 61.56687893, peak_stress_n_per_cm2: 13.73986917, peak_sec_strain: 0.02344343761}
sim_wall_time_s: 0.007246333
integrator_steps: 136
optimization:
  experiment: "sweeps_steady.yaml"
  variant: "aR_0.3"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 411617
  wall_time_s: 3550.87
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.6411995617951776
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.6866268375752733
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.045427275780095831
    failure: 0
bound_rule:
  variable: trunk_velocity.x
  threshold: 0.97999999999999998
  sd: 0.59999999999999998
  widen_sd: 1
  max_repeats: 3
  attempts:
    - {folder: attempt_0, lower: 3, upper: 7, optimum: 5.0489314871379243, of_upper: 0.72127592673398921, fired: false}
  repeats: 0
  final: attempt_0
