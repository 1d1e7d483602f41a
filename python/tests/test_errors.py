"""Errors are pkm exceptions with the CLI's messages; hostile arguments raise, never crash."""
import math
import re
import subprocess
import sys

import numpy as np
import pytest

import pkm
from conftest import pose_flag, run_cli

W = [1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0]


def test_hierarchy():
    assert issubclass(pkm.Error, ValueError)
    assert issubclass(pkm.InvalidInput, pkm.Error) and issubclass(pkm.Unreachable, pkm.Error)
    assert not issubclass(pkm.InvalidInput, pkm.Unreachable)


def cli_message(*args):
    p = run_cli(*args, check=False)
    return p.returncode, p.stderr.strip()


def test_unknown_machine_carries_the_cli_message():
    with pytest.raises(pkm.InvalidInput) as e:
        pkm.Machine("no-such-machine")
    code, err = cli_message("stiffness", "--machine", "no-such-machine", "--pose", "z=1", "--wrench", "1,0,0,0,0,0")
    assert code == 2
    assert err == f"pkm: error: {e.value}"


def test_unreachable_carries_the_cli_message_and_status():
    m = pkm.Machine("3-prs")
    pose = {"z": 5000.0, "a": 0.0, "b": 0.0}
    with pytest.warns(UserWarning, match="outside the range"):
        with pytest.raises(pkm.Unreachable) as e:
            m.stiffness(pose, wrench=W)
    assert e.value.status == "limit"  # a slider beyond its travel before the legs part
    code, err = cli_message("stiffness", "--machine", "3-prs", "--pose", pose_flag(pose), "--wrench", "1,1,1,1000,1000,1000")
    assert code == 3
    assert err.splitlines()[-1] == f"pkm: error ({e.value.status}): {e.value}"


def test_strict_ranges():
    m = pkm.Machine("3-prs")
    lo, hi = m.ranges["a"]
    with pytest.raises(pkm.Unreachable) as e:
        m.stiffness({"z": m.home["z"], "a": hi + 1, "b": 0}, wrench=W, strict_ranges=True)
    assert e.value.status == "limit"


def test_pose_messages():
    m = pkm.Machine("3-prs")
    with pytest.raises(pkm.InvalidInput, match=r"'q' is not a task coordinate of .*; give z \(mm\), a \(deg\), b \(deg\)"):
        m.stiffness({"z": 790, "a": 0, "b": 0, "q": 1}, wrench=W)
    with pytest.raises(pkm.InvalidInput, match=r"missing b \(deg, home 0\)"):
        m.stiffness({"z": 790, "a": 0}, wrench=W)
    with pytest.raises(pkm.InvalidInput, match="the wrench is zero"):
        m.stiffness(m.home, wrench=[0] * 6)
    with pytest.raises(pkm.InvalidInput, match="outside the magnitudes"):
        m.stiffness(m.home, wrench=[1e300, 0, 0, 0, 0, 0])
    # a map without its pose names the coordinates off the grid, with their home values (as the
    # CLI's vsi-map without --pose)
    with pytest.raises(pkm.InvalidInput, match=r"off the grid of .*: z \(mm, home 789.898\)$"):
        m.vsi_map({"a": (-5, 5, 3), "b": (-5, 5, 3)}, wrench=W)


HOSTILE = [None, math.nan, math.inf, -math.inf, "790", b"790", True, [], [1, 2], object(), {1: 2}, {"z": None},
           {"z": "a", "a": 0, "b": 0}, {"z": math.nan, "a": 0, "b": 0}, {"z": [1, 2], "a": 0, "b": 0},
           np.array([[1.0, 2.0, 3.0]]), np.array([1.0, np.nan, 0.0]), [790, 0, "x"], 3, ...]


@pytest.mark.parametrize("bad", HOSTILE, ids=lambda b: type(b).__name__)
def test_hostile_poses_raise(bad):
    m = pkm.Machine("3-prs")
    for call in (lambda: m.stiffness(bad, wrench=W), lambda: m.solve(bad), lambda: m.mass_matrix(bad)):
        with pytest.raises(pkm.Error):
            call()


@pytest.mark.parametrize("bad", [None, math.nan, "1,1,1,0,0,0", [1, 2, 3], [1, 1, 1, 0, 0, math.nan], [None] * 6,
                                 np.ones((2, 6)), {"Fx": 1}, [True] * 6, object()], ids=lambda b: type(b).__name__)
def test_hostile_wrenches_raise(bad):
    m = pkm.Machine("3-prs")
    if bad is None:  # no wrench: the matrices only
        assert m.stiffness(m.home, wrench=bad).vsi is None
        with pytest.raises(pkm.InvalidInput):
            m.vsi_map({"a": (-5, 5, 3), "b": (-5, 5, 3)}, wrench=bad)
        return
    with pytest.raises(pkm.Error):
        m.stiffness(m.home, wrench=bad)
    with pytest.raises(pkm.Error):
        m.stiffness_batch([list(m.home.values())], wrench=bad)
    with pytest.raises(pkm.Error):
        m.vsi_map({"a": (-5, 5, 3), "b": (-5, 5, 3)}, wrench=bad)


@pytest.mark.parametrize("bad", [None, 3, "x", np.zeros((4, 2)), np.zeros((2, 3, 3)), np.zeros(3), [[1, 2, "x"]],
                                 np.array([[790, 0, np.nan]]), {"z": [1, 2], "a": [0], "b": [0, 0]}, {"z": [1]},
                                 {"q": [1], "z": [1], "a": [0], "b": [0]}, [[None, None, None]]],
                         ids=lambda b: type(b).__name__)
def test_hostile_batches_raise(bad):
    m = pkm.Machine("3-prs")
    with pytest.raises(pkm.Error):
        m.stiffness_batch(bad, wrench=W)


def test_empty_batch():
    m = pkm.Machine("3-prs")
    b = m.stiffness_batch(np.zeros((0, 3)), wrench=W)
    assert b["vsi"].shape == (0,) and b["compliance"].shape == (0, 6, 6)


@pytest.mark.parametrize("bad", [None, 3, [], {"a": (-5, 5, 3)}, {"a": (-5, 5, 3), "q": (0, 1, 2)},
                                 {"a": (5, -5, 3), "b": (-5, 5, 3)}, {"a": (-5, 5, 1), "b": (-5, 5, 3)},
                                 {"a": (-5, 5, 2.5), "b": (-5, 5, 3)}, {"a": (-5, math.nan, 3), "b": (-5, 5, 3)},
                                 {"a": "x", "b": (-5, 5, 3)}, {"a": (-5, 5), "b": (-5, 5, 3)},
                                 {"a": (-5, 5, 10**9), "b": (-5, 5, 10**9)},
                                 {"a": (-5, 5, 3), "b": (-5, 5, 3), "z": 3},  # a volume, but z also in pose
                                 {"z": 3, "a": 3, "b": 3, "x": 2}],
                         ids=lambda b: type(b).__name__)
def test_hostile_grids_raise(bad):
    m = pkm.Machine("3-prs")
    with pytest.raises(pkm.Error):
        m.vsi_map(bad, pose={"z": 790}, wrench=W)


@pytest.mark.parametrize("bad", [None, 3, b"3-prs", "", "x\0y", "/no/such/file.yaml", "format: pkm-machine/1\n",
                                 "a: [", "/"], ids=repr)
def test_hostile_sources_raise(bad):
    with pytest.raises(pkm.Error):
        pkm.Machine(bad)


@pytest.mark.parametrize("bad", [3, "x=1", {1: 2}, {"leg": None}, {"no_such_parameter": 1.0}, {"leg": math.nan}],
                         ids=repr)
def test_hostile_sets_raise(bad):
    with pytest.raises(pkm.Error):
        pkm.Machine("3-prs", set=bad)


def test_yaml_text_errors_name_the_text_not_a_temporary_file():
    text = pkm.builtin_text("3-prs").replace("format: pkm-machine/1", "format: pkm-machine/1\nbogus_key: 1", 1)
    with pytest.raises(pkm.InvalidInput) as e:
        pkm.Machine(text)
    assert "<yaml text>" in str(e.value) and "/tmp" not in str(e.value)


def test_no_crash_in_a_subprocess():
    """A burst of random garbage in a fresh interpreter: it must end with exit 0 (a crash would be a signal)."""
    code = r'''
import math, random, numpy as np, pkm, warnings
warnings.simplefilter("ignore")
random.seed(7)
m = pkm.Machine("stewart")
junk = [None, math.nan, -1e308, 1e308, "", "x", [], {}, [1] * 7, {"x": 1}, np.zeros((3, 3)), np.array(["a"]),
        object(), True, 10**400, -0.0]
calls = [m.stiffness, m.solve, m.mass_matrix, m.stiffness_batch, lambda a: m.vsi_map(a, wrench=[1] * 6),
         lambda a: m.stiffness(m.home, wrench=a), lambda a: m.inverse_dynamics(a), lambda a: pkm.Machine(a),
         lambda a: pkm.Machine("stewart", set=a)]
for i in range(600):
    f = random.choice(calls)
    a = random.choice(junk)
    if random.random() < 0.3:
        a = {n: random.choice(junk + [0.0, 5.0]) for n in m.task}
    try:
        f(a)
    except (pkm.Error, TypeError, OverflowError):
        pass
print("survived")
'''
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-2000:]
    assert "survived" in p.stdout
