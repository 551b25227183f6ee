# Study 1's MinAct problem (minact.yaml: the same model, start, variables and cost
# terms) by direct collocation with IPOPT (docs/collocation.md): the
# criterion and PassiveMoments are the objective; Periodicity, GrfImpulse
# and SpeedRange become constraints with their tolerances, plus the CoM's
# vertical-velocity periodicity (0.05 m/s). The penalties' weights and
# scales are not used by collocation; the polish reads them.
name: collocation_minact
start: results/tracking_lowact/best.yaml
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
  # imbalance of 5 % costs as much as the start's criterion. Tolerance 0.03:
  # up to a 3 % imbalance is free (under 0.01 m/s of speed change per step).
  # Held at exactly 0 (the runs in results/from_tracking_minact), the penalty is
  # an equality that confines CMA-ES to a surface: its step size fell from 0.01
  # to 0.0007 and the criterion by 1-7 % in an hour. With the band, the same
  # MinCoT problem fell 9 % in its first 10 min on a third of the machine.
  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}
  # Speed floor, 3.05 m/s (SpeedRange: (3.05 - v)^2 below it, 0 above). With
  # the start's forward velocity fixed, MinAct and MinStress are cheaper
  # slower: without the floor they ended at 2.92 and 3.02 m/s, under or at the
  # 3.0 m/s the study's running is judged by (results/speed_free/). A floor,
  # not a target, so the criterion still picks the speed above it. Scale 0.001:
  # a 0.03 m/s shortfall costs as much as the start's criterion.
  - {type: SpeedRange, weight: 1, scale: 0.001, min_m_per_s: 3.05}
optimizer:
  type: collocation
  mesh_intervals: 50
  # The forward replay drifts from the mesh trajectory at the step's end
  # (stiff MTP and contact modes): without margins it replayed at 2.3 deg /
  # 18.6 deg/s against the 2 / 15 tolerances. With these margins it replays
  # at 1.7 deg / 15.9 deg/s, inside Miller's 3 / 20; a velocity margin of 8
  # made the toes drift more (20.8 deg/s). docs/collocation.md, "Study 1".
  margins: {angle_deg: 0.5, velocity_deg_per_s: 5, speed_m_per_s: 0.005}
budget: {evaluations: 1000000, wall_seconds: 1200}
seed: 21
