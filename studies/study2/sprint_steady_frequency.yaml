# Study 2, a test of one suspected cause of the slow sprint: every steady run
# (sprint_steady, sweeps_steady, removal_steady) ends with its stride duration
# near the 0.5376 s upper bound, the stride frequency near the bound's lower
# 1.86 Hz (2.10 - 1 SD). Would a lower frequency make the model faster? The
# probe's problem from the probe's result, with the stride duration free to
# 1/(2.10 - 2 SD) = 0.617 s (1.62 Hz); everything else as sprint_steady.yaml.
# Compare with sweeps_steady's vmax_12: the same start and budget with the
# 1-SD bound.
name: sprint_steady_frequency
start: results/sprint_steady/best.yaml
model_changes:
  - {path: muscle_defaults.energetics.aerobic_scale, value: 1.0}   # anaerobic: S = 1.0
variables:
  excitations: true
  initial_angles: {trunk: 5, hip_r: 11.1, knee_r: 9.5, ankle_r: 6.1, hip_l: 6, knee_l: 7.3, ankle_l: 6}
  initial_speeds: {trunk: 60, hip_r: 120, knee_r: 250, ankle_r: 250, hip_l: 200, knee_l: 400, ankle_l: 250}
  trunk_velocity: {x: [3.0, 7.0], y: [-0.8, 0.0]}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.4274, 0.6173]                  # 1/(2.10 + 0.24) .. 1/(2.10 - 2 x 0.24) s
cost:
  - {type: MaxSpeed, weight: 1, scale: 2.9215}
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}
  - {type: PassiveMoments, weight: 0.01, scale: 95.48}
bound_rule: {variable: trunk_velocity.x, threshold: 0.98, sd: 0.6, widen_sd: 1, max_repeats: 3}
optimizer: {type: cmaes, sigma0: 0.02}
budget: {evaluations: 1000000, wall_seconds: 3500}
seed: 42
checkpoint: {every_seconds: 60}
