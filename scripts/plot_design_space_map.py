#!/usr/bin/python3
"""The coupled design-space map (issue 25): on the plane of a two-input grid study of full
convergences (configs/studies/design_space_map.json: S_rear/S_fwd and AR_fwd), each constraint's
zero-margin contour, labelled; the feasible region (every constraint holds), shaded; the cases
that did not converge, marked with their status; the design point and an optimum; and beside it a
panel naming the requirement that binds on each side of the feasible region.

Usage: plot_design_space_map.py STUDY.sqlite OUT.png [--design RESULT.json]
                                [--optimum OPTIMIZE.json] [--verify]
  --design    a `tandem converge -o` result: its values of the two inputs are the design point
  --optimum   a `tandem optimize -o` result: its optimum, drawn when it varies the same inputs
  --verify    also check the map: every contour point lies on a grid edge between two cases of
              opposite margin sign, and the design point and the optimum lie where their own
              convergences say (feasible inside, an optimum with an active constraint on the
              boundary); exit 1 when a check fails

Refined cases (`design/refine` in the study: bisections between neighbouring designs that disagree
on a requirement) are drawn as dots, and then every contour is interpolated on the triangulation
of all converged cases, grid and refined, so it follows the bisected boundary."""
import argparse
import json
import sys

import matplotlib.tri as mtri
import numpy as np

from plot_common import load_cases, metadata, ok, plt, require, save

SIDES = {(-1, 0): "low {x}", (1, 0): "high {x}", (0, -1): "low {y}", (0, 1): "high {y}"}


def parse():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("database")
    parser.add_argument("out")
    parser.add_argument("--design")
    parser.add_argument("--optimum")
    parser.add_argument("--verify", action="store_true")
    return parser.parse_args()


def grid_inputs(db):
    """The study's two input names and each one's grid levels (a refined case adds values that are
    not levels)."""
    inputs = metadata(db)["study_json"]["inputs"]
    if len(inputs) != 2 or any("linspace" not in i and "values" not in i for i in inputs):
        sys.exit("error: the map needs a grid study of exactly two inputs")
    levels = []
    for i in inputs:
        if "values" in i:
            levels.append(np.array(sorted(i["values"]), dtype=float))
        else:
            s = i["linspace"]
            levels.append(np.linspace(s["from"], s["to"], s["count"]))
    return [i["name"] for i in inputs], levels


def nearest_level(levels, values):
    """Index of the nearest level of each value, and whether it is that level (to 1e-9 of the
    range); refined cases lie between levels."""
    index = np.abs(values[:, None] - levels[None, :]).argmin(axis=1)
    return index, np.abs(levels[index] - values) <= 1e-9 * (levels[-1] - levels[0])


def on_levels(cases, mask, x_name, y_name, xs, ys, values):
    """values of the cases in `mask` that sit on the grid levels, as z[row of y, column of x]."""
    z = np.full((len(ys), len(xs)), np.nan)
    ix, on_x = nearest_level(xs, cases[x_name])
    iy, on_y = nearest_level(ys, cases[y_name])
    keep = mask & on_x & on_y
    z[iy[keep], ix[keep]] = values[keep]
    return z


def constraint_names(cases):
    return sorted(c[len("margin:"):] for c in cases if c.startswith("margin:"))


def binding_sides(feasible, violated, names, x_label, y_label):
    """For each side of the feasible region, the constraints violated just across its edge,
    with the number of grid edges where each binds: {side: [(name, count), ...]}."""
    sides = {}
    rows, cols = feasible.shape
    for (dx, dy), label in SIDES.items():
        counts = {}
        for r in range(rows):
            for c in range(cols):
                r2, c2 = r + dy, c + dx
                if not (0 <= r2 < rows and 0 <= c2 < cols):
                    continue
                if feasible[r, c] and not feasible[r2, c2]:
                    for name in names:
                        if violated[name][r2, c2]:
                            counts[name] = counts.get(name, 0) + 1
        if counts:
            side = label.format(x=x_label, y=y_label)
            sides[side] = sorted(counts.items(), key=lambda item: -item[1])
    return sides


def check_contour(segments, xs, ys, z):
    """Every vertex of a zero contour on a grid edge whose two cases have opposite signs (or one
    on zero). Returns the number of vertices checked and the failures."""
    failures, checked = [], 0
    for segment in segments:
        for x, y in segment:
            checked += 1
            ix = np.flatnonzero(np.isclose(xs, x, rtol=0, atol=1e-9 * (xs[-1] - xs[0])))
            iy = np.flatnonzero(np.isclose(ys, y, rtol=0, atol=1e-9 * (ys[-1] - ys[0])))
            if len(ix):  # on a vertical edge x = xs[i], y between two levels
                j = np.clip(np.searchsorted(ys, y) - 1, 0, len(ys) - 2)
                a, b = z[j, ix[0]], z[j + 1, ix[0]]
            elif len(iy):
                j = np.clip(np.searchsorted(xs, x) - 1, 0, len(xs) - 2)
                a, b = z[iy[0], j], z[iy[0], j + 1]
            else:
                failures.append((x, y, "not on a grid edge"))
                continue
            if not (a * b <= 0.0 or (a >= 0.0) != (b >= 0.0)):
                failures.append((x, y, f"margins {a:.3g} and {b:.3g} have the same sign"))
    return checked, failures


def check_tri_contour(segments, tri, z):
    """Every vertex of a zero contour on a triangulation edge whose two cases have opposite signs
    (or one on zero). Returns the number of vertices checked and the failures."""
    failures, checked = [], 0
    edges = tri.edges
    p, q = np.column_stack([tri.x, tri.y])[edges[:, 0]], np.column_stack([tri.x, tri.y])[edges[:, 1]]
    a, b = z[edges[:, 0]], z[edges[:, 1]]
    scale = np.array([np.ptp(tri.x), np.ptp(tri.y)])
    for segment in segments:
        for vertex in segment:
            checked += 1
            d, v = (q - p) / scale, (vertex - p) / scale
            t = np.clip(np.sum(v * d, axis=1) / np.maximum(np.sum(d * d, axis=1), 1e-300), 0, 1)
            distance = np.linalg.norm(v - t[:, None] * d, axis=1)
            on = distance <= 1e-9
            opposite = (a * b <= 0.0) | ((a >= 0.0) != (b >= 0.0))
            if not np.any(on & opposite):
                failures.append((vertex[0], vertex[1], "not on an edge between cases of opposite "
                                 "margin sign"))
    return checked, failures


def cell_classes(feasible_grid, xs, ys, point):
    """Feasibility of the four grid cases around a point (those that exist)."""
    i = np.clip(np.searchsorted(xs, point[0]) - 1, 0, len(xs) - 2)
    j = np.clip(np.searchsorted(ys, point[1]) - 1, 0, len(ys) - 2)
    return {bool(feasible_grid[jj, ii]) for ii in (i, i + 1) for jj in (j, j + 1)}


def main():
    args = parse()
    cases = load_cases(args.database)
    (x_name, y_name), (xs, ys) = grid_inputs(args.database)
    require(cases, x_name, y_name, "status")
    names = constraint_names(cases)
    good = ok(cases)
    holds = {n: on_levels(cases, good, x_name, y_name, xs, ys, cases["holds:" + n]) for n in names}
    margins = {n: on_levels(cases, good, x_name, y_name, xs, ys, cases["margin:" + n])
               for n in names}
    converged = on_levels(cases, np.ones(len(good), bool), x_name, y_name, xs, ys,
                          good.astype(float))
    feasible = np.ones_like(converged, dtype=bool) & (converged == 1.0)
    for n in names:
        feasible &= holds[n] == 1.0
    violated = {n: (holds[n] == 0.0) for n in names}
    # A constraint drawn is one that holds somewhere and fails somewhere. Where a sizing rule
    # meets it (margin 0 wherever it holds), its boundary is the edge of the violated cases, so
    # its holds flag is contoured at 1/2; otherwise its margin at 0.
    active = [n for n in names
              if np.nanmin(margins[n]) < 0.0 and np.nanmax(holds[n]) == 1.0]
    sized = {n: not np.nanmax(margins[n]) > 0.0 for n in active}

    refined = np.array([not (np.any(np.isclose(xs, x)) and np.any(np.isclose(ys, y)))
                        for x, y in zip(cases[x_name], cases[y_name])])
    # With refined cases the contours run on the triangulation of every converged case.
    tri = mtri.Triangulation(cases[x_name][good], cases[y_name][good]) if refined.any() else None

    fig, (ax, panel) = plt.subplots(1, 2, figsize=(12, 6), gridspec_kw={"width_ratios": [3, 1.3]})
    ax.contourf(xs, ys, feasible.astype(float), levels=[0.5, 1.5], colors=["#b8e6b8"])
    colours = plt.cm.tab10(np.linspace(0, 1, 10))
    failures = []
    checked = 0
    for k, n in enumerate(active):
        field, level = (holds[n], 0.5) if sized[n] else (margins[n], 0.0)
        if tri is not None:
            column = cases[("holds:" if sized[n] else "margin:") + n][good]
            cs = ax.tricontour(tri, column, levels=[level], colors=[colours[k % 10]],
                               linewidths=1.8)
        else:
            cs = ax.contour(xs, ys, field, levels=[level], colors=[colours[k % 10]],
                            linewidths=1.8)
        ax.plot([], [], color=colours[k % 10],
                label=f"{n}: " + ("edge of the violated designs" if sized[n] else "margin 0"))
        segments = cs.allsegs[0]
        longest = max(segments, key=len) if segments else None
        if longest is not None and len(longest):
            x0, y0 = longest[(k + 1) * len(longest) // (len(active) + 1)]
            ax.annotate(n.split(".", 1)[1], (x0, y0), fontsize=7, color=colours[k % 10])
        if args.verify:
            n_checked, bad = (check_tri_contour(segments, tri, cases["margin:" + n][good])
                              if tri is not None else
                              check_contour(segments, xs, ys, margins[n]))
            checked += n_checked
            failures += [f"{n}: ({x:.6g}, {y:.6g}) {why}" for x, y, why in bad]
    statuses = sorted({s for s, g in zip(cases["status"], good) if not g})
    for k, status in enumerate(statuses):
        mask = np.array([s == status for s in cases["status"]])
        ax.plot(cases[x_name][mask], cases[y_name][mask], "kx^sd"[k % 5], markersize=4,
                linestyle="none", label=f"not converged: {status} ({mask.sum()})")
    if refined.any():
        ax.plot(cases[x_name][refined], cases[y_name][refined], ".", color="0.3", markersize=2,
                label=f"refined cases ({refined.sum()})")

    points = []
    if args.design:
        with open(args.design) as f:
            result = json.load(f)
        point = (result["outputs"][x_name], result["outputs"][y_name])
        ax.plot(*point, "r*", markersize=14, label=f"design point ({point[0]:.4g}, {point[1]:.4g})")
        points.append(("design point", point, result["all_constraints_hold"], False))
    if args.optimum:
        with open(args.optimum) as f:
            optimum = json.load(f)
        values = {v["name"]: v["value"] for v in optimum["design_variables"]}
        if x_name in values and y_name in values:
            point = (values[x_name], values[y_name])
            ax.plot(*point, "bP", markersize=11,
                    label=f"optimum ({point[0]:.4g}, {point[1]:.4g})")
            on_bound = any(abs(c["margin"]) <= optimum.get("constraint_tolerance", 1e-6)
                           for c in optimum["constraints"])
            points.append(("optimum", point, optimum["optimum_feasible"], on_bound))
    ax.set_xlabel(x_name)
    ax.set_ylabel(y_name)
    ax.set_xlim(xs[0], xs[-1])
    ax.set_ylim(ys[0], ys[-1])
    ax.set_title(f"feasible (green): {int(feasible.sum())} of {feasible.size} grid designs")
    ax.legend(loc="lower right", fontsize=7)

    sides = binding_sides(feasible, violated, names, x_name, y_name)
    lines = ["binding across the edge", "of the feasible region", ""]
    for side, counts in sides.items():
        lines.append(side + ":")
        lines += [f"  {n} ({c})" for n, c in counts[:3]]
    panel.axis("off")
    panel.text(0.0, 1.0, "\n".join(lines), va="top", family="monospace", fontsize=8)
    save(fig, args.out)
    for side, counts in sides.items():
        print(f"binding, {side}: " + ", ".join(f"{n} ({c} edges)" for n, c in counts))

    if args.verify:
        for label, point, holds_all, on_bound in points:
            around = cell_classes(feasible, xs, ys, point)
            if holds_all and not on_bound and around == {False}:
                failures.append(f"the {label} holds every constraint but lies among infeasible "
                                "designs")
            if not holds_all and around == {True}:
                failures.append(f"the {label} violates a constraint but lies among feasible "
                                "designs")
            if on_bound and len(around) != 2 and around != {True}:
                failures.append(f"the {label} has an active constraint but is not on the "
                                "boundary")
        print(f"verify: {checked} contour points checked, {len(points)} points placed, "
              f"{len(failures)} failures")
        for failure in failures:
            print("  " + failure)
        return 1 if failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
