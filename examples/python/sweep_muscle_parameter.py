#!/usr/bin/env python3
"""A sweep of one muscle parameter: every muscle's maximum shortening
velocity vmax (Lo/s), the default gait's controls re-simulated on each model,
with a table of speed and cost of transport.

The controls stay those optimized for vmax = 12, so this shows how the same
neural drive runs on a changed muscle (study 2 re-optimizes for each value).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_muscle_parameter.py [--values 8,10,12,14,16]
"""
import argparse
import pathlib

import stride

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOLUTION = ROOT / "studies/study1/results/tracking_lowact/best.yaml"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--parameter", default="vmax", help="a muscle_defaults key, e.g. vmax, ecc_plateau, a_rel_base")
    ap.add_argument("--values", default="8,10,12,14,16")
    a = ap.parse_args()
    solution = stride.Solution.load(SOLUTION)
    base = stride.Model(solution.model_path)
    print(f"{a.parameter:>10}  {'status':>8}  {'speed m/s':>9}  {'CoT J/(m kg)':>12}  {'stride Hz':>9}")
    for v in (float(x) for x in a.values.split(",")):
        model = base.changed([{"muscles": "all", "set": {a.parameter: v}}])
        sim = stride.simulate(solution, model=model)
        s = sim.summary
        speed, cot, f = (s.get(k, float("nan")) for k in ("speed_m_per_s", "cot_j_per_m_kg", "stride_frequency_hz"))
        print(f"{v:>10g}  {sim.status:>8}  {speed:>9.3f}  {cot:>12.3f}  {f:>9.3f}")


if __name__ == "__main__":
    main()
