# Study 2, step 2: the force-velocity sweeps, one parameter changed for all
# muscles at a time, the others nominal (vmax 12 Lo/s, C_ecc 1.45, a_R from
# FT), each re-optimized from the nominal sprint (results/sprint/best.yaml).
# `stride optimize sweeps.yaml -o results/sweeps` runs every variant into
# results/sweeps/<variant>/ (docs/cluster.md, "Sweeps").
#
# - vmax: the unloaded shortening velocity [Lo/s]. b_R = a_R vmax follows it;
#   so do the energetics' vmax_FT = vmax and vmax_ST = 0.407 vmax (model.md
#   6.6), as in the model file.
# - a_R: the model computes a_R = a_rel_base + a_rel_ft FT (0.1 + 0.4 FT).
#   "a_R = 0.1, 0.3, 0.5 for all muscles" sets that value for every muscle:
#   a_rel_base = value, a_rel_ft = 0 (b_R = a_R vmax changes with it, as the
#   model derives b_R from the unscaled a_R).
# - C_ecc: the eccentric plateau, ecc_plateau.
#
# The problem is the nominal sprint's (sprint.yaml: 200 variables, the same
# cost terms, tolerances and rule), except that the initial forward speed may
# range further (4 .. 9 m/s): a slower muscle must be free to give a slower
# sprint. The scales of MaxSpeed and PassiveMoments are the nominal run's
# numbers (its start's speed, 2.9215 m/s, and passive-moment integral, 95.48),
# not "initial": from the sprint, "initial" would halve the speed term's weight
# against the penalties and change the problem.
name: sprint_sweeps
start: results/sprint/best.yaml
model_changes:
  - {path: muscle_defaults.energetics.aerobic_scale, value: 1.0}
variables:
  excitations: true
  initial_angles: {trunk: 5, hip_r: 11.1, knee_r: 9.5, ankle_r: 6.1, hip_l: 6, knee_l: 7.3, ankle_l: 6}
  initial_speeds: {trunk: 60, hip_r: 120, knee_r: 250, ankle_r: 250, hip_l: 200, knee_l: 400, ankle_l: 250}
  trunk_velocity: {x: [4.0, 9.0], y: [-0.8, 0.0]}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.4274, 0.5376]
cost:
  - {type: MaxSpeed, weight: 1, scale: 2.9215}          # the nominal sprint's scales (its start's values), not this start's
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}   # as sprint.yaml: up to 3 % is free
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}   # as study 1 (sprint.yaml says why)
  - {type: PassiveMoments, weight: 0.01, scale: 95.48}
bound_rule: {variable: trunk_velocity.x, threshold: 0.98, sd: 0.6, widen_sd: 1, max_repeats: 3}
optimizer: {type: cmaes, sigma0: 0.03}
budget: {evaluations: 1000000, wall_seconds: 3500}
seed: 42
checkpoint: {every_seconds: 60}
sweep:
  - {parameter: vmax, set: [4, 6, 8, 10, 12, 14]}          # vmax_4 ... vmax_14
  - name: aR_0.1
    model_changes: [{muscles: all, set: {a_rel_base: 0.1, a_rel_ft: 0}}]
  - name: aR_0.3
    model_changes: [{muscles: all, set: {a_rel_base: 0.3, a_rel_ft: 0}}]
  - name: aR_0.5
    model_changes: [{muscles: all, set: {a_rel_base: 0.5, a_rel_ft: 0}}]
  - {parameter: ecc_plateau, set: [1.25, 1.45, 1.65], name: Cecc}   # Cecc_1.25 ...
