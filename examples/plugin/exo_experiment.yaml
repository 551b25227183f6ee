# A small optimization with the plugin's objective: the soleus and
# gastrocnemius excitations of the default running solution, on the model with
# the ankle exoskeleton, minimizing the right ankle's peak dorsiflexion with
# the periodicity penalty. Copied next to the plugin by CMakeLists.txt.
name: exo_peak_dorsiflexion
plugins: [libstride_exo_plugin.so]   # PeakDorsiflexion (the model loads it too)
start: exo_running.yaml
variables:
  excitations: {muscles: [SOL, GAS]}
cost:
  - {type: PeakDorsiflexion, side: r, weight: 1, scale: 1}
  - {type: Periodicity, weight: 0.1, scale: initial}
optimizer: {type: cmaes, sigma0: 0.02, population: 4}
budget: {evaluations: 40}
seed: 1
