"""stride_plots: the figures and tables of the studies from stride's result folders.

Modules, one job each:
  errors      InputError (bad input, named by file and line or key)
  readers     YAML (PyYAML), CSV and .sto tables, a result folder (Run), the reference
              CSV, summary lookups, README table blocks
  kinematics  the model's planar skeleton and the poses of the stick figures
  style       matplotlib (Agg), colours, the shared look, saving PNG/PDF
  angles_grf, muscles, bars, sticks
              one figure kind each
  cli         the command line shared by the study scripts, and the study figure set

studies/plot_study.py is the command; the study scripts import it (or this package).
"""
