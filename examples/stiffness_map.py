#!/usr/bin/env python3
"""A stiffness map of a gallery machine: the 3-PRS head over its tilt angles a, b at z = 790 mm.

Left, the VSI 1/(W^T C W) of `pkm vsi-map` for the wrench W = [1 N, 1 N, 1 N, 1000 N*mm x3]
at the tool point o; right, the axial stiffness K_zz at o (N/mm) from a batch of stiffness
evaluations over the same grid. Writes stiffness_map.png into the current folder.

    PYTHONPATH=build/python python3 examples/stiffness_map.py
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import numpy as np

try:
    import pkm
except ImportError:  # not on PYTHONPATH: the build tree next to this script
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "build" / "python"))
    import pkm

m = pkm.Machine("3-prs")
W = [1, 1, 1, 1000, 1000, 1000]  # N, N*mm at o
z = 790.0  # mm
vmap = m.vsi_map({"a": (-30, 30, 61), "b": (-30, 30, 61)}, pose={"z": z}, wrench=W)
a, b = vmap["a"], vmap["b"]

# the same grid as an (N, 3) batch in the order of m.task (z, a, b): K_zz at every pose
A, B = np.meshgrid(a, b, indexing="ij")
poses = np.column_stack([np.full(A.size, z), A.ravel(), B.ravel()])
batch = m.stiffness_batch(poses, wrench=W)
kzz = batch["stiffness"][:, 2, 2].reshape(A.shape)

fig, ax = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
for axis, field, title, unit in [(ax[0], vmap["vsi"], "VSI", "1/(N mm)"), (ax[1], kzz, "K_zz at o", "N/mm")]:
    im = axis.pcolormesh(b, a, field, shading="auto", cmap="viridis")
    axis.set_xlabel("b (deg)")
    axis.set_ylabel("a (deg)")
    axis.set_title(f"{m.name}: {title} at z = {z:g} mm")
    axis.set_aspect("equal")
    fig.colorbar(im, ax=axis, label=unit)
i, j = np.unravel_index(np.nanargmin(vmap["vsi"]), vmap["vsi"].shape)
ax[0].plot(b[j], a[i], "rx")
fig.savefig("stiffness_map.png", dpi=110)
print(f"VSI {np.nanmin(vmap['vsi']):.5g} .. {np.nanmax(vmap['vsi']):.5g} 1/(N mm) (lowest at a = {a[i]:g}, "
      f"b = {b[j]:g} deg); K_zz {np.nanmin(kzz):.4g} .. {np.nanmax(kzz):.4g} N/mm; wrote stiffness_map.png")
