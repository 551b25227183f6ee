# stride simulate: measures of one simulated stride (analysis.md); units in the key names
status: ok
end_time_s: 0.32802046
target_time_s: 0.32802046
speed_m_per_s: 4.289982922
stride_length_m: 2.814404343
stride_frequency_hz: 1.524295161
stance_fraction: 0.2631564719
flight_fraction: 0.4723816073
toe_off_fraction: 0.2966937251
metabolic_power_w_per_kg: 17.98611287
cot_j_per_m_kg: 4.192583791
muscle_energy_step_j: 322.0711151
peak_vgrf_bw: 4.162757054
impact_peak_bw: .nan
impact_peak_distinct: false
loading_rate_bw_per_s: .nan
knee_flexion_heelstrike_deg: 13.3293
knee_flexion_stance_max_deg: 43.58347899
knee_flexion_swing_max_deg: 75.30163169
knee_rom_stance_deg: 30.41623313
knee_rom_swing_deg: 62.12751258
external_work_j_per_m_kg: 0.4111250111
com_vertical_excursion_m: 0.05806437661
peak_knee_contact_bw: 10.14402279
periodicity:
  ok: true
  eps_theta: 0
  eps_omega: 0
  angle_error_deg:
    trunk: -2.671194683
    thigh_r: 1.327032818
    shank_r: 1.482213713
    foot_r: -2.864440464
    toes_r: -2.828902682
    thigh_l: 1.566145093
    shank_l: 0.2172722965
    foot_l: -1.879745181
    toes_l: -1.910930962
  velocity_error_deg_per_s:
    trunk: -15.8285454
    thigh_r: 2.06361383
    shank_r: 12.57146768
    foot_r: -11.64026538
    toes_r: -5.458577645
    thigh_l: -13.58595632
    shank_l: -9.141484533
    foot_l: -9.480433971
    toes_l: -9.693709129
criteria:
  min_act: 3.068963928
  min_stress: 2787.738872
  min_cot: 3.752022597
  max_speed: -4.289982922
  passive_moment_integral: 52.13241963
  grf_impulse_imbalance: 4.060650737
reference: "../../data/reference/running_3.5ms_4subjects_mean_sd.csv"
rmse_sd:
  ankle: 2.10201351
  grf_x: 7.725157949
  grf_y: 10.97922637
  hip: 0.9877782729
  knee: 2.448414372
  mean: 4.848518094
rmse_abs:
  ankle_deg: 8.498028439
  grf_x_bw: 0.1340233193
  grf_y_bw: 0.5142836925
  hip_deg: 7.951760525
  knee_deg: 17.66462874
muscles:
  BF: {energy_j: 23.22830939, peak_stress_n_per_cm2: 27.1678778, peak_sec_strain: 0.03296536214}
  GAS: {energy_j: 39.61627587, peak_stress_n_per_cm2: 18.93434643, peak_sec_strain: 0.02752042616}
  GLU: {energy_j: 45.52792233, peak_stress_n_per_cm2: 33.85775118, peak_sec_strain: 0.03680095146}
  HAM: {energy_j: 52.93999557, peak_stress_n_per_cm2: 16.68606467, peak_sec_strain: 0.02583491023}
  ILP: {energy_j: 40.36425931, peak_stress_n_per_cm2: 30.91176843, peak_sec_strain: 0.03516348565}
  RF: {energy_j: 23.48015166, peak_stress_n_per_cm2: 14.09781461, peak_sec_strain: 0.02374684368}
  SOL: {energy_j: 26.28236119, peak_stress_n_per_cm2: 21.69339905, peak_sec_strain: 0.02945735703}
  TA: {energy_j: 37.4902496, peak_stress_n_per_cm2: 22.26049393, peak_sec_strain: 0.0298399021}
  VAS: {energy_j: 33.14159021, peak_stress_n_per_cm2: 23.43539634, peak_sec_strain: 0.03061724754}
sim_wall_time_s: 0.134326844
integrator_steps: 204
optimization:
  experiment: "mincot.yaml"
  optimizer: cmaes
  evaluations: 38532
  wall_time_s: 3504.47
  threads: 2
  seed: 21
  best_cost: 0.49016781618274952
  stop_reason: time budget used
  stop_detail: ""
  cost_parts:
    min_cot: 0.48551529227785456
    periodicity: 0
    passive_moments: 0.0046525239048949389
    failure: 0
