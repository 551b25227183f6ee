# Study 2, step 1: the nominal sprint. Maximize speed (MaxSpeed) with the
# horizontal-impulse penalty eps_grf (GrfImpulse) from a running solution, the
# periodicity and passive-moment penalties as in study 1, anaerobic energetics
# (S = 1.0, only the reported CoT depends on it). Bounds as docs/studies.md says:
# stride duration within +-1 SD of 1 / (2.10 +- 0.24 Hz), initial forward speed
# 6.4 +- 0.6 m/s (Miller's female sprinters), posture within +-1 SD of the
# running heel-strike posture (widened where that SD is below a few degrees).
#
# 200 decision variables (docs/optimization.md, "sprinting"; `stride optimize`
# reports the count):
#   180  excitation nodes (9 muscle groups x 20)
#     7  initial angles: trunk, hip, knee, ankle of both legs
#     9  initial speeds: the same 7 angular speeds + trunk (hip) x and y speed
#     2  arm swing amplitude and phase
#     1  MTP stiffness
#     1  stride duration
#
# The bound rule (optimize_job.h): when the optimal initial forward speed is
# above 98 % of its upper bound, the bound widens by 1 SD on each side
# (+-1 SD -> +-2 SD -> ...) and the optimization repeats from that optimum;
# attempts go to DIR/attempt_k/, DIR/ gets the last one's best.yaml and a
# summary.yaml with a `bound_rule:` record of every attempt.
#
# Scales: "initial" is each term's value at the start solution as it is
# (before clamping into the bounds). The running start is periodic
# (eps_theta = eps_omega = 0), so Periodicity gets a fixed scale instead: 1,
# weight 2, as study 1's runs, optimized to 2 deg / 15 deg/s so that the result
# keeps a margin inside the 3 deg / 20 deg/s check. The first sprint
# (results/first_formulation/sprint) had scale 1e4 and weight 1: the speed term
# won, 5.66 m/s with the right shank 80 deg off periodic.
#
# Start: study 1's MinAct result (periodic, steady, co-activation lowered;
# ../study1/results/minact). The run from tracking stage 3 (co-contracted: every
# excitation near 0.5; results/from_stage3/sprint) reached only 5.49 m/s in
# 71 min, braking 1.86 times its propulsion (eps_grf 0.86) from an initial
# 5.8 m/s: antagonists working against each other cost the speed. Its stride
# duration (0.72 s) and speed (3.0 m/s) lie outside the sprint bounds, so the
# first candidate is the start clamped into them.
name: sprint
start: ../study1/results/speed_free/minact/best.yaml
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
  trunk_velocity: {x: [5.8, 7.0], y: [-0.8, 0.0]}   # x: 6.4 +- 0.6 m/s (1 SD)
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.4274, 0.5376]                  # 1/(2.10 + 0.24) .. 1/(2.10 - 0.24) s
cost:
  - {type: MaxSpeed, weight: 1, scale: initial}
  # eps_grf: an imbalance of 5 % costs as much as the start's speed term; up
  # to 3 % is free, as in study 1 (a band, not an equality: ../study1/mincot.yaml).
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}   # as study 1 (sprint.yaml says why)
  - {type: PassiveMoments, weight: 0.01, scale: initial}
bound_rule: {variable: trunk_velocity.x, threshold: 0.98, sd: 0.6, widen_sd: 1, max_repeats: 3}
optimizer: {type: cmaes, sigma0: 0.05}
budget: {evaluations: 1000000, wall_seconds: 3500}
seed: 41
checkpoint: {every_seconds: 60}
