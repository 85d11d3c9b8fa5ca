#!/usr/bin/python3
"""Paper Fig 12: steady roll rate p at full aileron and V_MC over the area ratio S_a/S_i and the
inner edge b_1 (fraction of the half span), with the roll requirement of Eq 33 (60 deg in 1.3 s),
the geometric constraint of Eq 38 (the area the design code's tapered elevon offers from b_1 to
b_2, reference section 5.5) and their intersection, and the paper's design (S_a/S_i = 0.115,
b_1 = 0.4703 b/2).
Usage: plot_fig12_aileron.py fig12_aileron_roll_rate.sqlite fig12.png"""
import numpy as np

from plot_common import arguments, load_cases, ok, on_grid, plt, require, save

X, Y = "aileron.given_area_ratio", "aileron.given_inner_edge_fraction"
RATE, REQUIRED = "aileron.roll_rate_rad_s", "aileron.required_roll_rate_rad_s"
EQ38 = "aileron.max_area_ratio_in_elevon"
PAPER = (0.115, 0.4703)  # paper III.C.3: S_a/S_i, b_1 / (b/2)

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, X, Y, RATE, REQUIRED, EQ38)
good = ok(cases)
xs, ys, _ = on_grid(cases, good, X, Y, cases[X])


def grid(name):
    return on_grid(cases, good, X, Y, cases[name])[2]


rate = np.degrees(grid(RATE))
required = np.degrees(cases[REQUIRED][good][0])
strip = np.nanmean(grid(EQ38), axis=1)  # Eq 38 depends on b_1 only
# p along the Eq 38 curve (interpolated in S_a/S_i on each b_1 row) and where it meets Eq 33.
inside = (strip >= xs[0]) & (strip <= xs[-1])
edges = ys[inside]
excess = np.array([np.interp(a, xs, row) for a, row in zip(strip[inside], rate[inside])]) - required
crossing = np.flatnonzero(np.diff(np.sign(excess)) != 0)

fig, ax = plt.subplots(figsize=(7.5, 5.5))
mesh = ax.pcolormesh(xs, ys, rate, shading="auto", cmap="viridis")
fig.colorbar(mesh, ax=ax, label="roll rate $p$ at 30 deg aileron, $V_{MC}$ [deg/s]")
lines = ax.contour(xs, ys, rate, levels=10, colors="white", linewidths=0.6)
ax.clabel(lines, fontsize=7, fmt="%.0f")
if np.nanmin(rate) < required < np.nanmax(rate):
    ax.contour(xs, ys, rate, levels=[required], colors="black", linewidths=2)
ax.plot([], [], "k", lw=2, label=f"Eq 33: $p$ = 60 deg / 1.3 s = {required:.1f} deg/s")
ax.plot(strip, ys, "r--", lw=2, label="Eq 38: $S_a/S_i(b_1)$ of the tapered elevon")
if crossing.size:
    i = crossing[0]
    b1 = edges[i] - excess[i] * (edges[i + 1] - edges[i]) / (excess[i + 1] - excess[i])
    area = np.interp(b1, ys, strip)
    ax.plot(area, b1, "o", color="orange", markeredgecolor="k", markersize=9,
            label=f"intersection: $S_a/S_i$ = {area:.4f}, $b_1$ = {b1:.4f} b/2")
ax.plot(*PAPER, "r*", markersize=14,
        label=f"paper: $S_a/S_i$ = {PAPER[0]:g}, $b_1$ = {PAPER[1]:g} b/2")
ax.set_xlim(xs[0], xs[-1])
ax.set_xlabel(r"$S_a/S_i$ [-]")
ax.set_ylabel(r"$b_1$ [fraction of $b/2$]")
ax.set_title("Roll rate over the aileron size and inner edge (paper Fig 12)")
ax.legend(loc="upper right", fontsize=7)
save(fig, out)
