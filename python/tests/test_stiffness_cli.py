"""pkm.Machine.stiffness equals `pkm stiffness --json` to the last digit on every gallery machine."""
import math

import numpy as np
import pytest

import pkm
from conftest import MACHINES, cli_json, pose_flag

W = [1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0]
GALLERY = sorted(p.stem for p in MACHINES.glob("*.yaml"))


def test_builtin_names_are_the_gallery():
    assert pkm.builtin_names() == GALLERY
    assert len(GALLERY) >= 8


def a_pose(m):
    """Home moved a quarter of the way toward the top of each range: not a symmetric pose."""
    p = dict(m.home)
    for name, (lo, hi) in m.ranges.items():
        p[name] = p[name] + 0.25 * (hi - p[name]) if hi > p[name] else p[name]
    return p


def same(py_value, json_value):
    """Exactly equal, element by element (arrays as nested lists)."""
    a = np.asarray(py_value, dtype=float)
    b = np.asarray(json_value, dtype=float)
    assert a.shape == b.shape
    assert np.array_equal(a, b), f"largest difference {np.max(np.abs(a - b))}"


def compare(r, j):
    same(r.compliance, j["compliance"])
    same(r.stiffness, j["stiffness"])
    same(r.deformation, j["deformation"])
    same(r.point_mm, j["point_mm"])
    same(r.wrench_at_o, j["wrench_at_o"])
    assert r.vsi == j["vsi"]
    assert r.pose == j["pose"]
    assert r.actuators == {a["name"]: a["value"] for a in j["actuators"]}
    assert [l["name"] for l in r.limbs] == [l["name"] for l in j["limbs"]]
    for a, b in zip(r.limbs, j["limbs"]):
        assert a["wrenches"] == b["wrenches"]
        same(a["magnitudes"], b["magnitudes"])
    same(r.stiffness_eigenvalues["translational_N_per_mm"], j["stiffness_eigenvalues"]["translational_N_per_mm"])
    same(r.stiffness_eigenvalues["rotational_Nmm_per_rad"], j["stiffness_eigenvalues"]["rotational_Nmm_per_rad"])
    assert r.status == j["status"]
    assert r.eigenvalue_span_decades == j["eigenvalue_span_decades"]
    assert r.soft_direction == j["soft_direction"]
    assert r.machine == j["machine"]


@pytest.mark.parametrize("name", GALLERY)
def test_stiffness_equals_cli_json(name):
    m = pkm.Machine(name)
    pose = a_pose(m)
    r = m.stiffness(pose, wrench=W)
    j = cli_json("stiffness", "--machine", name, "--pose", pose_flag(pose), "--wrench", ",".join(map(repr, W)), "--json")
    compare(r, j)
    # the same through the file's path and through its YAML text
    f = pkm.Machine(str(MACHINES / f"{name}.yaml")).stiffness(pose, wrench=W)
    compare(f, j)
    t = pkm.Machine(pkm.builtin_text(name)).stiffness(pose, wrench=W)
    compare(t, j)
    # items and to_dict carry the same keys as the JSON (but its origin and units blocks)
    assert set(r.keys()) - {"status_reason"} <= set(j) | {"status"}
    assert r["vsi"] == r.vsi and r.to_dict()["vsi"] == r.vsi


def test_set_equals_cli_set():
    m = pkm.Machine("3-prs")
    p = next(iter(m.parameters))
    v = m.parameters[p] * 1.1
    mm = pkm.Machine("3-prs", set={p: v})
    assert mm.parameters[p] == v
    pose = a_pose(mm)
    j = cli_json("stiffness", "--machine", "3-prs", "--set", f"{p}={v!r}", "--pose", pose_flag(pose), "--wrench",
                 ",".join(map(repr, W)), "--json")
    compare(mm.stiffness(pose, wrench=W), j)
    assert mm.stiffness(pose, wrench=W).vsi != m.stiffness(pose, wrench=W).vsi


def test_without_wrench_gives_matrices_only():
    m = pkm.Machine("stewart")
    pose = a_pose(m)
    r = m.stiffness(pose)
    assert r.vsi is None and r.deformation is None and r.wrench_at_o is None
    same(r.compliance, m.stiffness(pose, wrench=W).compliance)
    # K C = I to round-off: a check of the two arrays' layout (row-major, not transposed)
    K, C = r.stiffness, r.compliance
    assert np.max(np.abs(K @ C - np.eye(6))) < 1e-6
    assert r.compliance.flags["C_CONTIGUOUS"]


def test_sequence_pose_is_the_dict_pose():
    m = pkm.Machine("tricept")
    pose = a_pose(m)
    assert m.stiffness([pose[n] for n in m.task], wrench=W).vsi == m.stiffness(pose, wrench=W).vsi


def test_machine_attributes():
    m = pkm.Machine("3-prs")
    assert m.name and m.task == ["z", "a", "b"]
    assert m.units == {"z": "mm", "a": "deg", "b": "deg"}
    assert set(m.ranges) <= set(m.task) and all(lo < hi for lo, hi in m.ranges.values())
    assert set(m.home) == set(m.task)
    assert len(m.actuators) == 3
    mob = m.mobility()
    assert mob["ok"] and mob["mobility"] == 3 and mob["constraint_rank"] == 3
    s = m.solve(a_pose(m))
    assert set(s["pose"]) >= {"x", "y", "z"} and len(s["pose"]) >= 6
    assert list(s["actuators"]) == m.actuators
    assert set(s["joints"]) == set(m.limbs)
    r = m.stiffness(a_pose(m), wrench=W)
    assert s["actuators"] == r.actuators and s["pose"] == r.pose
    assert math.isfinite(r.vsi) and r.vsi > 0
