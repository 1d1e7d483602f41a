#!/usr/bin/env python3
"""A dimension sweep: the 3-PRS leg length L against the worst VSI over the workspace.

For each leg length (the file's parameter L, set= as the CLI's --set), the VSI over the tilt
angles a, b (the file's ranges) at the home depth and 60 mm above and below it; the worst (lowest)
and the median VSI over the reachable poses. Writes prs_dimension_sweep.png into the current folder.

    PYTHONPATH=build/python python3 examples/prs_dimension_sweep.py
"""
import pathlib
import sys
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

try:
    import pkm
except ImportError:  # not on PYTHONPATH: the build tree next to this script
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "build" / "python"))
    import pkm

W = [1, 1, 1, 1000, 1000, 1000]  # N, N*mm at o
lengths = np.linspace(380, 700, 17)  # mm
worst, median, reachable = [], [], []
for L in lengths:
    m = pkm.Machine("3-prs", set={"L": float(L)})
    z0 = m.home["z"]
    values = []
    n_poses = 0
    for z in (z0 - 60, z0, z0 + 60):
        with warnings.catch_warnings():  # depths outside the file's z range: evaluated all the same
            warnings.simplefilter("ignore")
            r = m.vsi_map({"a": 21, "b": 21}, pose={"z": z}, wrench=W)
        values.append(r["vsi"][np.isfinite(r["vsi"])])
        n_poses += r["vsi"].size
    v = np.concatenate(values)
    worst.append(v.min() if v.size else np.nan)
    median.append(np.median(v) if v.size else np.nan)
    reachable.append(100.0 * v.size / n_poses)
    print(f"L = {L:5.0f} mm: worst VSI {worst[-1]:8.4g}, median {median[-1]:8.4g} 1/(N mm), {reachable[-1]:5.1f} % evaluated")

fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
ax.plot(lengths, worst, "o-", label="worst VSI over the workspace")
ax.plot(lengths, median, "s--", label="median VSI")
ax.set_xlabel("leg length L (mm)")
ax.set_ylabel("VSI (1/(N mm))")
ax.set_yscale("log")
ax.set_title("3-PRS: leg length against the VSI over a, b (file ranges) at z0, z0 +- 60 mm")
ax.grid(True, which="both", alpha=0.3)
ax2 = ax.twinx()
ax2.plot(lengths, reachable, ":", color="grey")
ax2.set_ylabel("poses evaluated (%)", color="grey")
ax.legend(loc="lower right")
fig.savefig("prs_dimension_sweep.png", dpi=110)
best = lengths[int(np.nanargmax(worst))]
print(f"the best worst-case VSI at L = {best:g} mm; wrote prs_dimension_sweep.png")
