# Study 3 (virtual aging), young: MinAct running on the default model, the
# same problem as study 1's MinAct run (../study1/minact.yaml): from study 1's
# tracking solution (its tracking + MinAct variant, then per-muscle pattern
# gains: results/tracking_lowact), nothing tracked, Miller's 191 decision
# variables, with the periodicity, passive-moment and impulse
# penalties and a speed floor. Its result may be study 1's: ../study1/results/minact/ is copied
# to results/young/ rather than optimized twice (README.md, "Runs"). Budget: at
# most 1 hour on 2 cores.
name: young
model: ../../models/runner2d.yaml
start: ../study1/results/tracking_lowact/best.yaml
reference: ../../data/reference/running_3.5ms_4subjects_mean_sd.csv   # for the report only
variables:
  excitations: true
  initial_speeds: {trunk: 60, hip_r: 60, knee_r: 150, ankle_r: 150, hip_l: 100, knee_l: 200, ankle_l: 150}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.60, 0.85]
cost:
  - {type: MinAct, weight: 1, scale: initial}
  # Fixed scale 1 (eps in deg^2 and (deg/s)^2 beyond the tolerances), not
  # 'initial': a scale taken from a nearly periodic start makes the last
  # 0.1 deg^2 outweigh the criterion.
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
  # Speed floor 3.05 m/s, as study 1 (../study1/minact.yaml): without it
  # MinAct slows to 2.92 m/s, under the 3.0 m/s of study 1's running bars.
  - {type: SpeedRange, weight: 1, scale: 0.001, min_m_per_s: 3.05}
# sigma0 0.01, not 0.03: from a periodic, steady start, samples at 0.03 break
# periodicity and balance (first batch's best penalty ~100x the criterion), and
# the runs from stage 4 spent their first 15 min restoring them.
optimizer: {type: cmaes, sigma0: 0.01}
budget: {evaluations: 1000000, wall_seconds: 3500}
seed: 21
checkpoint: {every_seconds: 60}
