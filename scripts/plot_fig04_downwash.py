#!/usr/bin/python3
"""Paper Fig 4: downwash gradient at the rear wing against the total wing area (Eq 6 for the
front wing's wake, Eq 7 for the propellers, and their sum).
Usage: plot_fig04_downwash.py fig04_downwash_area.sqlite fig04.png"""
from plot_common import arguments, load_cases, ok, plt, require, save

db, out = arguments("STUDY.sqlite OUT.png")
cases = load_cases(db)
require(cases, "wing.total_area_m2", "wing.downwash_gradient_wing", "wing.downwash_gradient")
good = ok(cases)
s = cases["wing.total_area_m2"][good]
fig, ax = plt.subplots(figsize=(6.5, 4.5))
ax.plot(s, cases["wing.downwash_gradient_wing"][good], label="front wing, Eq 6")
if "wing.downwash_gradient_propeller" in cases:
    ax.plot(s, cases["wing.downwash_gradient_propeller"][good], "--", label="propellers, Eq 7")
ax.plot(s, cases["wing.downwash_gradient"][good], "k", label="total")
ax.set_xlabel(r"total wing area $S$ [m$^2$]")
ax.set_ylabel(r"$\partial\epsilon/\partial\alpha$ [-]")
ax.set_title("Downwash gradient against total wing area (paper Fig 4)")
ax.grid(alpha=0.3)
ax.legend()
save(fig, out)
