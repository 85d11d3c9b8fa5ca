#!/usr/bin/env python3
"""A small trade study through the Python module: the Wigeon's MTOM and cruise induced drag over
S_rear/S_fwd and AR_fwd (paper Fig 6 plane), with the static-stability and pitch-controllability
boundaries, drawn with matplotlib.

One Problem is assembled once from configs/wigeon.json (the controller tuning left out: it is no
requirement of this plane); evaluate_many converges every design of the grid on --jobs threads and
returns numpy arrays of the outputs and margins, which go straight into a pandas DataFrame and the
contour plot.

    PYTHONPATH=build/python /usr/bin/python3 scripts/example_trade_study.py --output trade_study.png
"""

import argparse
import pathlib
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import tandem  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
AREA, ASPECT = "wing.area_ratio", "wing.front_aspect_ratio"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--config", default=str(ROOT / "configs/wigeon.json"))
    parser.add_argument("--count", type=int, default=21, help="grid points per axis")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--output", default="trade_study.png")
    parser.add_argument("--csv", help="also write the designs as CSV here")
    arguments = parser.parse_args()

    problem = tandem.Problem(arguments.config, without=["cruise_control"])
    area = np.linspace(0.7, 1.4, arguments.count)
    aspect = np.linspace(5.0, 9.0, arguments.count)
    grid_area, grid_aspect = np.meshgrid(area, aspect)
    x = np.column_stack([grid_area.ravel(), grid_aspect.ravel()])
    outputs = ["mass.mtom_kg", "wing.cruise_induced_drag_coefficient", "wing.static_margin"]
    constraints = ["wing.static_stability", "wing.pitch_controllability"]
    start = time.perf_counter()
    batch = problem.evaluate_many(x, [AREA, ASPECT], outputs, constraints, jobs=arguments.jobs)
    seconds = time.perf_counter() - start
    frame = batch.to_frame()
    if arguments.csv:
        frame.to_csv(arguments.csv, index=False)
    print(f"{len(batch)} designs in {seconds:.2f} s on {arguments.jobs} thread(s), "
          f"{int(batch.converged.sum())} converged")

    shape = grid_area.shape
    mtom = np.where(batch.converged, batch.outputs[:, 0], np.nan).reshape(shape)
    drag = np.where(batch.converged, batch.outputs[:, 1], np.nan).reshape(shape)
    figure, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, values, title, unit in [(axes[0], mtom, "MTOM", "kg"),
                                    (axes[1], drag * 1e4, "cruise induced drag coefficient", "x 1e-4")]:
        filled = ax.contourf(grid_area, grid_aspect, values, levels=14, cmap="viridis")
        figure.colorbar(filled, ax=ax, label=f"{title} [{unit}]")
        for j, (name, colour) in enumerate(zip(constraints, ["white", "tab:red"])):
            margin = batch.margins[:, j].reshape(shape)
            ax.contour(grid_area, grid_aspect, margin, levels=[0.0], colors=colour, linewidths=2)
            lowest = np.nanmin(margin)
            if lowest < 0.0:
                ax.contourf(grid_area, grid_aspect, margin, levels=[lowest - 1.0, 0.0],
                            colors="none", hatches=["//"])
            ax.plot([], [], color=colour, label=f"{name} = 0 (hatched: violated)")
        ax.plot(1.0, 6.8, "k*", markersize=12, label="Wigeon design point")
        ax.set_xlabel("S_rear / S_fwd [-]")
        ax.set_title(title)
    axes[0].set_ylabel("AR_fwd [-]")
    axes[0].legend(loc="lower left", fontsize=7)
    figure.suptitle(f"Trade study of {problem.name}: {len(batch)} converged designs "
                    "(tandem Python module)")
    figure.tight_layout()
    figure.savefig(arguments.output, dpi=110)
    print(f"figure: {arguments.output}")
    feasible = frame[(frame["holds:wing.static_stability"]) & (frame["holds:wing.pitch_controllability"])
                     & (frame["status"] == "converged")]
    best = feasible.loc[feasible["wing.cruise_induced_drag_coefficient"].idxmin()]
    print(f"lowest induced drag on the grid that holds both: S_rear/S_fwd {best[AREA]:.3f}, "
          f"AR_fwd {best[ASPECT]:.2f}, C_Di {best['wing.cruise_induced_drag_coefficient']:.6f}, "
          f"MTOM {best['mass.mtom_kg']:.1f} kg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
