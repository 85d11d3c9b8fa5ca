#!/usr/bin/python3
"""Paper Fig 2: the loading diagram (CG x against mass for each boarding order).

From a converge or eval result JSON (tandem converge configs/wigeon.json -o result.json, or
tandem eval cg_excursion configs/eval/cg_excursion.json > result.json): the outputs
cg.loading.<order>.x_m and cg.loading.<order>.mass_kg, with the envelope cg.x_fwd_m / cg.x_aft_m.

From the loading study (tandem sweep configs/studies/fig02_loading.json, its SQLite database or
CSV export): the envelope ends against the swept input, and the loading diagrams of the first,
middle and last case (the same outputs, one column per loading state: cg.loading.<order>.x_m[i]).
Usage: plot_fig02_loading.py RESULT.json|STUDY.sqlite|STUDY.csv OUT.png"""
import json

from plot_common import arguments, load_cases, ok, plt, require, save

source, out = arguments("RESULT.json|STUDY.sqlite OUT.png")


def orders_of(names):
    return sorted({k[len("cg.loading."):k.index(".x_m")] for k in names
                   if k.startswith("cg.loading.") and ".x_m" in k})


def plot_diagram(ax, x_of, m_of, orders, label_suffix=""):
    for order in orders:
        ax.plot(x_of(order), m_of(order), "o-", ms=3,
                label=order.replace("_", " ") + label_suffix)


if source.endswith(".json"):
    with open(source) as f:
        outputs = json.load(f)["outputs"]
    orders = orders_of(outputs)
    if not orders:
        raise SystemExit("error: the result has no cg.loading.<order>.x_m outputs")
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    plot_diagram(ax, lambda o: outputs[f"cg.loading.{o}.x_m"],
                 lambda o: outputs[f"cg.loading.{o}.mass_kg"], orders)
    for name, style in (("cg.x_fwd_m", "--"), ("cg.x_aft_m", ":")):
        if name in outputs:
            ax.axvline(outputs[name], color="gray", ls=style, label=name)
    ax.set_xlabel(r"$x_{cg}$ [m from the nose]")
    ax.set_ylabel("mass [kg]")
    ax.set_title("Loading diagram (paper Fig 2)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out)
    raise SystemExit(0)

cases = load_cases(source)
require(cases, "cg.x_fwd_m", "cg.x_aft_m")
good = ok(cases)
orders = orders_of(cases)
outputs = {"cg.", "case_index", "case_hash", "status", "iterations", "message", "seconds",
           "recorded_at"}
swept = [k for k in cases if not any(k.startswith(p) for p in outputs)]
if len(swept) != 1:
    raise SystemExit(f"error: expected one swept input, found {', '.join(swept) or 'none'}")
x = cases[swept[0]][good]
fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.6))
left.plot(x, cases["cg.x_fwd_m"][good], label="cg.x_fwd_m")
left.plot(x, cases["cg.x_aft_m"][good], label="cg.x_aft_m")
left.fill_between(x, cases["cg.x_fwd_m"][good], cases["cg.x_aft_m"][good], alpha=0.15)
left.set_xlabel(swept[0] + " [m]")
left.set_ylabel(r"$x_{cg}$ [m from the nose]")
left.set_title("CG envelope against " + swept[0].split(".")[-2])
left.grid(alpha=0.3)
left.legend(fontsize=8)
indices = [i for i, g in enumerate(good) if g]
for i in sorted({indices[0], indices[len(indices) // 2], indices[-1]}):
    size = sum(1 for k in cases if k.startswith(f"cg.loading.{orders[0]}.x_m["))
    plot_diagram(right,
                 lambda o: [cases[f"cg.loading.{o}.x_m[{s}]"][i] for s in range(size)],
                 lambda o: [cases[f"cg.loading.{o}.mass_kg[{s}]"][i] for s in range(size)],
                 orders, f", {swept[0].split('.')[-2]} {cases[swept[0]][i]:.2f} m")
right.set_xlabel(r"$x_{cg}$ [m from the nose]")
right.set_ylabel("mass [kg]")
right.set_title("Loading diagrams (paper Fig 2)")
right.grid(alpha=0.3)
right.legend(fontsize=7)
save(fig, out)
