#!/usr/bin/env python3
"""The inverse dynamics of seed 001's machining benchmark on the 3PTT-2R, plotted.

The task states of the benchmark (the tool on its spiral path over the free-form surface, the
cutting force; pkm.machining_states), the actuator efforts of the format-1 machine file by the
generic dynamics (Machine.inverse_dynamics, the numbers of `pkm inverse-dynamics`), and their
split into gravity, inertial, velocity-product and tool parts for the first screw drive.
Writes machining_dynamics.png into the current folder.

    PYTHONPATH=build/python python3 examples/machining_dynamics.py
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

try:
    import pkm
except ImportError:  # not on PYTHONPATH: the build tree next to this script
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "build" / "python"))
    import pkm

states = pkm.machining_states("nominal")
m = pkm.Machine("3ptt-2r")
e = m.inverse_dynamics(states)
t = e["t"]
screws = [a for a in m.actuators]  # the three screw drives (limb actuators); C, A are the head's

fig, ax = plt.subplots(3, 1, figsize=(9, 9), sharex=True, constrained_layout=True)
for a in screws:
    ax[0].plot(t, e[a + "_effort"], label=a)
ax[0].set_ylabel("screw force (N)")
ax[0].legend(ncol=3)
ax[0].set_title(f"{m.name}: the seed 001 machining benchmark (nominal), {len(t)} states")
for a in ("C", "A"):
    ax[1].plot(t, e[a + "_effort"], label=a)
ax[1].set_ylabel("head torque (N m)")
ax[1].legend(ncol=2)
a = screws[0]
for part in ("gravity", "inertial", "velocity", "tool"):
    ax[2].plot(t, e[f"{a}_{part}"], label=part)
ax[2].set_ylabel(f"{a}: parts (N)")
ax[2].set_xlabel("t (s)")
ax[2].legend(ncol=4)
fig.savefig("machining_dynamics.png", dpi=110)
for a in screws:
    print(f"{a}: effort {np.min(e[a + '_effort']):.1f} .. {np.max(e[a + '_effort']):.1f} N")
print("wrote machining_dynamics.png")
