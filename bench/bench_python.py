#!/usr/bin/env python3
"""Speed of pkm from Python against the same work in C++, in one run (ratios within the run).

1. one Machine.stiffness() call against the same library calls timed in C++ (pkm._pkm._time_stiffness:
   loop closure from home, limbs, stiffness at o, status), per call: the overhead of Python;
2. Machine.stiffness_batch() on all cores against its OpenMP loop called from C++ alone
   (pkm._pkm._time_batch: inputs already in a C++ vector, outputs into C++ vectors);
3. Machine.vsi_map() of the 2-UPR-PRU (built-in: the dedicated kernel; its format-1 file: the generic
   path) against the vectorised NumPy implementation bench/numpy_vsi_map.py (compute only, no CSV).

usage: PYTHONPATH=build/python python3 bench/bench_python.py [--quick]
"""
import importlib.util
import os
import pathlib
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
try:
    import pkm
except ImportError:
    sys.path.insert(0, str(ROOT / "build" / "python"))
    import pkm
from pkm import _pkm

QUICK = "--quick" in sys.argv
W = [1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0]


def best(f, repeat):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t.append(time.perf_counter() - t0)
    return min(t)


print(f"pkm {pkm.__version__}, {os.cpu_count()} CPUs, OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', '(all)')}")
print("\n1. one stiffness call at home (C++ and Python interleaved, R rounds of N calls; the best round, per call)")
print(f"  {'machine':<12} {'C++ (us)':>10} {'Python (us)':>12} {'overhead (us)':>14} {'x':>6}")
n_calls, rounds = (100, 10) if QUICK else (200, 40)
for name in ["3-prs", "stewart", "tricept", "2upr-pru"]:
    m = pkm.Machine(name)
    pose = dict(m.home)
    cxx, py = [], []
    for _ in range(rounds):  # interleaved: a busy machine slows both alike
        cxx.append(_pkm._time_stiffness(m, pose, W, n_calls))
        t0 = time.perf_counter()
        for _ in range(n_calls):
            m.stiffness(pose, wrench=W)
        py.append((time.perf_counter() - t0) / n_calls)
    cxx, py = min(cxx), min(py)
    print(f"  {name:<12} {cxx * 1e6:10.2f} {py * 1e6:12.2f} {(py - cxx) * 1e6:14.2f} {py / cxx:6.3f}")

print("\n2. stiffness_batch against its loop from C++ (best of 3)")
print(f"  {'machine':<12} {'poses':>7} {'C++ (ms)':>10} {'Python (ms)':>12} {'speed ratio':>12} {'poses/s':>10}")
rng = np.random.default_rng(0)
for name in ["3-prs", "stewart"]:
    m = pkm.Machine(name)
    n = 4000 if QUICK else 20000
    P = np.column_stack([rng.uniform(*m.ranges[t], n) if t in m.ranges else np.full(n, m.home[t]) for t in m.task])
    cxx = min(_pkm._time_batch(m, P, W) for _ in range(3))
    py = best(lambda: m.stiffness_batch(P, wrench=W), 3)
    print(f"  {name:<12} {n:7d} {cxx * 1e3:10.1f} {py * 1e3:12.1f} {cxx / py:12.3f} {n / py:10.3g}")

print("\n3. vsi_map of the 2-UPR-PRU at z = 400 mm against NumPy (bench/numpy_vsi_map.py, compute only)")
spec = importlib.util.spec_from_file_location("numpy_vsi_map", ROOT / "bench" / "numpy_vsi_map.py")
nvm = importlib.util.module_from_spec(spec)
spec.loader.exec_module(nvm)
N = 201 if QUICK else 1001
Wm = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
grid = {"beta": (-40.0, 40.0, N), "gamma": (-40.0, 40.0, N)}


def numpy_map():
    b, g = np.meshgrid(np.linspace(-40, 40, N), np.linspace(-40, 40, N), indexing="ij")
    out = np.empty(b.size)
    chunk = 200_000
    bf, gf = b.ravel(), g.ravel()
    for s in range(0, bf.size, chunk):
        out[s:s + chunk], _ = nvm.vsi_chunk(np.radians(bf[s:s + chunk]), np.radians(gf[s:s + chunk]), 400.0, np.array(Wm))
    return out.reshape(N, N)


t_np = best(numpy_map, 1 if not QUICK else 2)
ref = numpy_map()
print(f"  {'path':<34} {'time (s)':>9} {'M poses/s':>10} {'vs NumPy':>9} {'max rel. diff':>14}")
print(f"  {'NumPy (vectorised, 1 thread)':<34} {t_np:9.3f} {N * N / t_np / 1e6:10.3f} {1.0:9.1f} {'':>14}")
for label, source in [("pkm built-in (dedicated kernel)", "2upr-pru"),
                      ("pkm format-1 file (generic path)", str(ROOT / "machines" / "2upr-pru.yaml"))]:
    m = pkm.Machine(source)
    t = best(lambda: m.vsi_map(grid, pose={"z": 400}, wrench=Wm), 3 if source == "2upr-pru" else 1)
    v = m.vsi_map(grid, pose={"z": 400}, wrench=Wm)["vsi"]
    d = np.nanmax(np.abs(v - ref) / np.abs(ref))
    print(f"  {label:<34} {t:9.3f} {N * N / t / 1e6:10.3f} {t_np / t:9.1f} {d:14.2e}")
