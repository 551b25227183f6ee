# Study 3 (virtual aging), strengthened older: the older problem (aged model,
# MinAct with the periodicity, passive-moment and target-speed penalties) from
# the older solution, with the hamstrings, soleus and gastrocnemius given back
# their young PCSA and specific tension (so their young Fo and muscle mass);
# every other aging change stays (their FT and vmax too).
name: strengthened
model: ../../models/runner2d.yaml
model_changes:
  - {transform: aging, file: ../../models/transforms.yaml}
  - {muscles: [HAM, SOL, GAS], restore: [pcsa, specific_tension], from: ../../models/runner2d.yaml}
start: results/older/best.yaml
# The three restored muscles are 1/0.7 times as strong as in the older run:
# their excitation nodes start at 0.7 times the older solution's, so they
# start near the forces that made its step. Simulated on this model, the
# older result is 516 deg^2 (eps_theta) and 318,699 (deg/s)^2 (eps_omega)
# from periodic with its excitations unchanged, 31 and 2,644 at 0.7 (a 5-min
# probe's periodic older solution: 625 unchanged, 269 at 0.85, 27 at 0.7).
start_excitation_scale: {HAM: 0.7, SOL: 0.7, GAS: 0.7}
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
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}  # as older.yaml
  - {type: PassiveMoments, weight: 0.01, scale: initial}
  # Steady running: braking and propelling impulses of the horizontal GRF equal
  # (eps_grf). Without it the first runs decelerated or accelerated within the
  # step (impulse ratios 5-8; results/first_formulation). Scale 0.05: an
  # imbalance of 5 % costs as much as the start's criterion. Tolerance 0.03,
  # as study 1 (../study1/mincot.yaml): a band, not an equality.
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
  - {type: TargetSpeed, weight: 1, scale: 1.0e-4, from_summary: ../study1/results/minact/summary.yaml}
# sigma0 0.01, as older.yaml: a continuation from a nearly periodic start.
optimizer: {type: cmaes, sigma0: 0.01}
# 30 min: the start is close to periodic (the bar is 1 hour).
budget: {evaluations: 1000000, wall_seconds: 1800}
seed: 41
checkpoint: {every_seconds: 60}
