"""Bad input raises stride.InputError naming the file, the line and the key,
with the same text as the command's error."""
import subprocess

import pytest

import stride


def bad_solution(tmp_path, solution_file):
    text = solution_file.read_text().replace("stride_duration: 0.7", "stride_duration: -0.7")
    text = text.replace("model: ../../models/runner2d.yaml", f"model: {solution_file.parents[2]}/models/runner2d.yaml")
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    line = 1 + text.splitlines().index("stride_duration: -0.7")
    return p, line


def test_a_bad_solution_file_names_file_line_and_key(tmp_path, solution_file, stride_exe):
    path, line = bad_solution(tmp_path, solution_file)
    with pytest.raises(stride.InputError) as e:
        stride.simulate(path)
    err = e.value
    assert isinstance(err, ValueError)
    assert (err.file, err.line, err.key) == (str(path), line, "stride_duration")
    assert str(err).startswith(f"{path}:{line}: ") and "stride_duration" in str(err)
    cli = subprocess.run([stride_exe, "simulate", str(path), "-o", str(tmp_path / "out")], capture_output=True,
                         text=True)
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"error: {err}"
    with pytest.raises(stride.InputError):
        stride.Solution.load(path)
    with pytest.raises(stride.InputError):
        stride.Stepper(path)


def test_bad_excitations_and_options(solution_file):
    sol = stride.Solution.load(solution_file)
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        sol.excitations = {g: [2.0] * 20 for g in sol.groups}
    with pytest.raises(stride.InputError, match="integrator"):
        stride.simulate(sol, integrator="euler_forward")
    with pytest.raises(stride.InputError, match="accuracy"):
        stride.simulate(sol, accuracy=-1)
    # The command line's bound: Simbody asserts accuracy < 1 (it would end the interpreter).
    with pytest.raises(stride.InputError, match="accuracy"):
        stride.simulate(sol, integrator="rk_merson", accuracy=1.0)
    with pytest.raises(stride.InputError, match="max_step"):
        stride.simulate(sol, max_step=1.0)


def test_a_missing_file(tmp_path):
    with pytest.raises(stride.InputError) as e:
        stride.simulate(tmp_path / "none.yaml")
    assert e.value.file == str(tmp_path / "none.yaml")
