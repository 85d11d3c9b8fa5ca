#!/usr/bin/python3
"""Paper Fig 27: ACAI against the rotor torque coefficient k_mu, all rotors and the worst single
failure.
Usage: plot_fig27_acai_k_mu.py fig27_acai_k_mu.sqlite fig27.png"""
from plot_common import arguments, load_cases, ok, plt, require, save

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, "hover.torque_coefficient_m", "hover.acai_nominal",
        "hover.worst_single_failure_acai")
good = ok(cases)
k = cases["hover.torque_coefficient_m"][good]
fig, ax = plt.subplots(figsize=(6.5, 4.5))
ax.plot(k, cases["hover.acai_nominal"][good], label="all rotors")
ax.plot(k, cases["hover.worst_single_failure_acai"][good], "--",
        label="worst single rotor failure")
ax.axvline(0.1, color="gray", ls=":", label=r"paper's $k_\mu$ = 0.1")
ax.set_xlabel(r"$k_\mu$ [m]")
ax.set_ylabel("ACAI [N]")
ax.set_title(r"ACAI against $k_\mu$ (paper Fig 27)")
ax.grid(alpha=0.3)
ax.legend()
save(fig, out)
