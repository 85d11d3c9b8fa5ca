#!/usr/bin/env python3
"""Benchmark of `mpirun tandem sweep` (issue 17, docs/cluster.md "What limits scaling"):

  1. cases per second of full Wigeon convergences (configs/studies/wigeon_lhs.json, more
     samples) on one process with threads, and on 1, 2 and 3 MPI ranks;
  2. rank 0's recording ceiling: a study of trivial cases (one wing_placement evaluation, about
     1.5 us), where the workers outrun rank 0 and the rate is what rank 0 records; and rank 0's
     CPU time per case (user + system, from /usr/bin/time on rank 0 alone), whose inverse is the
     ceiling of a rank 0 with a core of its own.

    python3 tests/benchmarks/bench_mpi_sweep.py --tandem build/app/tandem

The rate of a run is its cases over the time the summary reports (from the first case to the
last record, without MPI's start-up); the wall time includes mpirun. The best of --repeat runs is
shown. On a shared machine the numbers are noisy: other builds take the same cores."""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SUMMARY = re.compile(r"(\d+) run now, \d+ of them failed\) in ([0-9.e+-]+) s on (.*)")
MPI_OPTIONS = ["--mca", "btl_vader_single_copy_mechanism", "none"]


def convergence_study(directory, samples):
    with open(os.path.join(SOURCE, "configs/studies/wigeon_lhs.json")) as f:
        study = json.load(f)
    study["base_config"] = os.path.join(SOURCE, "configs/wigeon.json")
    study.pop("database", None)
    study["design"]["samples"] = samples
    path = os.path.join(directory, "lhs.json")
    with open(path, "w") as f:
        json.dump(study, f)
    return path


def trivial_study(directory, count_a, count_b):
    with open(os.path.join(SOURCE, "configs/studies/fig06_cm_alpha_map.json")) as f:
        study = json.load(f)
    study["base_config"] = os.path.join(SOURCE, "configs/eval/wing_placement.json")
    study.pop("database", None)
    study["inputs"][0]["linspace"]["count"] = count_a
    study["inputs"][1]["linspace"]["count"] = count_b
    path = os.path.join(directory, "trivial.json")
    with open(path, "w") as f:
        json.dump(study, f)
    return path


def run_once(command, db):
    for suffix in ("", ".lock", "-journal"):
        if os.path.exists(db + suffix):
            os.remove(db + suffix)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    start = os.times().elapsed
    result = subprocess.run(["timeout", "-k", "5", "600"] + command, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, env=env)
    wall = os.times().elapsed - start
    if result.returncode != 0:
        sys.exit(f"failed ({result.returncode}): {' '.join(command)}\n{result.stdout}")
    match = SUMMARY.search(result.stdout)
    if not match:
        sys.exit(f"no summary in:\n{result.stdout}")
    cpu = re.search(r"rank0-cpu ([0-9.]+) ([0-9.]+)", result.stdout)
    rank0_cpu = float(cpu.group(1)) + float(cpu.group(2)) if cpu else None
    return int(match.group(1)), float(match.group(2)), wall, match.group(3), rank0_cpu


def best(command, db, repeat):
    runs = [run_once(command, db) for _ in range(repeat)]
    return max(runs, key=lambda r: r[0] / r[1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tandem", required=True)
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--samples", type=int, default=3000, help="convergences per run")
    parser.add_argument("--trivial", type=int, nargs=2, default=[500, 400],
                        help="grid of the trivial study (default 500 x 400 = 200000 cases)")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    tandem = os.path.abspath(args.tandem)
    directory = tempfile.mkdtemp(prefix="tandem_bench_mpi_")
    db = os.path.join(directory, "bench.sqlite")
    mpirun = [args.mpirun] + MPI_OPTIONS
    lhs = convergence_study(directory, args.samples)
    trivial = trivial_study(directory, *args.trivial)
    time_rank0 = shutil.which("time") or "/usr/bin/time"

    def sweep(study, *extra):
        return [tandem, "sweep", study, "--db", db, "--progress", "none", *extra]

    def rank0_timed(study, workers, *extra):
        # MPMD: rank 0 under /usr/bin/time, the workers as usual.
        return mpirun + ["--oversubscribe", "-n", "1", time_rank0, "-f", "rank0-cpu %U %S",
                         *sweep(study, *extra), ":", "-n", str(workers), *sweep(study, *extra)]

    print(f"machine: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f} "
          f"(shared: numbers are noisy), best of {args.repeat}")
    rows = [
        ("threads, 1 process, -j 2", sweep(lhs, "-j", "2")),
        ("mpirun -n 1 (one rank: threaded, -j 2)", mpirun + ["-n", "1", *sweep(lhs, "-j", "2")]),
        ("mpirun -n 2 (1 worker, bound: 1 thread)", mpirun + ["-n", "2", *sweep(lhs)]),
        ("mpirun -n 2 --bind-to none (1 worker, 2 threads)",
         mpirun + ["-n", "2", "--bind-to", "none", *sweep(lhs)]),
        ("mpirun -n 3 --oversubscribe (2 workers, 1 thread each)",
         mpirun + ["-n", "3", "--oversubscribe", *sweep(lhs, "-j", "1")]),
    ]
    print(f"\n1. full convergences (wigeon_lhs, {args.samples} designs): cases/s")
    for name, command in rows:
        cases, seconds, wall, on, _ = best(command, db, args.repeat)
        print(f"  {name:56s} {cases / seconds:8.0f} cases/s  ({seconds:.2f} s, wall {wall:.2f} s,"
              f" {on})")

    total = args.trivial[0] * args.trivial[1]
    print(f"\n2. trivial cases (wing_placement alone, {total} cases): rank 0's recording")
    rows = [
        ("threads, 1 process, -j 2 (the recording thread)", sweep(trivial, "-j", "2"), False),
        ("mpirun -n 2 --bind-to none (1 worker, 1 thread)",
         mpirun + ["-n", "2", "--bind-to", "none", *sweep(trivial, "-j", "1")], False),
        ("mpirun -n 3 --oversubscribe (2 workers, 1 thread each)",
         mpirun + ["-n", "3", "--oversubscribe", *sweep(trivial, "-j", "1")], False),
        ("the same, rank 0 timed (its CPU per case)", rank0_timed(trivial, 2, "-j", "1"), True),
    ]
    for name, command, timed in rows:
        cases, seconds, wall, on, cpu = best(command, db, args.repeat)
        line = f"  {name:56s} {cases / seconds:8.0f} cases/s  ({seconds:.2f} s, wall {wall:.2f} s)"
        if timed and cpu:
            line += (f"; rank 0 CPU {cpu:.2f} s = {1e6 * cpu / cases:.1f} us a case: ceiling "
                     f"{cases / cpu:.0f} cases/s with a core of its own")
        print(line)
    shutil.rmtree(directory, ignore_errors=True)


if __name__ == "__main__":
    main()
