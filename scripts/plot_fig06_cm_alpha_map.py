#!/usr/bin/python3
"""Paper Fig 6: C_m_alpha heat map over S_rear/S_fwd and AR_fwd with the static-stability and
pitch-controllability boundaries (the zero contours of the two constraint margins) and the
design point of the base config.
Usage: plot_fig06_cm_alpha_map.py fig06_cm_alpha_map.sqlite fig06.png"""
import numpy as np

from plot_common import arguments, load_cases, metadata, ok, plt, require, save

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
x_name, y_name = "wing.area_ratio", "wing.front_aspect_ratio"
require(cases, x_name, y_name, "wing.cm_alpha_aft_cg_per_rad",
        "margin:wing.static_stability", "margin:wing.pitch_controllability")
good = ok(cases)
xs, ys = np.unique(cases[x_name]), np.unique(cases[y_name])
grid = {}
for name in ("wing.cm_alpha_aft_cg_per_rad", "margin:wing.static_stability",
             "margin:wing.pitch_controllability"):
    z = np.full((len(ys), len(xs)), np.nan)
    ix = np.searchsorted(xs, cases[x_name])
    iy = np.searchsorted(ys, cases[y_name])
    z[iy[good], ix[good]] = cases[name][good]
    grid[name] = z

fig, ax = plt.subplots(figsize=(7, 5.2))
mesh = ax.pcolormesh(xs, ys, grid["wing.cm_alpha_aft_cg_per_rad"], shading="auto",
                     cmap="viridis")
fig.colorbar(mesh, ax=ax, label=r"$C_{m_\alpha}$ at the aft CG [1/rad]")
stability = ax.contour(xs, ys, grid["margin:wing.static_stability"], levels=[0.0],
                       colors="tab:orange", linewidths=2)
control = ax.contour(xs, ys, grid["margin:wing.pitch_controllability"], levels=[0.0],
                     colors="tab:blue", linewidths=2)
base = metadata(db)["base_config_json"]
ax.plot(base["area_ratio"], base["front_aspect_ratio"], "r*", markersize=14,
        label=f"design point ({base['area_ratio']:g}, {base['front_aspect_ratio']:g})")
ax.plot([], [], color="tab:orange", label="static stability limit (margin = 0)")
ax.plot([], [], color="tab:blue", label="pitch controllability at stall (margin = 0)")
ax.set_xlabel(r"$S_{rear}/S_{fwd}$ [-]")
ax.set_ylabel(r"$AR_{fwd}$ [-]")
ax.set_title(r"$C_{m_\alpha}$ over the wing design variables (paper Fig 6)")
ax.legend(loc="upper right", fontsize=8)
save(fig, out)
