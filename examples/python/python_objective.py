#!/usr/bin/env python3
"""An objective written in Python: the experiment python_objective.yaml adds
`{type: Python, file: knee_objective.py, function: stance_knee_flexion}` to
MinAct and the periodicity penalty, and stride.optimize runs it through the
same C++ job as `stride optimize` (on all cores; the term takes the GIL only
for its call).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/python_objective.py [OUT_DIR] [--budget N]
"""
import argparse
import pathlib

import stride

HERE = pathlib.Path(__file__).resolve().parent


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out", nargs="?", default="out/python_objective")
    ap.add_argument("--budget", type=int, default=300, help="evaluations")
    ap.add_argument("--threads", type=int, default=0)
    a = ap.parse_args()
    run = stride.optimize(HERE / "python_objective.yaml", a.out, threads=a.threads, budget=a.budget, quiet=False)
    h = run.history
    print(f"{int(h['evaluations'][-1])} evaluations; best cost {h['best_cost'][0]:.4g} -> {h['best_cost'][-1]:.4g}; "
          f"the Python term {h['knee'][0]:.4g} -> {h['knee'][-1]:.4g}")
    sim = stride.simulate(run.best)
    print(f"best: {sim.status}, {sim.summary['speed_m_per_s']:.2f} m/s, "
          f"peak stance knee flexion {sim.summary['knee_flexion_stance_max_deg']:.1f} deg")


if __name__ == "__main__":
    main()
