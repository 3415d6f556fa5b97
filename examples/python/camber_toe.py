#!/usr/bin/env python3
"""Sweeps the GT3 through heave and plots camber and toe of the front and rear left wheels.
Usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/camber_toe.py [OUT.png]"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt

import hardpoint

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else "camber_toe.png"
model = hardpoint.Model.load(os.path.join(here, "..", "gt3", "gt3.yaml"))
r = model.simulate("heave", -50, 50, 5)

fig, (camber, toe) = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
for corner in ("fl", "rl"):
    camber.plot(r["heave_mm"], r[f"camber_{corner}"], marker=".", label=corner)
    toe.plot(r["heave_mm"], r[f"toe_{corner}"], marker=".", label=corner)
camber.set(xlabel="heave [mm]", ylabel=f"camber [{r.units['camber_fl']}]", title="Camber over heave")
toe.set(xlabel="heave [mm]", ylabel=f"toe [{r.units['toe_fl']}]", title="Toe (bump steer) over heave")
for ax in (camber, toe):
    ax.grid(True)
    ax.legend()
fig.suptitle(f"{model.name}: heave sweep")
fig.tight_layout()
fig.savefig(out, dpi=100)
print(f"written {out}")
