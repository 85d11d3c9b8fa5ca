#!/usr/bin/python3
"""Shared helpers of the plot scripts: read a study's cases from its SQLite database (or its CSV
export) into numpy arrays by column name, read its metadata, and save a figure."""
import csv
import json
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load_cases(path):
    """Every case as {column: numpy array}, in case order. Text columns (status, message) stay
    lists of strings; NULL (a failed case's outputs) becomes NaN."""
    if path.endswith(".csv"):
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        header, rows = rows[0], rows[1:]
        columns = {name: [row[i] for row in rows] for i, name in enumerate(header)}
    else:
        with sqlite3.connect(f"file:{path}?mode=ro", uri=True) as db:
            cursor = db.execute("SELECT * FROM cases ORDER BY case_index")
            header = [d[0] for d in cursor.description]
            rows = cursor.fetchall()
        columns = {name: [row[i] for row in rows] for i, name in enumerate(header)}
    out = {}
    for name, values in columns.items():
        try:
            out[name] = np.array(
                [np.nan if v is None or v == "" else float(v) for v in values])
        except ValueError:
            out[name] = list(values)
    return out


def metadata(path):
    """The study's metadata table as a dict (SQLite only); JSON values are parsed."""
    with sqlite3.connect(f"file:{path}?mode=ro", uri=True) as db:
        meta = dict(db.execute("SELECT key, value FROM metadata").fetchall())
    for key in ("study_json", "base_config_json"):
        if key in meta:
            meta[key] = json.loads(meta[key])
    return meta


def require(cases, *names):
    missing = [n for n in names if n not in cases]
    if missing:
        sys.exit(f"error: the study has no column {', '.join(missing)}; "
                 f"columns: {', '.join(sorted(cases))}")


def on_grid(cases, mask, x_name, y_name, values):
    """`values` (one per case) on the (x, y) grid of a full-factorial study: z[row of y, column of
    x], NaN where no case in `mask` lies. Returns the grid's x values, y values and z."""
    xs, ys = np.unique(cases[x_name][mask]), np.unique(cases[y_name][mask])
    z = np.full((len(ys), len(xs)), np.nan)
    z[np.searchsorted(ys, cases[y_name][mask]), np.searchsorted(xs, cases[x_name][mask])] = \
        values[mask]
    return xs, ys, z


def ok(cases):
    """Mask of the cases that converged or evaluated."""
    return np.array([s in ("converged", "evaluated") for s in cases["status"]])


def arguments(usage, count=2):
    if len(sys.argv) != count + 1:
        sys.exit(f"usage: {sys.argv[0]} {usage}")
    return sys.argv[1:]


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    print(f"wrote {path}")
