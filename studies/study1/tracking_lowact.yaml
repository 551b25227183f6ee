# Study 1, the start of the performance-based runs: Miller's tracking + MinAct
# variant carried one step further. From results/tracking_minact (tracking and
# MinAct with the 180 free nodes), the same two terms weighted equally, but with
# one gain and one offset per muscle on its whole excitation pattern
# (e = clamp(g e_start + c, 0, 1)) instead of the nodes: pure tracking leaves
# every excitation the tracked angles and GRF do not see near the 0.5 it started
# from, so antagonists stay co-active (mean a^2 0.24 per muscle, CoT 8.2
# J/(m kg)), and lowering a muscle's level means moving its 20 nodes together,
# which CMA-ES on the nodes does only slowly (MinAct -5 % in 35 min). 18 such
# variables move the levels directly.
# GrfImpulse with a tolerance of 0.03 (a band, not an equality; see mincot.yaml).
# Budget: 20 min on 2 cores.
name: tracking-lowact
start: results/tracking_minact/best.yaml
reference: ../../data/reference/running_3.5ms_4subjects_mean_sd.csv
variables:
  excitation_gains: [0.2, 1.2]
  excitation_offsets: [-0.3, 0.3]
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
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
optimizer: {type: cmaes, sigma0: 0.01}
budget: {evaluations: 400000, wall_seconds: 1200}
seed: 7
checkpoint: {every_seconds: 60}
