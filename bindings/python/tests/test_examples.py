"""Runs every examples/*.py with the same PYTHONPATH, writing outputs under the test output directory."""
import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES_DIR = pathlib.Path(os.environ.get("ROBOSSIS_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[3])) / "examples"
EXAMPLES = sorted(p.name for p in EXAMPLES_DIR.glob("*.py"))


def test_examples_found():
    assert {"contact.py", "robossis_ik_fk.py", "sigma7.py", "session.py"} <= set(EXAMPLES)


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_runs(name, out_dir):
    target = out_dir / ("example_" + name[:-3])
    target.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, ROBOSSIS_EXAMPLE_OUTPUT_DIR=str(target), MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(EXAMPLES_DIR / name)], env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.strip(), "the example printed nothing"
    if name == "robossis_ik_fk.py":
        assert (target / "robossis_workspace.png").stat().st_size > 1000
    if name == "session.py":
        for f in ("session.csv", "session_trajectories.png", "session_error_force.png"):
            assert (target / f).stat().st_size > 1000, f
