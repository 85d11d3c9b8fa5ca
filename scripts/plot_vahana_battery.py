#!/usr/bin/python3
"""The battery-position study (configs/studies/vahana_battery_position.json, or the same study on
another base): against the battery item's x, (a) the static margin with its zero, (b) the neutral
point and the CG envelope in cruise and hover, (c) the trim's lift coefficients and the front
wing's share of the lift (C_L S: both wings at the cruise dynamic pressure), (d) the worst ACAI
over every single rotor failure with the thrust-to-weight the failures need and the sized one.
Prints the battery x at which the static margin is zero (linear between the cases that bracket
it) and the range of the worst-failure ACAI, one finding a line.
Usage: plot_vahana_battery.py STUDY.sqlite|STUDY.csv OUT.png"""
import numpy as np

from plot_common import arguments, load_cases, ok, plt, require, save

X = "mass.items.battery.x_m"

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, X, "wing.static_margin", "wing.neutral_point_x_m", "cg.x_fwd_m", "cg.x_aft_m",
        "trim.front_cl", "trim.rear_cl", "wing.front_area_m2", "wing.rear_area_m2",
        "hover.worst_single_failure_acai", "hover.thrust_to_weight",
        "hover.required_thrust_to_weight")
good = ok(cases)
if not good.any():
    raise SystemExit("error: no case of the study converged")
order = np.argsort(cases[X][good])
c = {k: v[good][order] for k, v in cases.items() if isinstance(v, np.ndarray)}
x = c[X]
margin = c["wing.static_margin"]
front_lift = c["trim.front_cl"] * c["wing.front_area_m2"]
share = front_lift / (front_lift + c["trim.rear_cl"] * c["wing.rear_area_m2"])

fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True)
ax = axes[0, 0]
ax.plot(x, margin, "o-", ms=3)
ax.axhline(0.0, color="k", lw=0.8)
crossing = np.flatnonzero(np.diff(np.sign(margin)) != 0)
zeros = []
for i in crossing:
    zero = x[i] - margin[i] * (x[i + 1] - x[i]) / (margin[i + 1] - margin[i])
    zeros.append(zero)
    ax.axvline(zero, color="tab:red", ls="--", lw=0.8)
    ax.annotate(f"0 at x = {zero:.3f} m", (zero, 0.0), textcoords="offset points",
                xytext=(5, 8), fontsize=8, color="tab:red")
ax.set_ylabel("static margin [-]")
ax.set_title("(a) static margin (Eq 9, aft CG)")

ax = axes[0, 1]
ax.plot(x, c["wing.neutral_point_x_m"], "k-", label="neutral point")
ax.fill_between(x, c["cg.x_fwd_m"], c["cg.x_aft_m"], alpha=0.3, label="CG envelope, cruise")
if "cg.hover_x_fwd_m" in c and "cg.hover_x_aft_m" in c:
    ax.fill_between(x, c["cg.hover_x_fwd_m"], c["cg.hover_x_aft_m"], alpha=0.3,
                    label="CG envelope, hover")
if "wing.cg_limit_fwd_x_m" in c:
    ax.plot(x, c["wing.cg_limit_fwd_x_m"], "--", label="forward CG limit (pitch control)")
ax.set_ylabel("x [m from the nose]")
ax.set_title("(b) neutral point and CG")
ax.legend(fontsize=8)

ax = axes[1, 0]
ax.plot(x, c["trim.front_cl"], label="front C_L")
ax.plot(x, c["trim.rear_cl"], label="rear C_L")
ax.set_ylabel("trim C_L [-]")
twin = ax.twinx()
twin.plot(x, 100 * share, "k--", label="front share of the lift")
twin.set_ylabel("front share of the lift (C_L S) [%]")
ax.set_title("(c) the trim's lift split")
ax.legend(fontsize=8, loc="upper left")
twin.legend(fontsize=8, loc="upper right")
ax.set_xlabel("battery x [m from the nose]")

ax = axes[1, 1]
ax.plot(x, c["hover.worst_single_failure_acai"], "o-", ms=3, label="worst single failure")
if "hover.acai_nominal" in c:
    ax.plot(x, c["hover.acai_nominal"], label="all rotors")
ax.axhline(0.0, color="k", lw=0.8)
ax.set_ylabel("ACAI [N]")
twin = ax.twinx()
twin.plot(x, c["hover.required_thrust_to_weight"], "r--", label="T/W the failures need")
twin.plot(x, c["hover.thrust_to_weight"], "r:", label="T/W sized")
twin.set_ylabel("thrust-to-weight [-]")
ax.set_title("(d) hover controllability (thrust held at the sized T/W)")
ax.legend(fontsize=8, loc="upper left")
twin.legend(fontsize=8, loc="lower right")
ax.set_xlabel("battery x [m from the nose]")
for a in axes.flat:
    a.grid(alpha=0.3)
fig.tight_layout()

print(f"{int(good.sum())} of {len(good)} cases converged; battery x {x[0]:.3f} to {x[-1]:.3f} m")
if zeros:
    print("static margin 0 at battery x = " + ", ".join(f"{z:.3f} m" for z in zeros) +
          f" (margin {margin[0]:.4f} at {x[0]:.3f} m, {margin[-1]:.4f} at {x[-1]:.3f} m)")
else:
    print(f"static margin does not cross 0 ({margin.min():.4f} to {margin.max():.4f})")
acai = c["hover.worst_single_failure_acai"]
verdict = "every case controllable" if acai.min() > 0 else "not controllable somewhere"
print(f"worst single-failure ACAI {acai[0]:.2f} N at {x[0]:.3f} m to {acai[-1]:.2f} N at "
      f"{x[-1]:.3f} m (min {acai.min():.2f} N, {verdict})")
need = c["hover.required_thrust_to_weight"]
print(f"thrust-to-weight the failures need {need[0]:.4f} to {need[-1]:.4f}; sized "
      f"{c['hover.thrust_to_weight'].min():.4f} to {c['hover.thrust_to_weight'].max():.4f}")
print(f"front share of the lift {100 * share[0]:.1f} % to {100 * share[-1]:.1f} %; front C_L "
      f"{c['trim.front_cl'][0]:.3f} to {c['trim.front_cl'][-1]:.3f}, rear "
      f"{c['trim.rear_cl'][0]:.3f} to {c['trim.rear_cl'][-1]:.3f}")
save(fig, out)
