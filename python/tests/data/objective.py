"""Python cost terms of the test experiments (python/tests/test_optimize.py)."""
import numpy as np

calls = []


def mean_vas_activation(step):
    """Mean activation of the right vasti over the step's samples."""
    calls.append(step.status)
    a = step.activation[:, step.muscle_names.index("VAS_r")]
    return float(np.mean(a))


def stride_vas_activation(step):
    """The same over the 101-point stride table (its column of VAS activation)."""
    t = step.stride
    col = next(n for n in t.names if "VAS" in n and "act" in n)
    return float(np.mean(t[col]))


def broken(step):
    raise ValueError("this objective is broken on purpose")
