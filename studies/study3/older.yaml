# Study 3 (virtual aging), older: the young problem (MinAct with the
# periodicity and passive-moment penalties, stride duration free) from the
# young solution, on the default model aged by the `aging` transform of
# ../../models/transforms.yaml (every muscle: Fo -30 % by PCSA -20 % and
# specific tension -12.5 %, FT x 0.7, vmax 12 -> 9.6 Lo/s, SEC strain at Fo and
# force-length unchanged; hip passive range 8 deg less in flexion, 13 deg less
# in extension), plus eps_speed holding the young speed.
#
# Stage 2 of 2: from stage 1's result (older_half.yaml: the same problem on a
# model aged half-way, 25 min), fully aged, for the rest of the hour (35 min).
# Started from the young solution directly, this problem was still far from
# periodic after 18 min (older_half.yaml says by how much).
#
# The young solution is study 1's MinAct result (the same problem as
# young.yaml). `model:` names the default model explicitly: a result folder's
# best.yaml may point at its own (changed) model.yaml, and the aging must be
# applied to the young model once.
name: older
model: ../../models/runner2d.yaml
model_changes:
  - {transform: aging, file: ../../models/transforms.yaml}
start: results/older_half/best.yaml   # stage 1 (older_half.yaml), from the young solution
# Every excitation node of stage 1's result times Fo_half / Fo_aged =
# (0.9 x 0.9375) / 0.7 = 1.2054 (clamped to 1): the aged muscles start near the
# forces that made stage 1's step. Simulated on the aged model, the stage-1
# result unscaled is 873 deg^2 from periodic in its angles (eps_theta),
# scaled 1.1 247, 1.21 184, 1.3 181. With the same seed, the periodicity
# penalty was 0 after 1,122 evaluations from the scaled start; from the
# unscaled one it was 6,036 after 19,380 and the stage ran its 35 min
# without a periodic step (eps_theta 1064 at the end).
start_excitation_scale: 1.2054
reference: ../../data/reference/running_3.5ms_4subjects_mean_sd.csv   # for the report only
variables:
  excitations: true
  initial_angles: {trunk: 5}
  initial_speeds: {trunk: 60, hip_r: 60, knee_r: 150, ankle_r: 150, hip_l: 100, knee_l: 200, ankle_l: 150}
  trunk_velocity: {x: [3.0, 4.5], y: [-0.8, 0.0]}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.60, 0.85]
cost:
  - {type: MinAct, weight: 1, scale: initial}
  # scale 1, not initial: the young run's start (study 1's tracking solution) is
  # periodic (eps = 0), so its Periodicity term fell back to scale 1; the same
  # scale here keeps the periodicity bar as hard as for the young run (the aged
  # model from the young solution starts far from periodic).
  # Tolerances 2 deg and 15 deg/s, inside the 3 deg and 20 deg/s the result is
  # judged by: an optimum sits on the edge of its tolerance, and a margin keeps
  # it periodic under another integrator or accuracy (stride bench).
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}
  - {type: PassiveMoments, weight: 0.01, scale: initial}
  # Steady running: braking and propelling impulses of the horizontal GRF equal
  # (eps_grf). Without it the first runs decelerated or accelerated within the
  # step (impulse ratios 5-8; results/first_formulation). Scale 0.05: an
  # imbalance of 5 % costs as much as the start's criterion. Tolerance 0.03,
  # as study 1 (../study1/mincot.yaml): a band, not an equality.
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
  # eps_speed = (v - v_young)^2 with v_young the young run's speed_m_per_s. A
  # fixed scale (the young speed may be met at the start, so "initial" could
  # divide by ~0): a 0.01 m/s error costs as much as the initial MinAct term,
  # 1 % of 3.5 m/s about 12 times as much (the bar is 1 %).
  - {type: TargetSpeed, weight: 1, scale: 1.0e-4, from_summary: ../study1/results/minact/summary.yaml}
optimizer: {type: cmaes, sigma0: 0.01}
# 2100 s: with stage 1 (1500 s), the hour.
budget: {evaluations: 1000000, wall_seconds: 2100}
seed: 31
checkpoint: {every_seconds: 60}
