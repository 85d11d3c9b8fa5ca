#!/usr/bin/python3
"""Paper Fig 26: ACAI against x_cg, with all rotors and with the worst single rotor failure
(the index of the failing rotor is marked where it changes), and one curve per failed rotor
when the study records hover.single_failure_acai[i]. Rotors whose failures give the same curve
(mirror images across the symmetry plane) share one line and one label.
Usage: plot_fig26_acai_cg.py fig26_acai_cg.sqlite fig26.png"""
import numpy as np

from plot_common import arguments, load_cases, ok, plt, require, save

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, "cg.hover_x_aft_m", "hover.acai_nominal", "hover.worst_single_failure_acai")
good = ok(cases)
x = cases["cg.hover_x_aft_m"][good]
fig, ax = plt.subplots(figsize=(8.5, 4.5))
ax.plot(x, cases["hover.acai_nominal"][good], label="all rotors")
# One curve per failed rotor, when the study records the per-failure vector output.
per_rotor = sorted((k for k in cases if k.startswith("hover.single_failure_acai[")),
                   key=lambda k: int(k[k.index("[") + 1:-1]))
curves = []  # [values, [rotor indices]]
for k in per_rotor:
    values = cases[k][good]
    same = next((c for c in curves if np.allclose(c[0], values, rtol=1e-9, atol=1e-9)), None)
    if same is None:
        curves.append([values, [k[k.index("[") + 1:-1]]])
    else:
        same[1].append(k[k.index("[") + 1:-1])
for values, rotors in curves:
    ax.plot(x, values, lw=0.8, alpha=0.7,
            label=f"rotor{'s' if len(rotors) > 1 else ''} {', '.join(rotors)} failed")
worst = cases["hover.worst_single_failure_acai"][good]
ax.plot(x, worst, "--", label="worst single rotor failure")
if "hover.worst_failure_rotor" in cases:
    rotor = cases["hover.worst_failure_rotor"][good]
    changes = np.flatnonzero(np.diff(rotor) != 0) + 1
    for i in np.concatenate(([0], changes)):
        if worst[i] <= 0.0:
            continue  # label the failing rotor only where the aircraft stays controllable
        ax.annotate(f"#{int(rotor[i])}", (x[i], worst[i]), fontsize=7, color="tab:orange")
ax.axhline(0.0, color="k", lw=0.8)
ax.set_xlabel(r"$x_{cg}$ [m from the nose]")
ax.set_ylabel("ACAI [N]")
ax.set_title(r"ACAI against $x_{cg}$ (paper Fig 26)")
ax.grid(alpha=0.3)
ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
save(fig, out)
