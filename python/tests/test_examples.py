"""Every script in examples/ runs from a foreign folder and writes its figure there."""
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = sorted((ROOT / "examples").glob("*.py"))
FIGURE = {"stiffness_map.py": "stiffness_map.png", "prs_dimension_sweep.py": "prs_dimension_sweep.png",
          "machining_dynamics.py": "machining_dynamics.png"}


def test_there_are_examples():
    assert len(EXAMPLES) >= 3
    assert {p.name for p in EXAMPLES} >= set(FIGURE)


@pytest.mark.parametrize("script", EXAMPLES, ids=lambda p: p.name)
def test_example_runs(script, tmp_path):
    env = dict(os.environ)
    # as a new user would: no PYTHONPATH (the script finds build/python from its own location)
    # unless the build tree is elsewhere (CTest sets it)
    p = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    fig = tmp_path / FIGURE.get(script.name, script.stem + ".png")
    assert fig.exists() and fig.stat().st_size > 10000, sorted(os.listdir(tmp_path))
