"""Simulating from Python: the same step as `stride simulate` (summary to
1e-12), its tables as named numpy columns, a changed solution object, a
changed model, and a fall as a status."""
import math
import subprocess

import numpy as np
import pytest

import stride

# Keys that measure the machine, not the step.
TIMING = {"sim_wall_time_s"}


def flatten(d, prefix=""):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(flatten(v, f"{prefix}{k}."))
        else:
            out[prefix + k] = v
    return out


def test_the_same_summary_as_the_command(solution_file, stride_exe, tmp_path):
    subprocess.run([stride_exe, "simulate", str(solution_file), "-o", str(tmp_path)], check=True,
                   capture_output=True)
    cli = flatten(stride.load_yaml(tmp_path / "summary.yaml"))
    sim = stride.simulate(solution_file)
    py = flatten(sim.summary)
    assert sim.status == "ok" and cli["status"] == "ok"
    assert set(py) == set(cli)
    compared = 0
    for k, v in cli.items():
        if k in TIMING or any(k.startswith(t) for t in TIMING):
            continue
        if isinstance(v, float) and math.isnan(v):
            assert math.isnan(py[k]), k
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            assert py[k] == pytest.approx(v, rel=1e-12, abs=1e-12), k
            compared += 1
        else:
            assert py[k] == v, k
    assert compared > 50
    # The stride table is the file's, column for column.
    csv = stride.read_table(tmp_path / "stride.csv")
    assert sim.stride.names == csv.names
    np.testing.assert_allclose(sim.stride.data, csv.data, rtol=1e-12, atol=1e-12)


def test_tables_have_named_columns_consistent_with_the_summary(solution_file):
    sim = stride.simulate(solution_file)
    st = sim.states
    t = st["time"]
    assert len(sim.stride) == 101 and sim.stride.data.shape[1] == len(sim.stride.names)
    assert np.all(np.diff(t) > 0) and t[-1] == pytest.approx(sim.end_time, abs=1e-9)
    assert len(sim.outputs) == len(st)
    # The step's forward speed: the hip's (trunk origin's) x travel over the step.
    x = st["/jointset/ground_pelvis/pelvis_tx/value"]
    assert sim.summary["speed_m_per_s"] == pytest.approx((x[-1] - x[0]) / (t[-1] - t[0]), rel=0.05)


def test_a_solution_object_with_changed_nodes(solution_file):
    sol = stride.Solution.load(solution_file)
    base = stride.simulate(sol)
    assert base.summary == stride.simulate(solution_file).summary | {"sim_wall_time_s": base.summary["sim_wall_time_s"]}
    nodes = sol.nodes
    assert nodes.shape == (len(sol.groups), 20)
    # More soleus and gastrocnemius (the plantarflexors): more muscle energy.
    rows = [sol.groups.index(g) for g in ("SOL", "GAS")]
    nodes[rows] = np.minimum(1, nodes[rows] * 1.5)
    sol.nodes = nodes
    stronger = stride.simulate(sol)
    assert stronger.status == "ok"
    assert stronger.summary["muscles"]["SOL"]["energy_j"] > base.summary["muscles"]["SOL"]["energy_j"]
    with pytest.raises(ValueError):
        sol.nodes = nodes[:, :19]


def test_a_model_with_changes_is_the_one_simulated(solution_file, model_file):
    sol = stride.Solution.load(solution_file)
    light = stride.Model(model_file, changes=[{"path": "body.gravity", "value": 4.0}])
    a = stride.simulate(sol, model=light)
    b = stride.simulate(sol)
    # Weaker gravity: lighter impacts (peak vertical GRF in body weights of the model's own g is not
    # comparable, so compare the flight time: it grows when g falls).
    assert a.summary["flight_fraction"] > b.summary["flight_fraction"]


def test_a_fall_is_a_status(solution_file):
    # Without excitations the muscles cannot hold the runner up: the hip drops
    # below the fall limit before the step ends; a status, not an exception.
    sol = stride.Solution.load(solution_file)
    sol.excitations = {g: np.zeros(20) for g in sol.groups}
    sim = stride.simulate(sol)
    assert sim.status == "fell" and not sim.ok
    assert sim.end_time < sim._run.target_time
    assert "hip height below the fall limit" in sim.reason
    y = sim.states["/jointset/ground_pelvis/pelvis_ty/value"]
    assert y[-1] < y[0] - 0.2
    # An initial pose with the other foot below the ground is a status too.
    sol.initial_angles_deg = dict(sol.initial_angles_deg, trunk=40.0)
    assert stride.simulate(sol).status == "invalid_initial_state"


def test_written_files_read_back_as_a_run(solution_file, tmp_path):
    sim = stride.simulate(solution_file)
    sim.write(tmp_path)
    run = stride.read_run(tmp_path)
    # The files hold every number exactly (shortest round-trip text).
    for name in ("states", "outputs", "stride"):
        ours, read = getattr(sim, name), getattr(run, name)
        assert read.names == ours.names, name
        np.testing.assert_array_equal(read.data, ours.data)
    assert run.summary == sim.summary
    assert run.best is None and run.history is None
    with pytest.raises(FileNotFoundError):
        stride.read_run(tmp_path / "missing")
