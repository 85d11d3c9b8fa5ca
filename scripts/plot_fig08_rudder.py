#!/usr/bin/python3
"""Paper Fig 8: vertical tail span b_v (a) and area S_v (b) over the rudder chord and span ratios,
with the black line where the engine-out area (Eq 28) equals the stability area (Eq 21) (beyond
it, towards larger rudders, stability sizes the tail) and the base config's rudder (the paper's
b_r/b_v = 1.0, c_r/c_v = 0.24).
Usage: plot_fig08_rudder.py fig08_tail_rudder_ratios.sqlite fig08.png"""
import numpy as np

from plot_common import arguments, load_cases, metadata, ok, on_grid, plt, require, save

X, Y = "tail.rudder_chord_ratio", "tail.rudder_span_ratio"

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, X, Y, "tail.span_m", "tail.vertical_area_m2", "tail.stability_area_m2",
        "tail.control_area_m2")
good = ok(cases)
xs, ys, _ = on_grid(cases, good, X, Y, cases[X])


def grid(values):
    return on_grid(cases, good, X, Y, values)[2]


balance = grid(cases["tail.control_area_m2"] - cases["tail.stability_area_m2"])
base = metadata(db)["base_config_json"]
chosen = (base["rudder_chord_ratio"], base["rudder_span_ratio"])
# The study's case at the choice, when its grid has one.
at_choice = np.flatnonzero(good & (np.hypot(cases[X] - chosen[0], cases[Y] - chosen[1]) < 1e-9))
fig, axes = plt.subplots(1, 2, figsize=(12, 5))
panels = (("tail.span_m", r"$b_v$ [m]", "(a) span $b_v$"),
          ("tail.vertical_area_m2", r"$S_v$ [m$^2$]", "(b) area $S_v$"))
for ax, (name, label, title) in zip(axes, panels):
    z = grid(cases[name])
    mesh = ax.pcolormesh(xs, ys, z, shading="auto", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label=label)
    lines = ax.contour(xs, ys, z, levels=10, colors="white", linewidths=0.6)
    ax.clabel(lines, fontsize=7, fmt="%.3g")
    if np.nanmin(balance) < 0 < np.nanmax(balance):
        ax.contour(xs, ys, balance, levels=[0.0], colors="black", linewidths=2)
    ax.plot([], [], "k", lw=2, label="engine-out $S_v$ (Eq 28) = stability $S_v$ (Eq 21)")
    value = f": {label.split()[0]} = {cases[name][at_choice[0]]:.4g}" if at_choice.size else ""
    ax.plot(*chosen, "r*", markersize=14,
            label=f"choice ({chosen[0]:g}, {chosen[1]:g}){value}")
    ax.set_xlabel(r"$\bar{c}_r/\bar{c}_v$ [-]")
    ax.set_ylabel(r"$b_r/b_v$ [-]")
    ax.set_title(f"{title}, $AR_v$ = {base['aspect_ratio']:g}, "
                 rf"$\Lambda_{{v_{{TE}}}}$ = {base['sweep_trailing_edge_deg']:g} deg (paper Fig 8)")
    ax.legend(loc="lower left", fontsize=7)
save(fig, out)
