"""Simulation results and run directories as Python objects."""
import functools
import os

from . import _core
from .table import Table


def _table(raw):
    return Table(*raw)


class Simulation:
    """One simulated step: ``status`` ('ok', 'fell', ...), ``summary`` (dict of
    summary.yaml), and the tables of ``stride simulate``: ``states``
    (states.sto), ``outputs`` (outputs.sto) and ``stride`` (the 101-point
    stride table of stride.csv). Tables are made when first read."""

    def __init__(self, run):
        self._run = run

    status = property(lambda self: self._run.status)
    reason = property(lambda self: self._run.reason)
    ok = property(lambda self: self._run.status == "ok")
    end_time = property(lambda self: self._run.end_time)
    solution = property(lambda self: self._run.solution)

    @functools.cached_property
    def summary(self):
        return self._run.summary()

    @functools.cached_property
    def states(self):
        return _table(self._run.states())

    @functools.cached_property
    def outputs(self):
        return _table(self._run.outputs())

    @functools.cached_property
    def stride(self):
        return _table(self._run.stride())

    def summary_yaml(self):
        return self._run.summary_yaml()

    def write(self, directory):
        """Write states.sto, outputs.sto, stride.csv and summary.yaml (as ``stride simulate -o``)."""
        self._run.write(os.fspath(directory))

    def __repr__(self):
        s = self.summary
        return f"<stride.Simulation {self.status}: speed {s.get('speed_m_per_s', float('nan')):.3f} m/s>" \
            if "speed_m_per_s" in s else f"<stride.Simulation {self.status}>"


class Run:
    """A run directory of ``stride optimize`` or ``stride simulate``.

    ``best`` (best.yaml as a Solution), ``best_dict`` (as data), ``summary``
    (summary.yaml), ``stride`` (stride.csv), ``states`` / ``outputs`` (.sto),
    ``history`` (history.csv); each is read when first used and is None when
    the file is absent. ``variants`` lists the sub-runs of a sweep.
    """

    def __init__(self, directory):
        self.dir = os.fspath(directory)
        if not os.path.isdir(self.dir):
            raise FileNotFoundError(f"no run directory '{self.dir}'")

    def path(self, name):
        return os.path.join(self.dir, name)

    def _if(self, name, read):
        p = self.path(name)
        return read(p) if os.path.exists(p) else None

    @functools.cached_property
    def best(self):
        return self._if("best.yaml", _core.Solution.load)

    @functools.cached_property
    def best_dict(self):
        return self._if("best.yaml", _core.load_yaml)

    @functools.cached_property
    def summary(self):
        return self._if("summary.yaml", _core.load_yaml)

    @functools.cached_property
    def stride(self):
        return self._if("stride.csv", lambda p: _table(_core.read_table(p)))

    @functools.cached_property
    def states(self):
        return self._if("states.sto", lambda p: _table(_core.read_table(p)))

    @functools.cached_property
    def outputs(self):
        return self._if("outputs.sto", lambda p: _table(_core.read_table(p)))

    @functools.cached_property
    def history(self):
        return self._if("history.csv", lambda p: _table(_core.read_table(p)))

    @property
    def variants(self):
        return sorted(d for d in os.listdir(self.dir)
                      if os.path.isdir(self.path(d)) and os.path.exists(os.path.join(self.path(d), "best.yaml")))

    def variant(self, name):
        return Run(self.path(name))

    def __repr__(self):
        return f"<stride.Run {self.dir}>"


def read_run(directory):
    """The files of a run directory (best.yaml, summary.yaml, stride.csv, .sto, history.csv)."""
    return Run(directory)
