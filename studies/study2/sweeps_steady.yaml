# Study 2, step 2 from the steady sprint: the force-velocity sweeps of
# sweeps.yaml (the same 12 variants, the same cost terms, scales, tolerances
# and rule), each re-optimized from the steady-sprint probe
# (results/sprint_steady/best.yaml, 4.80 m/s, impulses balanced) with the
# probe's bounds on the initial forward speed (3 .. 7 m/s) and its sigma0.
# Why not from the nominal sprint, as sweeps.yaml: that start brakes 1.59
# times what it propels from the 5.8 m/s bound, so each variant's first
# minutes go into finding a steady step, and every sweeps.yaml run ended on
# its 4.0 m/s lower bound; from a steady start each variant only has to adapt
# the steady sprint to its muscles.
# `stride optimize sweeps_steady.yaml -o results/sweeps_steady` runs every
# variant into results/sweeps_steady/<variant>/; `--variants a,b` runs some.
name: sprint_sweeps_steady
start: results/sprint_steady/best.yaml
model_changes:
  - {path: muscle_defaults.energetics.aerobic_scale, value: 1.0}
variables:
  excitations: true
  initial_angles: {trunk: 5, hip_r: 11.1, knee_r: 9.5, ankle_r: 6.1, hip_l: 6, knee_l: 7.3, ankle_l: 6}
  initial_speeds: {trunk: 60, hip_r: 120, knee_r: 250, ankle_r: 250, hip_l: 200, knee_l: 400, ankle_l: 250}
  trunk_velocity: {x: [3.0, 7.0], y: [-0.8, 0.0]}   # the probe's
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.4274, 0.5376]
cost:
  - {type: MaxSpeed, weight: 1, scale: 2.9215}          # the nominal sprint's scales (its start's values), not this start's
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}   # as sprint.yaml: up to 3 % is free
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}   # as study 1 (sprint.yaml says why)
  - {type: PassiveMoments, weight: 0.01, scale: 95.48}
bound_rule: {variable: trunk_velocity.x, threshold: 0.98, sd: 0.6, widen_sd: 1, max_repeats: 3}
optimizer: {type: cmaes, sigma0: 0.02}   # the probe's
budget: {evaluations: 1000000, wall_seconds: 3500}
seed: 42
checkpoint: {every_seconds: 60}
sweep:
  # vmax 4 Lo/s runs slower than the probe's 3 m/s lower bound: from that bound
  # its best step (25 min) averaged 2.69 m/s and braked 13 % more than it
  # propelled. So vmax_4 has the bound lowered to 2 m/s, its only other change.
  - name: vmax_4
    model_changes: [{muscles: all, set: {vmax: 4}}]
    variables: {trunk_velocity: {x: [2.0, 7.0], y: [-0.8, 0.0]}}
  - {parameter: vmax, set: [6, 8, 10, 12, 14]}             # vmax_6 ... vmax_14
  - name: aR_0.1
    model_changes: [{muscles: all, set: {a_rel_base: 0.1, a_rel_ft: 0}}]
  - name: aR_0.3
    model_changes: [{muscles: all, set: {a_rel_base: 0.3, a_rel_ft: 0}}]
  - name: aR_0.5
    model_changes: [{muscles: all, set: {a_rel_base: 0.5, a_rel_ft: 0}}]
  - {parameter: ecc_plateau, set: [1.25, 1.45, 1.65], name: Cecc}   # Cecc_1.25 ...
