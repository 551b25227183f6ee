# Test fixture (test/test_optimize_job.cpp): a tiny real optimization on the
# runner model, 20 decision variables (the VAS excitation nodes), MinAct with
# the periodicity penalty, CMA-ES with a population of 4: a first batch of 5
# (the samples and the start), then 4 per generation.
name: tiny
start: run_solution.yaml
variables:
  excitations: {muscles: [VAS]}
cost:
  - {type: MinAct, weight: 1}
  - {type: Periodicity, weight: 0.1, scale: initial}
optimizer: {type: cmaes, sigma0: 0.05, population: 4}
budget: {evaluations: 9}
seed: 3
checkpoint: {every_evaluations: 5}
