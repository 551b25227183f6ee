#!/usr/bin/env python3
"""Benchmarks of the Python module, as ratios measured in one process.

(a) simulation: a whole step through Python (stride.simulate with its tables
    and summary read) against the same C++ work as `stride simulate` without
    its file writes (stride._core._bench_cpp_simulate), interleaved, median
    of --repeat rounds. Bar (issue 29): within 5 %.
(b) optimization: evaluations per second of an optimization of --seconds
    (60 s for the bar) on --threads 2, with one Python cost term against the
    same experiment without it. The Python term has weight 0, so both runs
    visit the same candidates and the difference is the term's cost alone
    (the GIL taken once per evaluation, the arrays it reads, its NumPy work).
    Bar: >= 0.80.

Run it on a quiet machine; on a shared one the numbers are upper bounds of
the overhead at best. Usage:
  PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py [--seconds 60] [--repeat 10] [--json]
"""
import argparse
import json
import os
import pathlib
import statistics
import sys
import tempfile
import time

import numpy as np

import stride

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOLUTION = ROOT / "studies" / "study1" / "results" / "tracking_lowact" / "best.yaml"
OBJECTIVE = pathlib.Path(__file__).resolve().parent / "bench_objective.py"


def bench_simulation(repeat):
    """Rounds alternate which path goes first; the median and the minimum of
    each path are reported (on a loaded machine the minimum is the steadier
    estimate of the work itself)."""
    stride.simulate(SOLUTION)  # warm up (page cache, first-touch allocations)
    py, cpp = [], []

    def python_path():
        t0 = time.perf_counter()
        sim = stride.simulate(SOLUTION)
        sim.states, sim.outputs, sim.stride, sim.summary
        py.append(time.perf_counter() - t0)

    def cpp_path():
        cpp.extend(stride._core._bench_cpp_simulate(str(SOLUTION), 1))

    for r in range(repeat):
        for f in ((python_path, cpp_path) if r % 2 == 0 else (cpp_path, python_path)):
            f()
    return {"python_s": statistics.median(py), "cpp_s": statistics.median(cpp),
            "ratio_python_over_cpp": statistics.median(py) / statistics.median(cpp),
            "python_min_s": min(py), "cpp_min_s": min(cpp), "ratio_of_minima": min(py) / min(cpp),
            "repeat": repeat}


def experiment_text(with_python):
    cost = [
        "  - {type: MinAct, weight: 1, scale: initial}",
        "  - {type: Periodicity, weight: 2, scale: 1, angle_tolerance_deg: 2, velocity_tolerance_deg_per_s: 15}",
        "  - {type: PassiveMoments, weight: 0.01, scale: initial}",
        "  - {type: GrfImpulse, weight: 1, scale: 0.05, tolerance: 0.03}",
    ]
    if with_python:
        cost.append(f"  - {{type: Python, file: {OBJECTIVE}, function: knee_loading, weight: 0, name: python}}")
    return "\n".join([
        "name: bench-python",
        f"start: {SOLUTION}",
        "variables:",
        "  excitations: true",
        "  initial_speeds: {trunk: 30, hip_r: 30, knee_r: 60, ankle_r: 60, hip_l: 50, knee_l: 80, ankle_l: 60}",
        "  stride_duration: [0.64, 0.80]",
        "cost:", *cost,
        "optimizer: {type: cmaes, sigma0: 0.01}",
        "budget: {evaluations: 100000000}",
        "seed: 11",
        "checkpoint: {every_seconds: 1000}",
        ""])


def bench_optimization(seconds, threads, rounds):
    out = {"seconds": seconds, "threads": threads, "rounds": []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(rounds):
            rates = {}
            for with_python in (False, True):
                name = f"{'python' if with_python else 'plain'}_{r}"
                exp = pathlib.Path(tmp) / f"{name}.yaml"
                exp.write_text(experiment_text(with_python))
                load0 = os.getloadavg()[0]
                run = stride.optimize(exp, pathlib.Path(tmp) / name, threads=threads, seconds=seconds)
                s = run.summary["optimization"]
                rates[name] = {"evaluations": s["evaluations"], "wall_s": s["wall_time_s"],
                               "eval_per_s": s["evaluations"] / s["wall_time_s"],
                               "load_before": load0, "load_after": os.getloadavg()[0]}
            plain, py = rates[f"plain_{r}"], rates[f"python_{r}"]
            out["rounds"].append({"plain": plain, "python": py, "ratio": py["eval_per_s"] / plain["eval_per_s"]})
    out["ratio"] = statistics.median(x["ratio"] for x in out["rounds"])
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=60.0, help="length of each optimization (60 for the bar)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=10, help="simulation rounds")
    ap.add_argument("--rounds", type=int, default=1, help="optimization pairs (median ratio)")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    result = {"load_at_start": os.getloadavg()[0], "simulation": bench_simulation(a.repeat),
              "optimization": bench_optimization(a.seconds, a.threads, a.rounds)}
    if a.json:
        print(json.dumps(result, indent=2))
        return
    s, o = result["simulation"], result["optimization"]
    print(f"simulation, whole step: Python {1000 * s['python_s']:.1f} ms, C++ {1000 * s['cpp_s']:.1f} ms, "
          f"ratio {s['ratio_python_over_cpp']:.3f} (medians of {s['repeat']}); minima "
          f"{1000 * s['python_min_s']:.1f} and {1000 * s['cpp_min_s']:.1f} ms, ratio {s['ratio_of_minima']:.3f} "
          f"(bar <= 1.05)")
    for i, r in enumerate(o["rounds"]):
        print(f"optimization {o['seconds']:g} s on {o['threads']} threads, round {i}: "
              f"{r['plain']['eval_per_s']:.1f} eval/s without the Python term, "
              f"{r['python']['eval_per_s']:.1f} with it (load {r['plain']['load_before']:.1f}-"
              f"{r['python']['load_after']:.1f}): ratio {r['ratio']:.3f}")
    print(f"optimization ratio (median): {o['ratio']:.3f} (bar >= 0.80)")
    print(f"Python term: {bench_objective_summary()}")


def bench_objective_summary():
    # The job loads the objective file as its own module; its counters live there.
    for m in list(sys.modules.values()):
        if getattr(m, "__file__", None) == str(OBJECTIVE) and hasattr(m, "stats"):
            n, t = m.stats["calls"], m.stats["seconds"]
            return f"{n} calls, {1e3 * t / max(n, 1):.3f} ms per call inside the function"
    return "no calls recorded"


if __name__ == "__main__":
    main()
