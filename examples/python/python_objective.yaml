# An experiment with a cost term written in Python (examples/python/python_objective.py):
# the default gait's excitations and initial speeds optimized for MinAct and
# periodicity, plus knee_objective.py's stance-knee term. Run it from Python
# (stride.optimize); the `stride` command does not load Python terms.
name: python-objective
start: ../../studies/study1/results/tracking_lowact/best.yaml
variables:
  excitations: true
  initial_speeds: {trunk: 30, hip_r: 30, knee_r: 60, ankle_r: 60, hip_l: 50, knee_l: 80, ankle_l: 60}
cost:
  - {type: MinAct, weight: 1, scale: initial}
  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}
  - {type: Python, file: knee_objective.py, function: stance_knee_flexion, weight: 1, scale: initial, name: knee}
optimizer: {type: cmaes, sigma0: 0.01}
budget: {evaluations: 300}
seed: 5
checkpoint: {every_seconds: 30}
