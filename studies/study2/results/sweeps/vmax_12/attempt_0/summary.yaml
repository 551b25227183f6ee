# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.2678424855
target_time_s: 0.2678424855
speed_m_per_s: 3.807894123
stride_length_m: 2.039831652
stride_frequency_hz: 1.866768818
stance_fraction: 0.3638248028
flight_fraction: 0.2803511983
toe_off_fraction: 0.3725526726
metabolic_power_w_per_kg: 21.09914383
cot_j_per_m_kg: 5.54089561
muscle_energy_step_j: 313.8465144
peak_vgrf_bw: 3.50205528
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 4.493861608
knee_flexion_stance_max_deg: 11.77240232
knee_flexion_swing_max_deg: 83.49060421
knee_rom_stance_deg: 26.55077385
knee_rom_swing_deg: 77.12437652
external_work_j_per_m_kg: 0.9340381268
com_vertical_excursion_m: 0.02224404174
peak_knee_contact_bw: 8.824399959
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -1.993210846
    thigh_r: 1.905414481
    shank_r: 0.03304840336
    foot_r: -1.878637724
    toes_r: -1.83791024
    thigh_l: -1.16159848
    shank_l: 1.712541153
    foot_l: 0.04697352566
    toes_l: 0.004801149984
  velocity_error_deg_per_s:
    trunk: 14.21733308
    thigh_r: 14.70940589
    shank_r: 11.97287779
    foot_r: -6.788691163
    toes_r: -3.50297474
    thigh_l: 14.1088512
    shank_l: 13.55797623
    foot_l: 5.106585621
    toes_l: 4.615572817
criteria:
  min_act: 4.097126785
  min_stress: 2799.622805
  min_cot: 5.04455828
  max_speed: -3.807894123
  passive_moment_integral: 336.3163733
  grf_impulse_imbalance: 0.02863369462
muscles:
  BF: {energy_j: 19.42364354, peak_stress_n_per_cm2: 21.35425518, peak_sec_strain: 0.02922618764}
  GAS: {energy_j: 33.72432277, peak_stress_n_per_cm2: 31.35988482, peak_sec_strain: 0.03541744442}
  GLU: {energy_j: 31.91102201, peak_stress_n_per_cm2: 23.72231368, peak_sec_strain: 0.03080409952}
  HAM: {energy_j: 58.1416594, peak_stress_n_per_cm2: 31.31590549, peak_sec_strain: 0.03539260022}
  ILP: {energy_j: 39.07958771, peak_stress_n_per_cm2: 32.09737879, peak_sec_strain: 0.03583148248}
  RF: {energy_j: 19.48015724, peak_stress_n_per_cm2: 19.78180834, peak_sec_strain: 0.02812956326}
  SOL: {energy_j: 18.39261899, peak_stress_n_per_cm2: 18.05563876, peak_sec_strain: 0.02687425425}
  TA: {energy_j: 28.6973015, peak_stress_n_per_cm2: 18.57845036, peak_sec_strain: 0.0272603644}
  VAS: {energy_j: 64.99620122, peak_stress_n_per_cm2: 13.58114969, peak_sec_strain: 0.02330763797}
sim_wall_time_s: 0.008310729
integrator_steps: 146
optimization:
  experiment: "studies/study2/sweeps.yaml"
  variant: "vmax_12"
  optimizer: cmaes
  decision_variables: 200
  evaluations: 57115
  wall_time_s: 560.485
  threads: 1
  ranks: 1
  seed: 42
  best_cost: -1.26818002213215
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    max_speed: -1.3034037730016304
    grf_impulse: 0
    periodicity: 0
    passive_moments: 0.035223750869480437
    failure: 0
