# Test fixture (test/test_sweep.cpp, test/test_mpi.cpp): tiny_experiment.yaml
# as a sweep of two variants, each a real optimization of the VAS excitation
# nodes with CMA-ES, population 2 (so an MPI job of 4 ranks runs both at once).
name: tiny_sweep
start: run_solution.yaml
model_changes:
  - {muscles: all, set: {vmax: 10}}
variables:
  excitations: {muscles: [VAS]}
cost:
  - {type: MinAct, weight: 1}
  - {type: Periodicity, weight: 0.1, scale: initial}
optimizer: {type: cmaes, sigma0: 0.05, population: 2}
budget: {evaluations: 5}
seed: 3
checkpoint: {every_evaluations: 2}
sweep:
  - {parameter: vmax, scale: [1.4]}
  - name: weak_vas
    model_changes:
      - {muscles: [VAS], scale: {specific_tension: 0.5}}
