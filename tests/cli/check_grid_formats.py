"""Reads a map written by pkm in CSV, npy and HDF5 with independent readers (Python's csv,
numpy.load, h5py) and checks that they hold the same numbers to the last digit.

usage: check_grid_formats.py FOLDER STEM FIELDS AXES CSV...
  FIELDS, AXES: comma-separated names (AXES slowest first); CSV: the CSV files in grid order
  (one per layer of the 2-UPR-PRU form, or one); '-' for none. Prints one line; exit 1 on a mismatch.
"""
import csv
import math
import os
import sys

import h5py
import numpy as np

folder, stem, fields, axes = sys.argv[1], sys.argv[2], sys.argv[3].split(","), sys.argv[4].split(",")
csvs = [c for c in sys.argv[5:] if c != "-"]
codes = {"ok": 0, "unreachable": 1, "singular": 2, "ill-conditioned": 3, "limit": 4}
errors = []


def fail(msg):
    errors.append(msg)


ax = {a: np.load(os.path.join(folder, a + ".npy")) for a in axes}
for a, v in ax.items():
    if v.dtype != np.float64 or v.ndim != 1:
        fail(f"{a}.npy: dtype {v.dtype}, {v.ndim} dimensions (want float64, 1-D)")
shape = tuple(len(ax[a]) for a in axes)
status = np.load(os.path.join(folder, "status.npy"))
if status.dtype != np.uint8 or status.shape != shape:
    fail(f"status.npy: {status.dtype} {status.shape}, want uint8 {shape}")
vals = {}
for f in fields:
    v = np.load(os.path.join(folder, f + ".npy"))
    if v.dtype != np.float64 or v.shape != shape:
        fail(f"{f}.npy: {v.dtype} {v.shape}, want float64 {shape}")
    vals[f] = v
    bad = ~np.isnan(v) & ~np.isin(status, [0, 3])
    if bad.any():
        fail(f"{f}.npy has values where the status is neither ok nor ill-conditioned")

# CSV against npy: every cell to the last digit (the text reads back as exactly the double)
rows = []
header = None
for c in csvs:
    with open(c, newline="") as fh:
        r = list(csv.reader(fh))
    if header is None:
        header = r[0]
    elif r[0] != header:
        fail(f"{c}: header {r[0]} differs from {header}")
    rows += r[1:]
n = int(np.prod(shape))
if csvs:
    ncoord = len(header) - len(fields) - 1
    want = [f"{a}_" for a in axes[len(axes) - ncoord:]]
    if not all(h.startswith(w) for h, w in zip(header[:ncoord], want)) or header[ncoord:] != fields + ["status"]:
        fail(f"CSV header {header} does not match axes {axes} and fields {fields}")
    if len(rows) != n:
        fail(f"CSV: {len(rows)} rows for {n} grid points")
    flat_status = status.ravel()
    flat = {f: vals[f].ravel() for f in fields}
    idx = np.array(np.unravel_index(np.arange(n), shape)).T
    for k, row in enumerate(rows[:n]):
        for c in range(ncoord):
            a = axes[len(axes) - ncoord + c]
            if float(row[c]) != ax[a][idx[k][len(axes) - ncoord + c]]:
                fail(f"row {k + 2}: {a} = {row[c]} but {a}.npy has {ax[a][idx[k][len(axes) - ncoord + c]]!r}")
        for j, f in enumerate(fields):
            t, v = row[ncoord + j], flat[f][k]
            if t == "":
                if not math.isnan(v):
                    fail(f"row {k + 2}: {f} empty in the CSV, {v!r} in the npy")
            elif float(t) != v or len(t.lstrip("-").split("e")[0].replace(".", "").lstrip("0")) > 17:
                fail(f"row {k + 2}: {f} = {t} in the CSV, {v!r} in the npy")
        if codes.get(row[-1], -1) != flat_status[k]:
            fail(f"row {k + 2}: status {row[-1]} in the CSV, code {flat_status[k]} in the npy")
        if len(errors) > 5:
            break

# HDF5 against npy, and its attributes
with h5py.File(os.path.join(folder, stem + ".h5"), "r") as h:
    for a in axes:
        if not np.array_equal(h[a][...], ax[a]) or "units" not in h[a].attrs:
            fail(f"{stem}.h5: axis {a} differs from {a}.npy or has no units")
    for f in fields:
        if not np.array_equal(h[f][...], vals[f], equal_nan=True) or "units" not in h[f].attrs:
            fail(f"{stem}.h5: {f} differs from {f}.npy or has no units")
    if not np.array_equal(h["status"][...], status):
        fail(f"{stem}.h5: status differs from status.npy")
    for key in ("machine", "software", "axes"):
        if key not in h.attrs:
            fail(f"{stem}.h5: no root attribute {key}")
    if h.attrs.get("axes", b"") not in (",".join(axes), ",".join(axes).encode()):
        fail(f"{stem}.h5: axes attribute {h.attrs.get('axes')!r}, want {','.join(axes)}")

if not (status == 0).any():
    fail("no ok point: the comparison would be empty")
if errors:
    print("MISMATCH: " + "; ".join(errors[:6]))
    sys.exit(1)
ok = int((status == 0).sum())
print(f"same numbers in CSV, npy and HDF5: {n} points {shape}, {ok} ok, fields {','.join(fields)}")
