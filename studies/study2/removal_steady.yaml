# Study 2, step 4 from the steady sprint: the removal variants of
# removal.yaml (the same five model options, cost terms, scales, tolerances
# and rule), each re-optimized for maximum speed from the steady-sprint probe
# (results/sprint_steady/best.yaml, 4.80 m/s, impulses balanced) with the
# probe's bounds on the initial forward speed (3 .. 7 m/s) and its sigma0,
# as sweeps_steady.yaml does for the sweeps. Why: removal.yaml's runs start
# from the nominal sprint, which brakes from its 5.8 m/s bound, so each
# variant first has to find a steady step; these compare steady steps with
# the steady sprint. The torque runner starts from torque_start_steady.yaml,
# the steady sprint's net muscle moments (make_torque_start.py).
# removal.yaml's header documents the variants and the torque actuators.
name: sprint_removal_steady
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
  - {type: MaxSpeed, weight: 1, scale: 2.9215}          # the nominal sprint's scales, as removal.yaml
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}   # as sprint.yaml: up to 3 % is free
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}   # as study 1 (sprint.yaml says why)
  - {type: PassiveMoments, weight: 0.01, scale: 95.48}
bound_rule: {variable: trunk_velocity.x, threshold: 0.98, sd: 0.6, widen_sd: 1, max_repeats: 3}
optimizer: {type: cmaes, sigma0: 0.02}   # the probe's
budget: {evaluations: 1000000, wall_seconds: 3500}
seed: 43
checkpoint: {every_seconds: 60}
sweep:
  - name: no_fv
    model_changes: [{muscles: all, set: {force_velocity: false}}]
  - name: no_activation_dynamics
    model_changes: [{muscles: all, set: {activation_dynamics: false}}]
  - name: no_fl
    model_changes: [{muscles: all, set: {force_length: false}}]
  - name: rigid_sec
    model_changes: [{muscles: all, set: {elastic_sec: false}}]
  - name: torque_driven
    start: torque_start_steady.yaml
    model_changes:
      - {path: muscles, value: []}
      - path: forces
        append:
          type: JointTorqueActuators
          sides: [r, l]
          actuators:
            - {name: HIP_FLEX,  joint: hip,   direction: 1,  max_torque: 112}
            - {name: HIP_EXT,   joint: hip,   direction: -1, max_torque: 202}
            - {name: KNEE_FLEX, joint: knee,  direction: 1,  max_torque: 168}
            - {name: KNEE_EXT,  joint: knee,  direction: -1, max_torque: 263}
            - {name: ANKLE_DF,  joint: ankle, direction: 1,  max_torque: 109}
            - {name: ANKLE_PF,  joint: ankle, direction: -1, max_torque: 278}
