"""Stepping a model from Python with a feedback controller."""
import numpy as np
import pytest

import stride


def test_open_loop_steps_follow_the_simulated_step(solution_file):
    sol = stride.Solution.load(solution_file)
    whole = stride.simulate(sol)
    T2 = sol.stride_duration / 2
    # One call over the whole step: the very integration of simulate().
    one = stride.Stepper(sol)
    assert one.step(T2) == "ok"
    final = whole.states.data[-1]
    names = whole.states.names
    q_end = np.array([final[names.index(f"/jointset/{n}/value")] for n in one.coordinate_names]) \
        if f"/jointset/{one.coordinate_names[0]}/value" in names else final[1:1 + len(one.q)]
    np.testing.assert_allclose(one.q, q_end, rtol=0, atol=1e-12)
    # In 35 steps of 10 ms: the integrator restarts at each, so close, not equal.
    many = stride.Stepper(sol)
    for _ in range(35):
        assert many.step(T2 / 35) == "ok"
    assert many.time == pytest.approx(T2, abs=1e-12)
    np.testing.assert_allclose(many.q, q_end, atol=0.01)


def test_held_excitations_reach_the_muscles_side_by_side(solution_file):
    s = stride.Stepper(solution_file)
    assert s.excitation_names[:2] == [s.excitation_names[0][:-2] + "_r", s.excitation_names[0][:-2] + "_l"]
    s.set_excitations({"VAS_r": 1.0, "VAS_l": 0.0})
    out = s.outputs()
    assert out["VAS_r.excitation"] == 1.0 and out["VAS_l.excitation"] == 0.0
    a0 = out["VAS_r.activation"]
    s.step(0.02)
    out = s.outputs()
    # First-order activation dynamics: full excitation raises the activation,
    # none lowers it, each toward its excitation without passing it.
    assert a0 < out["VAS_r.activation"] <= 1.0
    assert out["VAS_l.activation"] < s.state["VAS_l.activation"] + 1e-15
    s.set_excitations(None)  # back to the solution's pattern
    assert s.outputs()["VAS_r.excitation"] < 1.0


def test_a_knee_extensor_reflex_controller(solution_file):
    """A proportional-derivative stretch reflex drives the right vasti in
    place of their pattern: excitation grows with knee flexion beyond 10 deg
    and with its rate. The vasti extend the knee, so in the first 150 ms of
    stance a higher gain must excite them more and let the knee flex less."""
    sol = stride.Solution.load(solution_file)

    def run(gain):
        s = stride.Stepper(sol)
        knee = s.coordinate_names.index("knee_r")
        peak, excite = 0.0, []
        while s.time < 0.15 and s.status == "ok":
            flexion = -np.degrees(s.q[knee])  # Simbody's knee angle is negative in flexion
            rate = -np.degrees(s.u[knee])
            s.set_excitations({"VAS_r": float(np.clip(gain * ((flexion - 10) / 40 + 0.002 * rate), 0, 1))})
            s.step(0.005)
            excite.append(s.outputs()["VAS_r.excitation"])
            peak = max(peak, -np.degrees(s.q[knee]))
        assert s.status == "ok"
        return peak, np.mean(excite)

    runs = [run(g) for g in (0, 1, 4)]
    peaks, excitations = zip(*runs)
    assert excitations[0] == 0 and excitations[0] < excitations[1] < excitations[2]
    assert peaks[0] > peaks[1] > peaks[2]


def test_a_fall_ends_the_stepping(solution_file):
    s = stride.Stepper(solution_file)
    s.set_excitations(np.zeros(len(s.excitation_names)))
    status = "ok"
    for _ in range(400):
        status = s.step(0.01)
        if status != "ok":
            break
    assert status == "fell" and s.status == "fell" and "fall limit" in s.reason
    t = s.time
    assert s.step(0.01) == "fell" and s.time == t  # it stays where it stopped
