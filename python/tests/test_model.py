"""Loading a model: its bodies, coordinates and muscles as Python objects,
their parameters as dicts, and model changes that rebuild it."""
import pytest

import stride


def test_bodies_coordinates_muscles_match_the_file(model_file):
    m = stride.Model(model_file)
    tree = m.tree
    assert m.name == tree["name"] == "runner2d"
    # 9 segments (the trunk and four per side) whose masses sum to the body
    # mass of the file (to its rounding of the segment masses).
    assert len(m.bodies) == 9
    assert m.mass == tree["body"]["mass"]
    assert sum(b.mass for b in m.bodies) == pytest.approx(m.mass, rel=1e-3)
    thigh = next(b for b in m.bodies if b.name == "thigh_r")
    assert thigh.parameters["mass"] == thigh.mass == tree["segments"]["thigh"]["mass"]
    assert thigh.com == pytest.approx(tree["segments"]["thigh"]["com"])
    # 3 planar dof + 4 pins per side, the knee's user sign negative.
    names = [c.name for c in m.coordinates]
    assert len(names) == 11 and "knee_r" in names
    assert next(c for c in m.coordinates if c.name == "knee_r").user_sign == -1
    # 9 groups x 2 sides; Fo = PCSA sigma and the mass rho PCSA Lo, from the file's values.
    assert len(m.muscles) == 18 and m.groups == [e["name"] for e in tree["muscles"]]
    vas = m.muscle("VAS_r")
    p = vas.parameters
    assert p["pcsa"] == 108.8 and p["vmax"] == tree["muscle_defaults"]["vmax"]
    assert vas.pcsa == pytest.approx(p["pcsa"] * 1e-4, rel=1e-12)
    assert vas.max_isometric_force == pytest.approx(p["pcsa"] * p["specific_tension"], rel=1e-12)
    assert vas.mass == pytest.approx(p["density"] * vas.pcsa * vas.optimal_fiber_length, rel=1e-12)
    assert "model check" not in m.summary() and "VAS_r" in m.summary()


def test_changing_a_parameter_rebuilds_the_model(model_file):
    m = stride.Model(model_file)
    fo = m.muscle("VAS_r").max_isometric_force
    m.set_muscle_parameter("VAS", "pcsa", 2 * 108.8)
    # Fo = PCSA sigma: twice the area, twice the force; the other muscles unchanged.
    assert m.muscle("VAS_r").max_isometric_force == pytest.approx(2 * fo, rel=1e-12)
    assert m.muscle("VAS_l").max_isometric_force == pytest.approx(2 * fo, rel=1e-12)
    assert m.muscle("SOL_r").max_isometric_force == stride.Model(model_file).muscle("SOL_r").max_isometric_force
    m.set("body.gravity", 9.0)
    assert m.weight == pytest.approx(m.mass * 9.0, rel=1e-12)


def test_model_changes_as_in_an_experiment(model_file):
    base = stride.Model(model_file)
    aged = base.changed([{"muscles": "all", "scale": {"pcsa": 0.7}}])
    for a, b in zip(aged.muscles, base.muscles):
        assert a.max_isometric_force == pytest.approx(0.7 * b.max_isometric_force, rel=1e-12)
    assert base.muscle("VAS_r").max_isometric_force == pytest.approx(108.8 * 40, rel=1e-12)  # unchanged
    same = stride.Model(model_file, changes={"muscles": ["GAS"], "set": {"vmax": 10}})
    assert same.muscle("GAS_r").parameters["vmax"] == 10 and same.muscle("VAS_r").parameters["vmax"] == 12


def test_a_bad_change_names_the_key_and_leaves_the_model_as_it_was(model_file):
    m = stride.Model(model_file)
    with pytest.raises(stride.InputError) as e:
        m.set("segments.thigh.mass", -3)
    assert e.value.key == "segments.thigh.mass" and e.value.file == str(model_file)
    assert "must be positive" in str(e.value)
    assert m.muscle("VAS_r").max_isometric_force == pytest.approx(108.8 * 40, rel=1e-12)
    with pytest.raises(stride.InputError, match="has no 'segments.femur.mass'"):
        m.set("segments.femur.mass", 3)
