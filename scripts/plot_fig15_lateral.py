#!/usr/bin/python3
"""Paper Fig 15: the spiral (Eq 64, E = 0) and Dutch-roll (Eq 65, R = 0) stability limits in the
(-C_l_beta, C_n_beta) plane, the region where both motions are stable, and the aircraft's point
for each dihedral pair of the study (labelled with the rear dihedral; one marker per front
dihedral; filled green where the Dutch roll converges, R > 0, red where it diverges), with the
base config's pair (the design) starred. Reads the fig15_lateral_stability study: the inputs
wing.front_dihedral_rad and wing.rear_dihedral_rad, the outputs derivatives.Clb, Cnb,
routh_discriminant and the boundary vectors derivatives.fig15.* (the same in every case: the
dihedral moves C_l_beta only). The spiral is stable below its line (C_l_r > 0); the Dutch roll
converges above its boundary.
Usage: plot_fig15_lateral.py fig15_lateral_stability.sqlite fig15.png"""
import numpy as np

from plot_common import arguments, load_cases, metadata, ok, plt, require, save

FRONT, REAR = "wing.front_dihedral_rad", "wing.rear_dihedral_rad"
MARKERS = "osD^v<>"

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, FRONT, REAR, "derivatives.Clb", "derivatives.Cnb",
        "derivatives.routh_discriminant", "derivatives.fig15.minus_clb[0]")
good = ok(cases)
if not good.any():
    raise SystemExit("error: no case of the study evaluated")
first = np.flatnonzero(good)[0]


def boundary(name):
    columns = sorted((k for k in cases if k.startswith(f"derivatives.fig15.{name}[")),
                     key=lambda k: int(k[k.index("[") + 1:-1]))
    return np.array([cases[k][first] for k in columns])


minus_clb, spiral = boundary("minus_clb"), boundary("spiral_cnb")
dutch, found = boundary("dutch_roll_cnb"), boundary("dutch_roll_found") == 1.0
fig, ax = plt.subplots(figsize=(8, 6))
ax.plot(minus_clb, spiral, color="tab:blue", lw=2, label="spiral limit E = 0 (Eq 64)")
ax.plot(np.where(found, minus_clb, np.nan), np.where(found, dutch, np.nan), color="tab:orange",
        lw=2, label="Dutch-roll limit R = 0 (Eq 65)")
# Where no Dutch-roll limit lies below max_cnb, R has one sign at every C_n_beta: that of the
# side the curve left through (through 0: convergent everywhere; through max_cnb: nowhere).
lower = dutch.copy()
if found.any():
    ends = np.flatnonzero(found)[[0, -1]]
    rising = dutch[ends[0]] < dutch[ends[1]]
    lower[:ends[0]] = 0.0 if rising else np.nan
    lower[ends[1] + 1:] = np.nan if rising else 0.0
ax.fill_between(minus_clb, lower, spiral, where=lower <= spiral, interpolate=True,
                color="tab:green", alpha=0.15,
                label="both stable")

x, y = -cases["derivatives.Clb"], cases["derivatives.Cnb"]
convergent = cases["derivatives.routh_discriminant"] > 0
fronts = np.unique(cases[FRONT][good])[::-1]
for k, front in enumerate(fronts):
    row = good & (cases[FRONT] == front)
    for flag, colour in ((True, "tab:green"), (False, "tab:red")):
        pick = row & (convergent == flag)
        ax.plot(x[pick], y[pick], MARKERS[k % len(MARKERS)], color=colour, mec="k", ms=7,
                ls="none")
    ax.plot([], [], MARKERS[k % len(MARKERS)], color="w", mec="k",
            label=rf"$\Gamma_{{fwd}}$ = {np.degrees(front):g} deg")
    for i in np.flatnonzero(row):
        ax.annotate(f"{np.degrees(cases[REAR][i]):g}", (x[i], y[i]), fontsize=7, ha="center",
                    textcoords="offset points", xytext=(0, 9 if k % 2 == 0 else -14))
ax.plot([], [], "o", color="tab:green", label="Dutch roll converges (R > 0)")
ax.plot([], [], "o", color="tab:red", label="Dutch roll diverges (R < 0)")

coupled = metadata(db)["base_config_json"].get("coupled", {})
if FRONT in coupled and REAR in coupled:
    design = good & np.isclose(cases[FRONT], coupled[FRONT]) & np.isclose(cases[REAR],
                                                                        coupled[REAR])
    ax.plot(x[design], y[design], "*", color="gold", mec="k", ms=18, ls="none",
            label=rf"design: $\Gamma_{{fwd}}$ {np.degrees(coupled[FRONT]):g}, "
                  rf"$\Gamma_{{rear}}$ {np.degrees(coupled[REAR]):g} deg")
ax.text(0.02, 0.97, "labels: rear dihedral $\\Gamma_{rear}$ [deg]", transform=ax.transAxes,
        fontsize=8, va="top")
if good.sum() > 1:  # a negative dihedral lowers -C_l_beta (Eq 58): the point moves left
    row = good & (cases[FRONT] == fronts[0])
    start, end = np.argmax(np.where(row, cases[REAR], -np.inf)), np.argmin(
        np.where(row, cases[REAR], np.inf))
    ax.annotate("", (x[end], y[end] * 1.12), (x[start], y[start] * 1.12),
                arrowprops={"arrowstyle": "->", "color": "gray"})
    ax.text(0.5 * (x[start] + x[end]), y[start] * 1.14, "more negative dihedral", fontsize=8,
            ha="center", color="gray")
ax.set_xlim(0.0, max(minus_clb[-1], np.nanmax(x[good]) * 1.05))  # every point (any aircraft)
ax.set_ylim(0.0, max(np.nanmax(spiral), np.nanmax(y)) * 1.05)
ax.set_xlabel(r"$-C_{l_\beta}$ [-]")
ax.set_ylabel(r"$C_{n_\beta}$ [-]")
ax.set_title(r"Dutch-roll and spiral stability limits in the ($-C_{l_\beta}$, $C_{n_\beta}$) "
             "plane (paper Fig 15)")
ax.grid(alpha=0.3)
ax.legend(fontsize=8, loc="lower right")
save(fig, out)
