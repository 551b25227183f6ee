"""Optimizing an experiment file from Python, with a cost term written in
Python: the job of `stride optimize`, its files, the term's value in the
history, and the same result on one thread and on two."""
import pathlib
import subprocess

import numpy as np
import pytest

import stride

DATA = pathlib.Path(__file__).parent / "data"


def experiment(tmp_path, **replace):
    text = (DATA / "python_experiment.yaml").read_text()
    text = text.replace("start: ../../../test/data/run_solution.yaml",
                        f"start: {DATA.parents[2] / 'test/data/run_solution.yaml'}")
    text = text.replace("file: objective.py", f"file: {DATA / 'objective.py'}")
    for a, b in replace.items():
        text = text.replace(a, b)
    p = tmp_path / "experiment.yaml"
    p.write_text(text)
    return p


def test_a_python_objective_in_a_short_optimization(tmp_path):
    # (The workers call the term while this thread waits in optimize: were the
    # GIL not released there, the first call would never return.)
    run = stride.optimize(experiment(tmp_path), tmp_path / "two", threads=2)
    assert set(["best.yaml", "history.csv", "summary.yaml", "stride.csv"]) <= {p.name for p in (tmp_path / "two").iterdir()}
    h = run.history
    assert "vas" in h and "min_act" in h
    # The term's part of the best: weight 0.5 x the mean VAS_r activation of
    # the best step, as Python computes it from the simulation of best.yaml.
    sim = stride.simulate(run.best)
    act = sim.states["/forceset/VAS_r/activation"] if "/forceset/VAS_r/activation" in sim.states else None
    assert act is not None
    # The term sees the optimizer's samples (linear between integrator steps);
    # states.sto realizes each row at its Hermite-interpolated state
    # (docs/simulation.md, "Outputs and states"): equal to that path's error.
    assert h["vas"][-1] == pytest.approx(0.5 * np.mean(act), rel=1e-4)
    assert h["best_cost"][-1] == pytest.approx(h["vas"][-1] + h["min_act"][-1], rel=1e-12)
    assert run.summary["optimization"]["experiment"] == str(tmp_path / "experiment.yaml")
    # Same seed, same result on one thread.
    one = stride.optimize(experiment(tmp_path), tmp_path / "one", threads=1)
    assert (tmp_path / "one" / "best.yaml").read_text() == (tmp_path / "two" / "best.yaml").read_text()
    np.testing.assert_array_equal(one.history["best_cost"], h["best_cost"])


def test_the_stride_table_in_a_python_objective(tmp_path):
    run = stride.optimize(experiment(tmp_path, mean_vas_activation="stride_vas_activation"), tmp_path / "o",
                          threads=2)
    sim = stride.simulate(run.best)
    col = next(n for n in sim.stride.names if "VAS" in n and "act" in n)
    assert run.history["vas"][-1] == pytest.approx(0.5 * np.mean(sim.stride[col]), rel=1e-12)


def test_a_python_objective_that_raises_stops_the_job_with_its_message(tmp_path):
    with pytest.raises(RuntimeError, match="broken on purpose"):
        stride.optimize(experiment(tmp_path, mean_vas_activation="broken"), tmp_path / "o", threads=2)


def test_a_missing_function_is_an_input_error(tmp_path):
    p = experiment(tmp_path, mean_vas_activation="no_such_function")
    with pytest.raises(stride.InputError) as e:
        stride.optimize(p, tmp_path / "o")
    assert e.value.file == str(p) and e.value.key.endswith("function")
    assert e.value.line == 1 + p.read_text().splitlines().index(
        next(l for l in p.read_text().splitlines() if "no_such_function" in l))


def test_the_command_line_says_python_terms_need_the_module(tmp_path, stride_exe):
    p = experiment(tmp_path)
    r = subprocess.run([stride_exe, "optimize", str(p), "-o", str(tmp_path / "cli")], capture_output=True, text=True)
    assert r.returncode == 2 and "Python" in r.stderr


def test_the_same_files_as_the_command(tmp_path, root, stride_exe):
    """stride.optimize is the job of `stride optimize`: same seed, same best.yaml and history."""
    exp = root / "test" / "data" / "tiny_experiment.yaml"
    subprocess.run([stride_exe, "optimize", str(exp), "-o", str(tmp_path / "cli"), "--threads", "2", "--quiet"],
                   check=True, capture_output=True)
    run = stride.optimize(exp, tmp_path / "py", threads=2)
    assert (tmp_path / "py" / "best.yaml").read_text() == (tmp_path / "cli" / "best.yaml").read_text()
    cli = stride.read_run(tmp_path / "cli")
    assert run.history.names == cli.history.names
    cols = [n for n in cli.history.names if n != "wall_time_s"]
    np.testing.assert_array_equal(run.history[cols].data, cli.history[cols].data)


def test_a_term_from_an_importable_module(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(DATA))
    import objective
    before = len(objective.calls)
    p = experiment(tmp_path)
    p.write_text(p.read_text().replace(f"file: {DATA / 'objective.py'}", "module: objective"))
    run = stride.optimize(p, tmp_path / "o", threads=2)
    # Called in this process, once for each completed step of the 9 evaluations
    # (and once more at the start when a term scales by its initial value, and
    # once for the convergence report's start cost in summary.yaml).
    ok = len(objective.calls) - before
    assert 9 <= ok <= 11 and set(objective.calls[before:]) == {"ok"}
    assert "vas" in run.history
