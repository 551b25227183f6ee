"""The examples of examples/python/ run and print what they promise."""
import os
import subprocess
import sys

import pytest


def run(root, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, *map(str, args)], cwd=root, env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_simulate_default_gait(root, tmp_path):
    out = run(root, root / "examples/python/simulate_default_gait.py", tmp_path / "gait.png")
    assert out.startswith("status ok") and (tmp_path / "gait.png").stat().st_size > 10000


def test_sweep_of_a_muscle_parameter(root):
    out = run(root, root / "examples/python/sweep_muscle_parameter.py", "--values", "10,14").splitlines()
    rows = [line.split() for line in out[1:]]
    assert [r[0] for r in rows] == ["10", "14"] and all(r[1] == "ok" for r in rows)
    # Faster muscles, same drive: more speed and more metabolic cost per metre.
    assert float(rows[1][2]) > float(rows[0][2]) and float(rows[1][3]) > float(rows[0][3])


def test_python_objective(root, tmp_path):
    out = run(root, root / "examples/python/python_objective.py", tmp_path / "o", "--budget", "20", "--threads", "2")
    assert "the Python term" in out and (tmp_path / "o" / "best.yaml").exists()
