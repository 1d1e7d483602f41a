"""Shared fixtures: the CLI next to the module (PKM_BIN, set by CTest) and its JSON output."""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MACHINES = ROOT / "machines"


def pkm_bin():
    b = os.environ.get("PKM_BIN") or str(ROOT / "build" / "bin" / "pkm")
    if not pathlib.Path(b).exists():
        pytest.skip(f"the CLI {b} is not built")
    return b


def run_cli(*args, check=True):
    """Runs the CLI; returns the CompletedProcess (text)."""
    p = subprocess.run([pkm_bin(), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"pkm {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}")
    return p


def cli_json(*args):
    return json.loads(run_cli(*args).stdout)


def pose_flag(pose):
    # repr: the shortest digits that read back as the same double, so the CLI sees the same value
    return ",".join(f"{k}={v!r}" for k, v in pose.items())


@pytest.fixture
def cli():
    return run_cli
