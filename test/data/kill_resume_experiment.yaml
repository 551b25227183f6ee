# Test fixture (test/test_kill_resume.cpp): an optimization with cheap
# evaluations and many checkpoints, to be killed at random moments. Zero
# excitation and a trunk tilted and rotating forward: every candidate falls
# within some 50 ms of simulated time, and its cost ranks by how late it fell
# (failure cost), so CMA-ES still has a landscape to follow.
name: kill_resume
start: run_solution.yaml
start_excitations: 0
variables:
  initial_angles: {trunk: [-44, -30]}
  initial_speeds: {trunk: [-500, -300]}
  excitations: {muscles: [VAS]}
cost:
  - {type: MinAct, weight: 1}
failure: {cost: 1000, per_missing_fraction: 500}
optimizer: {type: cmaes, sigma0: 0.3, population: 4}
budget: {evaluations: 48}
seed: 7
checkpoint: {every_evaluations: 4}
