"""A cost term in Python (examples/python/python_objective.yaml): the mean
square of the right knee's flexion beyond 40 degrees during the step, from
the step's coordinate array (rad; the knee's Simbody angle is negative in
flexion)."""
import numpy as np


def stance_knee_flexion(step):
    knee = -step.q[:, step.coordinate_names.index("knee_r")]
    excess = np.maximum(0.0, np.degrees(knee) - 40.0)
    return float(np.mean(excess ** 2))
