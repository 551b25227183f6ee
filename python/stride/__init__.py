"""stride from Python: models, simulations, stepping, optimization and results.

Built from the same C++ libraries as the `stride` command (docs/python.md)::

    import stride
    sim = stride.simulate("studies/study1/results/tracking_lowact/best.yaml")
    sim.status, sim.summary["speed_m_per_s"], sim.stride["knee_flexion_r"]
"""
import os

from . import _core
from ._core import (FileWriteError, InputError, Model, Solution, Stepper, StepView,  # noqa: F401
                    load_yaml)
from .results import Run, Simulation, read_run  # noqa: F401
from .table import Table

__all__ = ["Model", "Solution", "Stepper", "StepView", "Simulation", "Run", "Table", "InputError",
           "FileWriteError", "simulate", "optimize", "read_run", "read_table", "load_yaml"]


def simulate(solution, model=None, reference=None, emg=None, full_stride=None, integrator=None,
             accuracy=None, max_step=None):
    """Simulate one step of a solution (a file path or a Solution) -> Simulation.

    ``model``: a Model to use instead of the solution's model file (e.g. with
    model changes). The options are those of ``stride simulate``. A fall is
    ``status == 'fell'``, not an exception; bad input raises InputError.
    """
    if not isinstance(solution, Solution):
        solution = os.fspath(solution)
    return Simulation(_core.simulate(solution, model, reference, emg, full_stride, integrator, accuracy, max_step))


def optimize(experiment, out_dir, threads=0, budget=None, seconds=None, resume=False, quiet=True,
             variants=()):
    """Run an experiment file as ``stride optimize EXPERIMENT -o OUT_DIR`` does -> Run.

    The same job and files (best.yaml, history.csv, checkpoint, summary.yaml,
    ...). ``threads`` 0: all cores; ``budget`` evaluations and ``seconds``
    override the experiment's. Python is free while it runs (the GIL is
    released); a ``{type: Python, ...}`` cost term takes it for its calls.
    """
    _core.optimize(os.fspath(experiment), os.fspath(out_dir), threads, -1 if budget is None else int(budget),
                   -1.0 if seconds is None else float(seconds), resume, quiet, list(variants))
    return Run(out_dir)


def read_table(path):
    """A CSV or OpenSim .sto/.mot file as a Table."""
    return Table(*_core.read_table(os.fspath(path)))


StepView.stride = property(lambda self: Table(*self._stride), doc="the 101-point stride table (Table)")
