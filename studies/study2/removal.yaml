# Study 2, step 4 (beyond the dissertation): remove one muscle property at a
# time, and a torque-driven runner, each re-optimized for maximum speed from
# the nominal sprint (results/sprint/best.yaml), with the sweeps' problem
# (sweeps.yaml: the nominal's cost terms and scales, the initial forward speed
# free in 4 .. 9 m/s). Every variant is a model
# option (model.md 6 / musclemodel/hill_physics.h):
#   no_fv                   force_velocity: false   F_CE = a Fo F_iso at any CC velocity
#   no_activation_dynamics  activation_dynamics: false   a = u
#   no_fl                   force_length: false     F_iso = 1
#   rigid_sec               elastic_sec: false      L_SE = Ls, L_CE = L_MT - Ls
#   torque_driven           the 18 muscles replaced by ideal joint torque
#                           actuators (JointTorqueActuators): a flexor and an
#                           extensor per hip, knee and ankle, M = u max_torque,
#                           u the excitation (no dynamics). 6 x 20 excitation
#                           nodes + the 20 other variables = 140.
# max_torque: the muscles' isometric capacity at 0 rad, sum of Fo x moment arm
# (r = -dL_MT/dtheta of the shipped path polynomials) of the muscles with
# that action: hip flexion ILP + RF 112, hip extension GLU + HAM 202, knee
# flexion BF + HAM + GAS 168, knee extension VAS + RF 263, dorsiflexion TA
# 109, plantarflexion SOL + GAS 278 N m. The torque runner starts from
# torque_start.yaml: the running solution's net muscle moments as
# excitations (make_torque_start.py), since the muscle excitations do not fit
# its channels.
name: sprint_removal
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
    start: torque_start.yaml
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
