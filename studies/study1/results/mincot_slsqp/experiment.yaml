# The experiment of this result: a copy of studies/study1/mincot_slsqp.yaml with its paths relative to this folder.
# Study 1, MinCoT by SLSQP with finite-difference gradients (docs/optimization.md):
# the problem of mincot.yaml (its variables; the start is the MinAct SLSQP optimum (results/minact_slsqp), a feasible start)
# with the penalties posed as constraints, and the step integrated in 350
# fixed ros2 steps (about 1 ms) so that the cost is a smooth function of the
# 191 variables. Same formulation as the CMA-ES runs: segment periodicity
# within 2 deg and 15 deg/s, the horizontal impulses within 3 % of balance,
# a speed floor of 3.05 m/s, the passive-moment term in the cost.
# A gradient is 192 simulations in one batch (--threads 2).
name: mincot_slsqp
start: ../minact_slsqp/best.yaml
reference: ../../../../data/reference/running_3.5ms_4subjects_mean_sd.csv   # for the report only
simulation: {integrator: ros2, fixed_steps: 350}
variables:
  excitations: true
  initial_speeds: {trunk: 60, hip_r: 60, knee_r: 150, ankle_r: 150, hip_l: 100, knee_l: 200, ankle_l: 150}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.60, 0.85]
cost:
  - {type: MinCoT, weight: 1, scale: initial}
  - {type: PassiveMoments, weight: 0.01, scale: initial}
constraints:
  - {type: Periodicity, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}
  - {type: GrfImpulse, tolerance: 0.03}
  - {type: Speed, min_m_per_s: 3.05}
# Stops at a relative change of the objective below 1e-4 between iterations,
# or after 12,000 simulations (about 62 gradients).
optimizer: {type: nlopt, algorithm: LD_SLSQP, ftol_rel: 1e-4, fd_step: 1e-6, constraint_tolerance: 1e-3}
budget: {evaluations: 12000}
seed: 21
checkpoint: {every_seconds: 60}
