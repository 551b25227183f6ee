name: tiny
start: start.yaml
variables:
  excitations: {muscles: [VAS]}
  initial_speeds: {hip_r: [-300, 100]}
cost:
  - {type: MinAct, weight: 1}
  - {type: Per