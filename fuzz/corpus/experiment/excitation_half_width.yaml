name: tiny
start: start.yaml
variables:
  excitations: {bounds: 0.1, muscles: [VAS]}  # a half-width around each node's start
  initial_speeds: {hip_r: [-300, 100]}
cost:
  - {type: MinAct, weight: 1}
  - {type: Periodicity, weight: 0.1, scale: initial}
optimizer: {type: cmaes, sigma0: 0.05, population: 4}
budget: {evaluations: 8}
seed: 3
checkpoint: {every_evaluations: 4}
