#!/usr/bin/python3
"""An uncertainty study (issue 24): the probability that each requirement holds, and all of them
together, with the study's Wilson intervals (top), and the distribution of every margin that
varies over the sample, with 0 (the bound) marked and the share of failed cases noted (below).
Reads the tables `tandem sweep` wrote into the study database.
Usage: plot_uncertainty.py wigeon_uncertainty.sqlite uncertainty.png"""
import math
import sqlite3

import numpy as np

from plot_common import arguments, load_cases, metadata, ok, plt, save

db, out = arguments("STUDY.sqlite OUT.png")
with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as connection:
    try:
        probabilities = connection.execute(
            "SELECT \"constraint\", probability, lower, upper, successes, trials, failed, confidence "
            "FROM probabilities").fetchall()
    except sqlite3.OperationalError:
        raise SystemExit(f"error: {db} has no statistics; run the study to completion first")
    drivers = connection.execute(
        "SELECT \"constraint\", input, rho FROM rank_correlations WHERE rank = 1").fetchall()
top_driver = {c: (i, r) for c, i, r in drivers if r is not None}

# The statistical sample: every case, or Saltelli's A and B cases (k + 2 cases per row).
study = metadata(db)["study_json"]
design = study["design"]
k = len(study.get("uncertain", [])) + len(study.get("inputs", []))
per_row = k + 2 if design.get("sobol_indices", False) else 1
cases = load_cases(db)
sample = (cases["case_index"] % per_row) < 2
good = ok(cases) & sample
failed = int(np.count_nonzero(sample & ~ok(cases)))

margins = []
for name in sorted(c for c in cases if c.startswith("margin:")):
    values = cases[name][good]
    values = values[np.isfinite(values)]
    spread = np.ptp(values) if values.size else 0.0
    # As the study's statistics do: a margin held at its bound scatters by rounding alone.
    if values.size and spread > max(1e-9 * np.max(np.abs(values)), 1e-12):
        margins.append((name[len("margin:"):], values))

columns = 4
rows = max(1, math.ceil(len(margins) / columns))
bars_height = 1.0 + 0.17 * len(probabilities)  # inches: one readable row per requirement
fig = plt.figure(figsize=(13, bars_height + 2.3 * rows))
grid = fig.add_gridspec(rows + 1, columns, height_ratios=[bars_height / 2.3] + [1.0] * rows)
ax = fig.add_subplot(grid[0, :])
names = [p[0] for p in probabilities]
value = np.array([np.nan if p[1] is None else p[1] for p in probabilities])
lower = np.array([np.nan if p[2] is None else p[2] for p in probabilities])
upper = np.array([np.nan if p[3] is None else p[3] for p in probabilities])
y = np.arange(len(names))[::-1]
colours = ["tab:red" if n == "all" else "tab:blue" for n in names]
ax.barh(y, value, color=colours, alpha=0.6)
ax.errorbar(value, y, xerr=[value - lower, upper - value], fmt="none", ecolor="k", capsize=2)
labels = []
for n in names:
    driver = top_driver.get(n)
    labels.append(n if driver is None else f"{n}  [{driver[0]} {driver[1]:+.2f}]")
ax.set_yticks(y)
ax.set_yticklabels(labels, fontsize=7)
ax.set_xlim(0.0, 1.02)
confidence = probabilities[0][7] if probabilities else 0.95
ax.set_xlabel(f"P(requirement holds), {100 * confidence:.0f} % Wilson interval; "
              f"{failed} of {int(np.count_nonzero(sample))} cases failed (not shown to hold); "
              "[top input by Spearman rho]", fontsize=9)
ax.grid(axis="x", alpha=0.3)
for i, (name, values) in enumerate(margins):
    a = fig.add_subplot(grid[1 + i // columns, i % columns])
    a.hist(values, bins=30, color="tab:blue", alpha=0.7)
    a.axvline(0.0, color="tab:red", lw=1.0)
    a.set_title(name, fontsize=8)
    a.tick_params(labelsize=7)
fig.suptitle(f"{metadata(db)['study_file'].split('/')[-1]}: requirement probabilities and margin "
             "distributions", fontsize=10)
save(fig, out)
