#!/usr/bin/python3
"""A study of optimisations ("run": "optimize", e.g. configs/studies/wigeon_trade_static_margin.json):
against the one swept input, (a) the optimum's objective, (b, c, ...) each design variable at the
optimum with its bounds. The objective and the design variables are read from
the study's metadata (the base config's optimization section). Prints each case's optimum and the
finite-difference slope of the curve, one line each; cases whose optimisation failed are marked.
Usage: plot_trade_curve.py STUDY.sqlite OUT.png"""
import numpy as np

from plot_common import arguments, load_cases, metadata, ok, plt, require, save

db, out = arguments("STUDY.sqlite OUT.png")
meta = metadata(db)
if meta.get("mode") != "optimize":
    raise SystemExit(f"error: {db} is not a study of optimisations (mode {meta.get('mode')})")
study = meta["study_json"]
section = meta["base_config_json"]["optimization"]
objective = section["objective"]
variables = [dv["name"] for dv in section["design_variables"]]
cases = load_cases(db)
# The swept input's column: neither a case column, nor an output, nor a margin.
recorded = {"case_index", "case_hash", "status", "iterations", "message", "seconds",
            "recorded_at", *study.get("outputs", [])}
swept = [name for name in cases
         if name not in recorded and not name.startswith(("margin:", "holds:"))]
if len(swept) != 1:
    raise SystemExit(f"error: a trade curve needs one swept input; the study has {swept}")
x_name = swept[0]
require(cases, objective, *variables)
good = ok(cases)
if not good.any():
    raise SystemExit("error: no optimisation of the study succeeded")
order = np.argsort(cases[x_name])
x = cases[x_name][order]
f = cases[objective][order]
mask = good[order]

fig, axes = plt.subplots(1, 1 + len(variables), figsize=(4.6 * (1 + len(variables)), 4.2),
                         squeeze=False)
axes = axes[0]
ax = axes[0]
ax.plot(x[mask], f[mask], "o-", ms=4, label="optimum")
if (~mask).any():
    ax.plot(x[~mask], f[~mask], "x", color="tab:red", label="optimisation failed")
ax.set_xlabel(x_name)
ax.set_ylabel(objective)
ax.set_title("(a) the optimum's objective")
ax.legend(fontsize=8)
# One panel per design variable, each on its own scale, its bounds dashed.
for k, dv in enumerate(section["design_variables"]):
    ax = axes[1 + k]
    ax.plot(x[mask], cases[dv["name"]][order][mask], "o-", ms=4)
    for bound in (dv["lower"], dv["upper"]):
        ax.axhline(bound, color="k", ls="--", lw=0.8)
    ax.set_xlabel(x_name)
    ax.set_ylabel(dv["name"])
    ax.set_title(f"({chr(ord('b') + k)}) the optimum's {dv['name']}")
save(fig, out)
for i in range(len(x)):
    slope = ""
    if i + 1 < len(x) and mask[i] and mask[i + 1]:
        slope = f", slope to the next {(f[i + 1] - f[i]) / (x[i + 1] - x[i]):.6g}"
    state = "" if mask[i] else " (optimisation failed)"
    print(f"{x_name} = {x[i]:.6g}: {objective} = {f[i]:.8g}{slope}{state}")
