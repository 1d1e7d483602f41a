"""stiffness_batch equals single calls; vsi_map equals `pkm vsi-map --format npy`."""
import numpy as np
import pytest

import pkm
from conftest import MACHINES, pose_flag, run_cli

W = [1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0]


def random_poses(m, n, seed, spill=0.0):
    """n poses drawn over the file's ranges (widened by `spill` of each span: some unreachable)."""
    rng = np.random.default_rng(seed)
    cols = []
    for name in m.task:
        lo, hi = m.ranges.get(name, (m.home[name] - 1, m.home[name] + 1))
        w = spill * (hi - lo)
        cols.append(rng.uniform(lo - w, hi + w, n))
    return np.column_stack(cols)


@pytest.mark.parametrize("name", ["3-prs", "stewart", "2upr-pru", "3-rrr"])
def test_batch_equals_single_calls(name):
    m = pkm.Machine(name)
    P = random_poses(m, 40, seed=1, spill=0.3)
    with pytest.warns(UserWarning):  # some rows are outside the ranges
        b = m.stiffness_batch(P, wrench=W)
    assert b["compliance"].shape == (40, 6, 6) and b["deformation"].shape == (40, 6)
    assert b["vsi"].shape == (40,) and b["status"].dtype == np.uint8
    n_ok = 0
    for i, row in enumerate(P):
        try:
            with _quiet():
                r = m.stiffness(list(row), wrench=W)
        except pkm.Unreachable as e:
            assert pkm.STATUS[int(b["status"][i])] == e.status, (i, e)
            assert np.isnan(b["vsi"][i]) and np.isnan(b["compliance"][i]).all()
            continue
        assert pkm.STATUS[int(b["status"][i])] == r.status
        assert np.array_equal(b["compliance"][i], r.compliance)
        assert np.array_equal(b["stiffness"][i], r.stiffness)
        assert np.array_equal(b["deformation"][i], r.deformation)
        assert b["vsi"][i] == r.vsi
        assert list(b["actuators"][i]) == list(r.actuators.values())
        n_ok += 1
    assert n_ok >= 10  # most poses reachable: the comparison is not empty


class _quiet:
    def __enter__(self):
        import warnings
        self.c = warnings.catch_warnings()
        self.c.__enter__()
        warnings.simplefilter("ignore")

    def __exit__(self, *a):
        self.c.__exit__(*a)


def test_batch_dict_and_warm_start():
    m = pkm.Machine("3-prs")
    P = random_poses(m, 64, seed=2)
    a = m.stiffness_batch(P, wrench=W)
    d = m.stiffness_batch({n: P[:, i] for i, n in enumerate(m.task)}, wrench=W)
    for k in a:
        assert np.array_equal(a[k], d[k], equal_nan=True), k
    # warm-started along the rows: the same poses to the closure tolerance (measured 1e-13 relative)
    w = m.stiffness_batch(P, wrench=W, warm_start=True)
    assert np.array_equal(w["status"], a["status"])
    ok = a["status"] == 0
    assert np.max(np.abs(w["vsi"][ok] - a["vsi"][ok]) / a["vsi"][ok]) < 1e-8
    # without a wrench: the matrices only
    nw = m.stiffness_batch(P)
    assert np.isnan(nw["vsi"]).all() and np.array_equal(nw["compliance"], a["compliance"])


@pytest.mark.parametrize(
    "name, grid, pose",
    [
        ("3-prs", {"a": (-30, 30, 13), "b": (-30, 30, 11)}, {"z": 790}),
        ("2upr-pru", {"beta": (-40, 40, 9), "gamma": (-40, 40, 12)}, {"z": 400}),  # the dedicated kernel
        ("tricept", {"x": 9, "y": None}, {"z": 1050.0}),  # over the file's ranges
        ("3-prs", {"z": (760, 820, 3), "a": (-20, 20, 5), "b": (-20, 20, 4)}, None),  # a volume
        ("2upr-pru", {"z": (380, 420, 2), "beta": (-30, 30, 5), "gamma": (-30, 30, 7)}, None),  # kernel, volume
    ],
)
def test_vsi_map_equals_cli_npy(name, grid, pose, tmp_path):
    m = pkm.Machine(name)
    r = m.vsi_map(grid, pose=pose, wrench=W)
    args = ["vsi-map", "--machine", name, "--wrench", ",".join(map(repr, W)), "--out", tmp_path / "map", "--format",
            "npy", "--no-figures"]
    for k, v in grid.items():
        if v is None:
            args += ["--grid", k]
        elif isinstance(v, int):
            args += ["--grid", f"{k}={v}"]
        else:
            args += ["--grid", f"{k}={v[0]!r}:{v[1]!r}:{v[2]}"]
    if pose:
        args += ["--pose", pose_flag(pose)]
    run_cli(*args)
    vsi = np.load(tmp_path / "map" / "vsi.npy")
    status = np.load(tmp_path / "map" / "status.npy")
    names = list(grid)
    assert r["axes"] == tuple(names)
    assert r["vsi"].shape == vsi.shape == r["status"].shape == tuple(len(r[n]) for n in names)
    assert np.array_equal(r["vsi"], vsi, equal_nan=True)
    assert np.array_equal(r["status"], status)
    for n in names:
        assert np.array_equal(r[n], np.load(tmp_path / "map" / f"{n}.npy"))
    assert np.isfinite(r["vsi"]).sum() > 0
