# Study 2, a probe (not the study's nominal sprint): how fast can the model
# run steadily? The nominal sprint (results/sprint, 58 min) ended at 5.51 m/s
# with its initial forward speed on the bound's lower edge (5.80 m/s) and its
# stride duration near its upper edge, braking 1.59 times what it propels
# (eps_grf 0.59): the bound forces a start faster than the step can keep.
# The first sweep runs (sweeps.yaml, 10 min each, initial speed free in
# 4 .. 9 m/s) all went to 4.0 m/s and still braked more than they propelled.
# Here the nominal problem from that result with the initial forward speed
# free down to 3.0 m/s (study 1's steady running is 3.05-3.13 m/s), and the
# nominal run's scales (as sweeps.yaml says why): where the optimum balances
# the impulses is the model's fastest steady run under these bounds on stride
# duration and posture. sigma0 0.02: the start is a periodic sprint. At most
# 3500 s.
name: sprint_steady
start: results/sprint/best.yaml
model_changes:
  - {path: muscle_defaults.energetics.aerobic_scale, value: 1.0}   # anaerobic: S = 1.0
variables:
  excitations: true
  # +-1 SD around the start's heel-strike posture [deg]: right leg the SD of the
  # reference at 0 % of the stride (hip 11.1, knee 9.5, ankle 6.1), left leg at
  # 50 % (hip 3.7, knee 7.3, ankle 2.9) widened to 6 deg where smaller; trunk
  # 5 deg (the reference has no trunk angle).
  initial_angles: {trunk: 5, hip_r: 11.1, knee_r: 9.5, ankle_r: 6.1, hip_l: 6, knee_l: 7.3, ankle_l: 6}
  # Angular speeds [deg/s]: the half-widths of study 1 (the reference has no
  # speed SD), widened for the faster limbs of a sprint.
  initial_speeds: {trunk: 60, hip_r: 120, knee_r: 250, ankle_r: 250, hip_l: 200, knee_l: 400, ankle_l: 250}
  trunk_velocity: {x: [3.0, 7.0], y: [-0.8, 0.0]}   # x: lower bound 3.0, not 5.8 (see above)
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.4274, 0.5376]                  # 1/(2.10 + 0.24) .. 1/(2.10 - 0.24) s
cost:
  - {type: MaxSpeed, weight: 1, scale: 2.9215}   # the nominal run's scales (sweeps.yaml)
  # eps_grf: an imbalance of 5 % costs as much as the start's speed term; up
  # to 3 % is free, as in study 1 (a band, not an equality: ../study1/mincot.yaml).
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}   # as study 1 (sprint.yaml says why)
  - {type: PassiveMoments, weight: 0.01, scale: 95.48}
bound_rule: {variable: trunk_velocity.x, threshold: 0.98, sd: 0.6, widen_sd: 1, max_repeats: 3}
optimizer: {type: cmaes, sigma0: 0.02}
budget: {evaluations: 1000000, wall_seconds: 3500}
seed: 41
checkpoint: {every_seconds: 60}
