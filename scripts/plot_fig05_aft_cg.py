#!/usr/bin/python3
"""Paper Fig 5: the most aft CG for static stability (the neutral point, Eq 9, less the required
static margin times c-bar when the base config asks for one) against the aspect ratio: AR_fwd
varied alone, AR_rear varied alone (each with the other at the base config's value) and both
together, from a grid over AR_fwd x AR_rear.
Usage: plot_fig05_aft_cg.py fig05_aft_cg_aspect_ratio.sqlite fig05.png"""
import numpy as np

from plot_common import arguments, load_cases, metadata, ok, plt, require, save

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
front, rear = "wing.front_aspect_ratio", "wing.rear_aspect_ratio"
require(cases, front, rear, "wing.neutral_point_x_m", "wing.mac_m")
good = ok(cases)
base = metadata(db)["base_config_json"]
margin = base.get("required_static_margin", 0.0)
x_aft = cases["wing.neutral_point_x_m"] - margin * cases["wing.mac_m"]
fig, ax = plt.subplots(figsize=(6.5, 4.5))
curves = (
    (f"AR_fwd varied (AR_rear = {base['rear_aspect_ratio']:g})", front,
     np.isclose(cases[rear], base["rear_aspect_ratio"])),
    (f"AR_rear varied (AR_fwd = {base['front_aspect_ratio']:g})", rear,
     np.isclose(cases[front], base["front_aspect_ratio"])),
    ("both varied together", front, np.isclose(cases[front], cases[rear])),
)
for label, axis, mask in curves:
    mask = mask & good
    order = np.argsort(cases[axis][mask])
    ax.plot(cases[axis][mask][order], x_aft[mask][order], label=label)
if "coupled" in base and "cg.x_aft_m" in base["coupled"]:
    ax.axhline(base["coupled"]["cg.x_aft_m"], color="gray", ls=":", label="aft CG of the design")
ax.set_xlabel("AR [-]")
ax.set_ylabel(r"most aft CG $x_{cg,max}$ [m from the nose]"
              + (f", SM = {margin:g}" if margin else ""))
ax.set_title("Aft CG limit against aspect ratio (paper Fig 5)")
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
save(fig, out)
