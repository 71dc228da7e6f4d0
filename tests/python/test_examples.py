"""Each example under examples/python/ runs (with short durations) and says what it shows."""

import os
import subprocess
import sys

import pytest

from conftest import BUILD_DIR, SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run_example(name, *args, timeout=300):
    env = {**os.environ, "PYTHONPATH": str(BUILD_DIR / "python"), "MPLBACKEND": "Agg"}
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *args], capture_output=True,
                          text=True, env=env, timeout=timeout)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_tour(tmp_path):
    out = run_example("tour.py", "--plot", str(tmp_path / "tour.png"))
    assert "casc-lugre" in out and "stable" in out
    if (tmp_path / "tour.png").exists():
        assert (tmp_path / "tour.png").stat().st_size > 1000


def test_python_controller():
    out = run_example("python_controller.py", "--duration", "2")
    gap = float(out.rsplit("=", 1)[1].split()[0])
    assert gap <= 1e-9


def test_sweep_on_dask():
    pytest.importorskip("distributed")
    out = run_example("sweep_dask.py", "--duration", "1")
    assert "2 workers" in out and "rows equal the local engine's: True" in out


def test_gym_pi_policy():
    pytest.importorskip("gymnasium")
    out = run_example("gym_pi_policy.py")
    assert "return of the PI policy" in out
