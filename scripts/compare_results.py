#!/usr/bin/env python3
"""Runs every shipped config with one tandem binary and compares the results of two binaries.

    compare_results.py capture --tandem BIN --out DIR [--skip-slow]
    compare_results.py compare BASE_DIR NEW_DIR

`capture` writes, for each shipped config, what the command prints or records:
  - configs/*.json: `converge -o` (and `optimize -o` for a config with an "optimization" section);
  - configs/eval/*.json: `eval DISCIPLINE` (the discipline is the longest registry name that
    starts the file name);
  - configs/studies/*.json: `sweep --csv` into a temporary database, the timing column dropped.
  --skip-slow leaves out the studies that take minutes (the uncertainty study, 2700 designs).

`compare` says, per file, whether the two captures are identical. Two differences are allowed
and reported separately (issue 20): an infinite margin written as a sentinel (999, 1e12) in one
and as the new representation in the other, and numbers that differ by at most 1e-15 relative
(one degree conversion instead of several). A result JSON is compared value by value, and a
constraint's margin (value - bound) relative to the larger of its value and bound, the numbers it
is the difference of. Anything else is a difference, and the exit status
is 1.
"""
import argparse
import csv
import io
import json
import math
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SLOW_STUDIES = {"wigeon_uncertainty"}
TIMING_COLUMNS = {"seconds", "recorded_at"}
REL_TOL = 1e-15
SENTINELS = {999.0, 1e12, -999.0, -1e12}


def disciplines(tandem):
    listing = subprocess.run([tandem, "list"], capture_output=True, text=True, check=True).stdout
    return [line.split(":")[0] for line in listing.splitlines()
            if line and not line.startswith(" ") and ":" in line and " " not in line.split(":")[0]]


def run(cmd, cwd):
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    return done.returncode, done.stdout


def capture(tandem, out, skip_slow):
    tandem = str(pathlib.Path(tandem).resolve())
    out.mkdir(parents=True, exist_ok=True)
    names = sorted(disciplines(tandem), key=len, reverse=True)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        for config in sorted((ROOT / "configs").glob("*.json")):
            document = json.loads(config.read_text())
            result = tmp / "result.json"
            command = "optimize" if "optimization" in document and "optimize" in config.stem else "converge"
            code, _ = run([tandem, command, str(config), "-o", str(result)], ROOT)
            text = result.read_text() if result.exists() else ""
            (out / f"{command}_{config.stem}.json").write_text(f"exit {code}\n{text}")
            result.unlink(missing_ok=True)
        for config in sorted((ROOT / "configs" / "eval").glob("*.json")):
            name = next(n for n in names if config.stem.startswith(n))
            code, text = run([tandem, "eval", name, str(config)], ROOT)
            (out / f"eval_{config.stem}.json").write_text(f"exit {code}\n{text}")
        for study in sorted((ROOT / "configs" / "studies").glob("*.json")):
            if skip_slow and study.stem in SLOW_STUDIES:
                continue
            db, table = tmp / f"{study.stem}.sqlite", tmp / f"{study.stem}.csv"
            code, _ = run([tandem, "sweep", str(study), "--db", str(db), "--csv", str(table),
                           "--progress", "none"], ROOT)
            rows = list(csv.reader(io.StringIO(table.read_text()))) if table.exists() else []
            keep = [i for i, h in enumerate(rows[0]) if h not in TIMING_COLUMNS] if rows else []
            text = "\n".join(",".join(row[i] for i in keep) for row in rows)
            (out / f"sweep_{study.stem}.csv").write_text(f"exit {code}\n{text}\n")
            print(f"captured {study.stem}", file=sys.stderr)


def numbers_close(a, b):
    try:
        x, y = float(a), float(b)
    except ValueError:
        return None
    if x == y:
        return "same"
    if math.isfinite(x) and math.isfinite(y) and abs(x - y) <= REL_TOL * max(abs(x), abs(y)):
        return "rounding"
    if x in SENTINELS or y in SENTINELS or not math.isfinite(x) or not math.isfinite(y):
        return "infinite"
    return None


def compare_json(ta, tb):
    """A result JSON compared value by value: numbers within REL_TOL relative, a constraint's
    margin (value - bound) within REL_TOL of the larger of its value and bound, whose difference
    it is. None when the captures are not result JSON."""
    try:
        ea, ja = ta.split("\n", 1)
        eb, jb = tb.split("\n", 1)
        da, db = json.loads(ja), json.loads(jb)
    except (ValueError, json.JSONDecodeError):
        return None
    if ea != eb:
        return False, 0, 0.0, f"{ea} -> {eb}"
    state = {"rounding": 0, "worst": 0.0}

    def close(x, y, scale, where):
        if x == y:
            return None
        if isinstance(x, (int, float)) and isinstance(y, (int, float)) and not isinstance(x, bool):
            if math.isfinite(x) and math.isfinite(y) and abs(x - y) <= REL_TOL * scale:
                state["rounding"] += 1
                state["worst"] = max(state["worst"], abs(x - y) / scale)
                return None
        return f"{where}: {x!r} -> {y!r}"

    def walk(x, y, where):
        if isinstance(x, dict) and isinstance(y, dict):
            if x.keys() != y.keys():
                return f"{where}: keys differ"
            if {"margin", "value"} <= x.keys():
                bounds = [abs(v) for v in (x.get("lower"), x.get("upper"), x["value"])
                          if isinstance(v, (int, float)) and math.isfinite(v)]
                scale = max(bounds + [abs(x["margin"])]) or 1.0
                bad = close(x["margin"], y["margin"], scale, where + "/margin")
                if bad:
                    return bad
                x = {k: v for k, v in x.items() if k != "margin"}
                y = {k: v for k, v in y.items() if k != "margin"}
            for k in x:
                bad = walk(x[k], y[k], f"{where}/{k}")
                if bad:
                    return bad
            return None
        if isinstance(x, list) and isinstance(y, list):
            if len(x) != len(y):
                return f"{where}: lengths differ"
            for i, (u, v) in enumerate(zip(x, y)):
                bad = walk(u, v, f"{where}/{i}")
                if bad:
                    return bad
            return None
        scale = max(abs(x), abs(y)) if isinstance(x, (int, float)) and isinstance(y, (int, float)) else 1.0
        return close(x, y, scale or 1.0, where)

    where = walk(da, db, "")
    return where is None, state["rounding"], state["worst"], where


def tokens(text):
    """Splits a capture into number and non-number tokens, so numbers compare as numbers."""
    out, word = [], ""
    for ch in text:
        if ch in ',:[]{}\n "':
            if word:
                out.append(word)
            out.append(ch)
            word = ""
        else:
            word += ch
    if word:
        out.append(word)
    return out


def compare(base, new):
    failures = 0
    for a in sorted(base.iterdir()):
        b = new / a.name
        if not b.exists() and a.stem.removeprefix("sweep_") in SLOW_STUDIES:
            print(f"skipped {a.name} (not captured: --skip-slow)")
            continue
        if not b.exists():
            print(f"MISSING {a.name}")
            failures += 1
            continue
        ta, tb = a.read_text(), b.read_text()
        if ta == tb:
            print(f"identical {a.name}")
            continue
        structured = compare_json(ta, tb)
        if structured is not None:
            ok, rounding, worst, where = structured
            if ok:
                print(f"equivalent {a.name}: {rounding} numbers within {worst:.1e} relative "
                      f"(a constraint margin relative to its value and bound)")
            else:
                print(f"  {a.name}: {where}")
                print(f"DIFFERENT {a.name}")
                failures += 1
            continue
        xa, xb = tokens(ta), tokens(tb)
        kinds = {"rounding": 0, "infinite": 0}
        worst = 0.0
        bad = len(xa) != len(xb)
        for u, v in zip(xa, xb):
            if u == v:
                continue
            kind = numbers_close(u, v)
            if kind in kinds:
                kinds[kind] += 1
                if kind == "rounding":
                    worst = max(worst, abs(float(u) - float(v)) / max(abs(float(u)), abs(float(v))))
            else:
                bad = True
                print(f"  {a.name}: {u!r} -> {v!r}")
                break
        if bad:
            print(f"DIFFERENT {a.name}")
            failures += 1
        else:
            print(f"equivalent {a.name}: {kinds['rounding']} numbers within {worst:.1e} relative, "
                  f"{kinds['infinite']} infinite margins re-represented")
    sys.exit(1 if failures else 0)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    cap = sub.add_parser("capture")
    cap.add_argument("--tandem", required=True)
    cap.add_argument("--out", required=True, type=pathlib.Path)
    cap.add_argument("--skip-slow", action="store_true")
    cmp = sub.add_parser("compare")
    cmp.add_argument("base", type=pathlib.Path)
    cmp.add_argument("new", type=pathlib.Path)
    args = parser.parse_args()
    if args.command == "capture":
        capture(args.tandem, args.out, args.skip_slow)
    else:
        compare(args.base, args.new)


if __name__ == "__main__":
    main()
