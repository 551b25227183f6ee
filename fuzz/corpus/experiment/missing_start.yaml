name: tiny
start: nowhere.yaml
variables:
  excitations: {muscles: [VAS]}
  initial_speeds: {hip_r: [-300, 100]}
cost:
  - {type: MinAct, weight: 1}
  - {type: Periodicity, weight: 0.1, scale: initial}
optimizer: {type: cmaes, sigma0: 0.05, population: 4}
budget: {evaluations: 8}
seed: 3
checkpoint: {every_evaluations: 4}
