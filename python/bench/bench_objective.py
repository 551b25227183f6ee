"""The Python cost term of bench_python.py: a knee-loading measure computed
with NumPy from the step's arrays (the vasti's tendon force over the step,
per body weight), timed inside the function."""
import time

import numpy as np

stats = {"calls": 0, "seconds": 0.0}


def knee_loading(step):
    t0 = time.perf_counter()
    names = step.muscle_names
    f = step.tendon_force
    vas = f[:, [names.index("VAS_r"), names.index("VAS_l")]]
    value = float(np.trapz(vas.sum(axis=1) ** 2, step.time)) / (9.81 * step.body_mass) ** 2
    stats["calls"] += 1
    stats["seconds"] += time.perf_counter() - t0
    return value
