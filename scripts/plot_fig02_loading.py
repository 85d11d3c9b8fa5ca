#!/usr/bin/python3
"""Paper Fig 2: the loading diagram (CG x against mass for each loading order) from a converge
result JSON (tandem converge configs/wigeon.json -o result.json): the outputs
cg.loading.<order>.x_m and cg.loading.<order>.mass_kg.
Usage: plot_fig02_loading.py result.json fig02.png"""
import json

from plot_common import arguments, plt, save

result_path, out = arguments("RESULT.json OUT.png")
with open(result_path) as f:
    outputs = json.load(f)["outputs"]
orders = sorted({k[len("cg.loading."):-len(".x_m")] for k in outputs
                 if k.startswith("cg.loading.") and k.endswith(".x_m")})
if not orders:
    raise SystemExit("error: the result has no cg.loading.<order>.x_m outputs")
fig, ax = plt.subplots(figsize=(6.5, 4.8))
for order in orders:
    x = outputs[f"cg.loading.{order}.x_m"]
    m = outputs[f"cg.loading.{order}.mass_kg"]
    ax.plot(x, m, "o-", label=order.replace("_", " "))
for name, style in (("cg.x_fwd_m", "--"), ("cg.x_aft_m", ":")):
    if name in outputs:
        ax.axvline(outputs[name], color="gray", ls=style, label=name)
ax.set_xlabel(r"$x_{cg}$ [m from the nose]")
ax.set_ylabel("mass [kg]")
ax.set_title("Loading diagram (paper Fig 2)")
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
save(fig, out)
