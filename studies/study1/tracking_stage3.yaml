# Study 1, data tracking, third stage: from the second stage's best
# (results/tracking_stage2), which met the tracking bars but was not periodic
# (the trunk pitched forward over the step), with the periodicity penalty
# weighted ten times the tracking term. Run with the ros2 integrator (about 20x
# the evaluations per second of stage 2's RK-Merson).
name: tracking-stage3
start: results/tracking_stage2/best.yaml
reference: ../../data/reference/running_3.5ms_4subjects_mean_sd.csv
variables:
  excitations: true
  initial_angles: {trunk: 10}
  initial_speeds: {trunk: 60, hip_r: 60, knee_r: 150, ankle_r: 150, hip_l: 100, knee_l: 200, ankle_l: 150}
  trunk_velocity: {x: [3.2, 3.8], y: [-0.8, 0.0]}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
cost:
  - {type: Tracking, weight: 1, scale: initial}
  - {type: Periodicity, weight: 10, scale: initial}
  - {type: PassiveMoments, weight: 0.01, scale: initial}
optimizer: {type: cmaes, sigma0: 0.03}
budget: {evaluations: 400000, wall_seconds: 2700}
seed: 3
checkpoint: {every_seconds: 60}
