"""Shared paths of the Python tests (run by ctest with PYTHONPATH=build/python)."""
import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def solution_file():
    return ROOT / "test" / "data" / "run_solution.yaml"


@pytest.fixture
def model_file():
    return ROOT / "models" / "runner2d.yaml"


@pytest.fixture
def stride_exe():
    exe = os.environ.get("STRIDE_EXE") or shutil.which("stride")
    assert exe, "set STRIDE_EXE to the stride command (ctest does)"
    return exe
