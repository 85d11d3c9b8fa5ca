#!/usr/bin/python3
"""Paper Fig 10: C_m at stall at the forward CG with full elevon (delta_e = 10 deg) over (a) the
area ratio S_e/S_i and (b) the chord ratio c_e/c-bar, each against the elevon span b_e in % of
the wing span (front wing; the Wigeon's wings are identical), with the C_m = 0 line (above it the
elevons still pitch the aircraft up at stall), the limits of the paper's choice (wing box
c_e/c-bar <= 0.25, fuselage clearance b_e/b_i <= 0.868) and the choice itself.
Usage: plot_fig10_elevon.py fig10_elevon_cm.sqlite fig10.png"""
import numpy as np
from matplotlib.ticker import MaxNLocator

from plot_common import arguments, load_cases, ok, on_grid, plt, require, save

CHORD, CLEARANCE = "elevon.selected_chord_ratio", "elevon.fuselage_clearance_m"
AREA, SPAN, CM = "elevon.front_area_ratio", "elevon.front_span_ratio", "elevon.stall_cm"
PAPER = {"chord": 0.25, "span": 0.868, "area": 0.2274}  # paper III.C.2, reference section 1

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, CHORD, CLEARANCE, AREA, SPAN, CM)
good = ok(cases)
chords, clearances = np.unique(cases[CHORD][good]), np.unique(cases[CLEARANCE][good])


def grid(name):
    return on_grid(cases, good, CHORD, CLEARANCE, cases[name])[2]


cm, span = grid(CM), 100.0 * grid(SPAN)
levels = MaxNLocator(20).tick_values(np.nanmin(cm), np.nanmax(cm))
at_choice = good & (np.abs(cases[CHORD] - PAPER["chord"]) < 1e-9) & (
    np.abs(cases[SPAN] - PAPER["span"]) < 5e-4)
choice_cm = f": $C_m$ = {cases[CM][at_choice][0]:.3f}" if at_choice.any() else ""
fig, axes = plt.subplots(1, 2, figsize=(12, 5))
panels = ((grid(AREA), PAPER["area"], r"$S_e/S_i$ [-]", "(a) area ratio"),
          (np.broadcast_to(chords, cm.shape), PAPER["chord"], r"$\bar{c}_e/\bar{c}_i$ [-]",
           "(b) chord ratio"))
for ax, (x, chosen, label, title) in zip(axes, panels):
    filled = ax.contourf(x, span, cm, levels=levels, cmap="viridis")
    fig.colorbar(filled, ax=ax, label=r"$C_m$ at stall, forward CG, $\delta_e$ = 10 deg [-]")
    if np.nanmin(cm) < 0 < np.nanmax(cm):
        ax.contour(x, span, cm, levels=[0.0], colors="black", linewidths=2)
    ax.plot([], [], "k", lw=2, label="$C_m$ = 0 (pitch-up limit)")
    ax.axhline(100.0 * PAPER["span"], color="white", ls="--", lw=1,
               label="fuselage clearance 0.5 m: $b_e/b_i$ = 0.868")
    if label.startswith(r"$\bar{c}"):
        ax.axvline(PAPER["chord"], color="white", ls=":", lw=1.5, label="wing box: 0.25")
    ax.plot(chosen, 100.0 * PAPER["span"], "r*", markersize=14,
            label=f"paper's choice ({chosen:g}, {100 * PAPER['span']:.1f} %){choice_cm}")
    ax.set_xlabel(label)
    ax.set_ylabel(r"$b_e$ [% of $b_i$]")
    ax.set_title(f"{title} (paper Fig 10)")
    ax.legend(loc="lower right", fontsize=7)
save(fig, out)
