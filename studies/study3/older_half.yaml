# Study 3 (virtual aging), older, stage 1 of 2: the older problem of
# older.yaml (MinAct, periodicity, passive moments, eps_grf, eps_speed at the
# young speed, 194 variables) on a model aged half-way, from the young
# solution. Stage 2 (older.yaml) ages it fully from this result: a
# continuation in the aging, so that each stage starts near a periodic step
# and CMA-ES can stay at study 1's small step size (sigma0 0.01).
# Why: from the young solution directly, on the fully aged model, 194
# variables at sigma0 0.03 were still far from periodic after 30,000
# evaluations (18 min: periodicity 4384, 0.29 m/s off the young speed,
# impulse excess 4.3), and per-muscle gains and offsets in place of the nodes
# (32 variables, 11 min) did worse (periodicity 11,600). Neither is kept; the
# issue's note has them. Budget: 25 min of the hour.
name: older_half
model: ../../models/runner2d.yaml
model_changes:
  # Half of the `aging` transform (../../models/transforms.yaml): each factor
  # and shift half-way from the young value.
  - {muscles: all, scale: {pcsa: 0.9, specific_tension: 0.9375, ft: 0.85}}
  - {muscles: all, set: {vmax: 10.8}}
  - {passive_range: {joint: hip, flexion_deg: -4, extension_deg: -6.5}}
start: ../study1/results/minact/best.yaml   # the young solution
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
# 1500 s: with stage 2 (older.yaml, 2100 s), the hour.
budget: {evaluations: 1000000, wall_seconds: 1500}
seed: 31
checkpoint: {every_seconds: 60}
