# The quickstart (the README's first command): a MinAct optimization of running
# from the shipped tracking solution (study1/results/tracking_lowact/best.yaml:
# tracking + MinAct with the co-activation lowered, periodic and steady), with the periodicity, passive-moment
# and impulse penalties and Miller's 191 decision variables (study 1's
# minact.yaml). Budget: 8 minutes of wall time on 2 cores (about 30,000
# evaluations with the ros2 integrator on an idle machine).
# Study 1's minact.yaml also has a 3.05 m/s speed floor (SpeedRange); the
# quickstart has none: in 8 minutes it stays near its start's 3.06 m/s (its
# committed run: 3.06 m/s, docs/quickstart), and MinAct slows only over the
# hour (2.92 m/s without the floor, study1/results/speed_free/minact).
name: quickstart-minact
start: study1/results/tracking_lowact/best.yaml
reference: ../data/reference/running_3.5ms_4subjects_mean_sd.csv
variables:
  excitations: true
  initial_speeds: {trunk: 30, hip_r: 30, knee_r: 60, ankle_r: 60, hip_l: 50, knee_l: 80, ankle_l: 60}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
  stride_duration: [0.64, 0.80]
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
  # imbalance of 5 % costs as much as the start's criterion; up to 3 % is free
  # (a band, not an equality: study1/mincot.yaml).
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
optimizer: {type: cmaes, sigma0: 0.01}
budget: {evaluations: 100000, wall_seconds: 480}
seed: 11
checkpoint: {every_seconds: 30}
