"""pkm.fe_check equals `pkm fe-check --json` (CalculiX; skipped when ccx is missing)."""
import json
import os
import shutil

import numpy as np
import pytest

import pkm
from conftest import pose_flag, run_cli

pytestmark = pytest.mark.skipif(shutil.which(os.environ.get("PKM_CCX", "ccx")) is None, reason="ccx not installed")


def test_fe_check_equals_cli(tmp_path):
    m = pkm.Machine("tricept")
    pose = {"x": 20.0, "y": -10.0, "z": 1050.0}
    W = [10.0, 20.0, -30.0, 1000.0, -500.0, 2000.0]
    r = pkm.fe_check(m, pose, W, model="beam", workdir=tmp_path / "py")
    j = json.loads(run_cli("fe-check", "--machine", "tricept", "--pose", pose_flag(pose), "--wrench",
                           ",".join(map(repr, W)), "--model", "beam", "--out", tmp_path / "cli", "--json").stdout)
    for side in ("fe", "analytic", "relative_error"):
        for k in ("compliance", "deformation"):
            assert np.array_equal(r[side][k], np.asarray(j[side][k])), (side, k)
    assert r["agrees"] == j["agrees"] is True
    assert r["worst_entry"]["name"] == j["worst_entry"]["name"]
    assert np.array_equal(r["analytic"]["compliance"], m.stiffness(pose, wrench=W).compliance)
    # the deck stayed in workdir; None: a temporary folder, removed
    assert any(p.suffix == ".inp" for p in (tmp_path / "py").iterdir())
    r2 = pkm.fe_check(m, pose, W)
    assert r2["workdir"] is None and np.array_equal(r2["fe"]["compliance"], r["fe"]["compliance"])


def test_fe_check_errors():
    m = pkm.Machine("tricept")
    with pytest.raises(pkm.InvalidInput):
        pkm.fe_check(m, {"x": 0, "y": 0, "z": 1050}, [1, 0, 0, 0, 0, 0], model="brick")
    with pytest.raises(pkm.Error):
        pkm.fe_check(None, {"x": 0, "y": 0, "z": 1050}, [1, 0, 0, 0, 0, 0])
