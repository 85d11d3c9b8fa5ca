#!/usr/bin/python3
"""Paper Fig 26: ACAI against x_cg, with all rotors and with the worst single rotor failure
(the index of the failing rotor is marked where it changes), and one curve per failed rotor
when the study records hover.single_failure_acai[i].
Usage: plot_fig26_acai_cg.py fig26_acai_cg.sqlite fig26.png"""
import numpy as np

from plot_common import arguments, load_cases, ok, plt, require, save

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, "cg.x_aft_m", "hover.acai_nominal", "hover.worst_single_failure_acai")
good = ok(cases)
x = cases["cg.x_aft_m"][good]
fig, ax = plt.subplots(figsize=(6.5, 4.5))
ax.plot(x, cases["hover.acai_nominal"][good], label="all rotors")
# One curve per failed rotor when the study records a per-failure vector output (the hover
# discipline does not produce one yet; then only the worst failure is drawn).
per_rotor = sorted((k for k in cases if k.startswith("hover.single_failure_acai[")),
                   key=lambda k: int(k[k.index("[") + 1:-1]))
for k in per_rotor:
    ax.plot(x, cases[k][good], lw=0.7, alpha=0.6, label=f"rotor {k[k.index('[') + 1:-1]} failed")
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
ax.legend(fontsize=7 if per_rotor else 10)
save(fig, out)
