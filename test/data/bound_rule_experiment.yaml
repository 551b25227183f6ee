# Test fixture (test/test_removal.cpp): the bound rule of optimize_job.h on a
# tiny problem. MaxSpeed with the initial forward speed a decision variable
# whose start (3.5 m/s, run_solution.yaml) sits at 98 % of its range, so the
# optimum lies above 98 % of the upper bound and the rule widens the bound
# (+-1 SD more per repeat) and optimizes again from the optimum.
name: bound_rule
start: run_solution.yaml
variables:
  excitations: {muscles: [VAS]}
  trunk_velocity: {x: [3.0, 3.51]}
cost:
  - {type: MaxSpeed, weight: 1}
optimizer: {type: cmaes, sigma0: 0.05, population: 4}
budget: {evaluations: 8}
seed: 3
bound_rule: {variable: trunk_velocity.x, threshold: 0.98, sd: 0.2, widen_sd: 1, max_repeats: 1}
