#!/usr/bin/env python3
"""The Fig 26 study scaled to 5001 points against the vectorised numpy peer (issue 19), run
alternately so that both see the same load:

    OPENBLAS_NUM_THREADS=1 /usr/bin/python3 tests/benchmarks/fig26_against_peer.py \
        [--runs 7] [--peer ../shared/benchmarks/acai_numpy_peer.py] TANDEM [TANDEM ...]

Each round runs the peer's --bench, then every given tandem executable on the study (one thread,
process start and SQLite included), and records the wall time and the CPU time (user + sys) of
each process per point. Prints every round and the medians, and each engine's ratio to the peer.
"""
import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POINTS = 5001


def study_file(directory):
    with open(os.path.join(ROOT, "configs", "studies", "fig26_acai_cg.json")) as f:
        study = json.load(f)
    study["base_config"] = os.path.join(ROOT, "configs", "wigeon.json")
    study["inputs"][0]["linspace"]["count"] = POINTS
    path = os.path.join(directory, "fig26_5001.json")
    with open(path, "w") as f:
        json.dump(study, f)
    return path


def peer_us_per_point(peer):
    out = subprocess.run(["/usr/bin/python3", peer, "--bench"], capture_output=True, text=True,
                         check=True).stdout
    return float(re.search(r"([0-9.]+) ms per point", out).group(1)) * 1000.0


def engine_us_per_point(tandem, study, database):
    if os.path.exists(database):
        os.remove(database)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([tandem, "sweep", study, "-j", "1", "--db", database, "--progress", "none"],
                   capture_output=True, check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
    return wall * 1e6 / POINTS, cpu * 1e6 / POINTS


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tandem", nargs="+", help="tandem executables to compare")
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--peer", default=os.path.join(ROOT, "..", "shared", "benchmarks",
                                                       "acai_numpy_peer.py"))
    args = parser.parse_args()
    os.environ["OPENBLAS_NUM_THREADS"] = "1"
    with tempfile.TemporaryDirectory() as directory:
        study = study_file(directory)
        database = os.path.join(directory, "fig26.sqlite")
        peer, wall, cpu = [], {t: [] for t in args.tandem}, {t: [] for t in args.tandem}
        for round_number in range(1, args.runs + 1):
            peer.append(peer_us_per_point(args.peer))
            line = [f"round {round_number}: peer {peer[-1]:.0f} us"]
            for tandem in args.tandem:
                w, c = engine_us_per_point(tandem, study, database)
                wall[tandem].append(w)
                cpu[tandem].append(c)
                line.append(f"{tandem} {w:.1f} us (CPU {c:.1f} us)")
            print(", ".join(line), flush=True)
    peer_median = statistics.median(peer)
    print(f"medians over {args.runs} rounds: peer {peer_median:.0f} us per point")
    for tandem in args.tandem:
        w, c = statistics.median(wall[tandem]), statistics.median(cpu[tandem])
        print(f"  {tandem}: {w:.1f} us per point ({peer_median / w:.0f}x the peer), "
              f"CPU {c:.1f} us")


if __name__ == "__main__":
    main()
