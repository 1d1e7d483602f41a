"""inverse_dynamics equals `pkm inverse-dynamics` (CSV) to the last digit; mass_matrix."""
import csv

import numpy as np
import pytest

import pkm
from conftest import run_cli


def states_of(m, n=200):
    """A smooth trajectory over the middle of the ranges (mm, deg; per s, per s^2), with a tool force."""
    t = np.linspace(0.0, 1.0, n)
    cols = {"t": t}
    for i, name in enumerate(m.task):
        lo, hi = m.ranges.get(name, (m.home[name] - 1, m.home[name] + 1))
        c, a, w = 0.5 * (lo + hi), 0.2 * (hi - lo), 2 * np.pi * (1 + 0.5 * i)
        cols[name] = c + a * np.sin(w * t)
        cols[name + "_vel"] = a * w * np.cos(w * t)
        cols[name + "_acc"] = -a * w * w * np.sin(w * t)
    cols["Fx"] = 50 * np.cos(3 * t)
    cols["Fz"] = -120 + 0 * t
    return cols


def write_csv(path, cols):
    names = list(cols)
    with open(path, "w", newline="") as f:
        f.write(",".join(names) + "\n")
        for r in range(len(cols["t"])):
            f.write(",".join(repr(float(cols[k][r])) for k in names) + "\n")


@pytest.mark.parametrize("name", ["3-prs", "3ptt-2r"])
def test_inverse_dynamics_equals_cli_csv(name, tmp_path):
    m = pkm.Machine(name)
    s = states_of(m)
    write_csv(tmp_path / "states.csv", s)
    run_cli("inverse-dynamics", "--machine", name, "--states", tmp_path / "states.csv", "--out", tmp_path / "e.csv")
    with open(tmp_path / "e.csv") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    r = m.inverse_dynamics(s)
    assert list(r) == header
    for j, col in enumerate(header):
        assert np.array_equal(r[col], body[:, j]), col
    # a pandas-like object (anything indexable by column name) gives the same
    class Frame:
        def __init__(self, d):
            self.d = d

        def __getitem__(self, k):
            return self.d[k]

        def __contains__(self, k):
            return k in self.d

    r2 = m.inverse_dynamics(Frame(s))
    assert all(np.array_equal(r[k], r2[k]) for k in r)


def test_mass_matrix():
    m = pkm.Machine("3-prs")
    M = m.mass_matrix(m.home)
    assert M.shape == (3, 3)
    assert np.array_equal(M, M.T) or np.max(np.abs(M - M.T)) <= 1e-12 * np.max(np.abs(M))
    assert np.all(np.linalg.eigvalsh(0.5 * (M + M.T)) > 0)


def test_dynamics_errors():
    m = pkm.Machine("3-prs")
    s = states_of(m, 10)
    bad = dict(s)
    del bad["z_acc"]
    with pytest.raises(pkm.InvalidInput, match="missing column z_acc"):
        m.inverse_dynamics(bad)
    bad = dict(s)
    bad["t"] = s["t"][::-1].copy()
    with pytest.raises(pkm.InvalidInput, match="does not increase"):
        m.inverse_dynamics(bad)
    bad = dict(s)
    bad["a"] = s["a"].copy()
    bad["a"][3] = np.nan
    with pytest.raises(pkm.InvalidInput, match="not a finite number"):
        m.inverse_dynamics(bad)
    bad = dict(s)
    bad["b"] = s["b"][:5]
    with pytest.raises(pkm.InvalidInput, match="but t has"):
        m.inverse_dynamics(bad)
    for junk in (None, 3, "t,z", [1, 2, 3]):
        with pytest.raises(pkm.Error):
            m.inverse_dynamics(junk)
