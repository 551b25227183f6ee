# Study 1, the start of the performance-based runs: the tracking + MinAct
# solution at the reference's speed. Tracking alone does not see speed: every
# stage went to the lower bound of the initial forward speed (3.2 m/s) and ran
# at 3.0-3.06 m/s, while the reference runs at 3.5 m/s; from there MinAct,
# which is cheaper slower, fell below the 3.0 m/s bar (2.92 m/s,
# results/from_tracking_lowact/minact). So the reference's speed is tracked as
# well: eps_speed = (v - 3.5)^2 (TargetSpeed, fixed scale 0.1: a 0.3 m/s error
# costs as much as the start's tracking term), and the initial forward speed
# is bounded to 3.45-4.0 m/s (the start's 3.2 is clamped to 3.45). A first try
# with scale 0.01 and the bound 3.2-4.0 stalled in 8 min at 3.18 m/s with an
# impulse imbalance of 0.32: raising the mean speed within one step is
# cheapest by accelerating, which eps_grf forbids, so the speed term must be
# weaker than eps_grf and the faster start must come from the bound. From
# results/tracking_lowact, the same terms and penalties, the 180 excitation
# nodes free again (a faster step needs new patterns, not just new levels);
# the stride duration stays at the reference's 0.72 s. Budget: 25 min on 2 cores.
name: tracking-speed
start: results/tracking_lowact/best.yaml
reference: ../../data/reference/running_3.5ms_4subjects_mean_sd.csv
variables:
  excitations: true
  initial_angles: {trunk: 10}
  initial_speeds: {trunk: 60, hip_r: 60, knee_r: 150, ankle_r: 150, hip_l: 100, knee_l: 200, ankle_l: 150}
  trunk_velocity: {x: [3.45, 4.0], y: [-0.8, 0.0]}
  arm_swing: {amplitude_bw: [0, 0.25], phase: [0, 6.2832]}
  mtp_stiffness: [0, 300]
cost:
  - {type: Tracking, weight: 1, scale: initial}
  - {type: MinAct, weight: 1, scale: initial}
  - {type: TargetSpeed, weight: 1, scale: 0.1, target_m_per_s: 3.5}
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}
  - {type: PassiveMoments, weight: 0.01, scale: initial}
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
optimizer: {type: cmaes, sigma0: 0.01}
budget: {evaluations: 400000, wall_seconds: 1500}
seed: 9
checkpoint: {every_seconds: 60}
