# Test fixture (python/tests/test_optimize.py): the tiny experiment of
# test/data/tiny_experiment.yaml with a Python cost term.
name: tiny-python
start: ../../../test/data/run_solution.yaml
variables:
  excitations: {muscles: [VAS]}
cost:
  - {type: MinAct, weight: 1}
  - {type: Python, file: objective.py, function: mean_vas_activation, weight: 0.5, name: vas}
optimizer: {type: cmaes, sigma0: 0.05, population: 4}
budget: {evaluations: 9}
seed: 3
checkpoint: {every_evaluations: 5}
