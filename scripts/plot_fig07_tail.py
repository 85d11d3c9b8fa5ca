#!/usr/bin/python3
"""Paper Fig 7: vertical tail span b_v (a) and area S_v (b) over the trailing-edge sweep and the
aspect ratio, with the base config's choice (the paper's AR_v = 1.4, Lambda_vTE = 25 deg), the
local minimum of b_v the paper notes (AR_v = 1.05, Lambda_vTE = 39 deg) and, in (a), the AR_v of
least b_v at each sweep.
Usage: plot_fig07_tail.py fig07_tail_sweep_aspect.sqlite fig07.png"""
import numpy as np

from plot_common import arguments, load_cases, metadata, ok, on_grid, plt, require, save

X, Y = "tail.sweep_trailing_edge_deg", "tail.aspect_ratio"
PAPER_MINIMUM = (39.0, 1.05)  # paper III.C.1, after Fig 7: (Lambda_vTE deg, AR_v)

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, X, Y, "tail.span_m", "tail.vertical_area_m2")
good = ok(cases)
xs, ys, _ = on_grid(cases, good, X, Y, cases[X])


def grid(name):
    return on_grid(cases, good, X, Y, cases[name])[2]


base = metadata(db)["base_config_json"]
chosen = (base["sweep_trailing_edge_deg"], base["aspect_ratio"])
# The study's case at the choice, when its grid has one.
at_choice = np.flatnonzero(good & (np.hypot(cases[X] - chosen[0], cases[Y] - chosen[1]) < 1e-9))
fig, axes = plt.subplots(1, 2, figsize=(12, 5))
panels = (("tail.span_m", r"$b_v$ [m]", "(a) span $b_v$"),
          ("tail.vertical_area_m2", r"$S_v$ [m$^2$]", "(b) area $S_v$"))
for ax, (name, label, title) in zip(axes, panels):
    z = grid(name)
    mesh = ax.pcolormesh(xs, ys, z, shading="auto", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label=label)
    lines = ax.contour(xs, ys, z, levels=12, colors="white", linewidths=0.6)
    ax.clabel(lines, fontsize=7, fmt="%.3g")
    value = f": {label.split()[0]} = {cases[name][at_choice[0]]:.4g}" if at_choice.size else ""
    ax.plot(*chosen, "r*", markersize=14,
            label=f"choice ({chosen[0]:g} deg, {chosen[1]:g}){value}")
    ax.plot(*PAPER_MINIMUM, "wX", markersize=10, markeredgecolor="k",
            label="paper's local minimum of $b_v$ (39 deg, 1.05)")
    ax.set_xlabel(r"$\Lambda_{v_{TE}}$ [deg]")
    ax.set_ylabel(r"$AR_v$ [-]")
    ax.set_title(f"{title} (paper Fig 7)")
span = grid("tail.span_m")
valley = ys[np.argmin(np.where(np.isnan(span), np.inf, span), axis=0)]
axes[0].plot(xs, valley, "w--", label="least $b_v$ at each sweep")
for ax in axes:
    ax.legend(loc="upper right", fontsize=7)
save(fig, out)
