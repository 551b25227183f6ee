# Study 1, the optional variant (docs/studies.md, Miller mentions it): data tracking
# with the MinAct term added, which lowers the co-activation of pure tracking.
# Pure tracking leaves every excitation that the tracked angles and GRF do not
# see where the start put it (0.5 at every node; results/tracking_stage4 still
# has antagonists active together: TA 53 J and BF 34 J per stride), so its CoT
# is 8.3 J/(m kg). From stage 4 (periodic and steady), the same variables and
# penalties, tracking and MinAct weighted equally (each scaled by its value at
# the start). Budget: 35 min on 2 cores.
name: tracking-minact
start: results/tracking_stage4/best.yaml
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
  - {type: MinAct, weight: 1, scale: initial}
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}
  - {type: PassiveMoments, weight: 0.01, scale: initial}
  - {type: GrfImpulse, weight: 1, scale: 0.05}
optimizer: {type: cmaes, sigma0: 0.03}
budget: {evaluations: 400000, wall_seconds: 2100}
seed: 5
checkpoint: {every_seconds: 60}
