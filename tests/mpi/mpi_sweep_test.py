#!/usr/bin/env python3
"""`mpirun tandem sweep` (issue 17): the database equals a threaded run's, resume after SIGINT to
mpirun and after SIGKILL of one worker, a study of one case, a study with nothing left to run, and
the refusals (a changed study, a worker that reads another study).

    mpi_sweep_test.py --tandem build/app/tandem [--mpirun mpirun] [--shared DIR] SCENARIO

Each scenario is one ctest test (tests/mpi/CMakeLists.txt; docs/cluster.md, "Tests", says what
each checks). Every command runs under `timeout`,
and the test under ctest's TIMEOUT, so that a hung MPI job fails the test instead of CI. CI runs
as root: ctest sets Open MPI's allow-run-as-root variables for these tests only."""
import argparse
import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_db  # noqa: E402

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# Three ranks on the 2-core machine: rank 0 and two workers of one thread each. Shared memory
# without single-copy (process_vm_readv), which containers often forbid.
MPIRUN = "mpirun"  # --mpirun: FindMPI's MPIEXEC_EXECUTABLE
MPI_OPTIONS = ["--oversubscribe", "--mca", "btl_vader_single_copy_mechanism", "none"]
COMMAND_LIMIT_S = 120  # any one command
# The interrupted studies: long enough (about 5 s on two workers here) that mpirun's SIGTERM, a
# second after the signal, lands part-way on a machine twice as fast.
INTERRUPTED_CASES = 20000


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def run(command, limit=COMMAND_LIMIT_S):
    """Runs a command under timeout(1); returns (exit code, stdout + stderr)."""
    bounded = ["timeout", "-k", "5", str(limit)] + command
    result = subprocess.run(bounded, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            stdin=subprocess.DEVNULL)
    if result.returncode == 124:
        raise Failure(f"timed out after {limit} s: {' '.join(command)}\n{result.stdout}")
    return result.returncode, result.stdout


class Sweeps:
    def __init__(self, tandem, directory, shared):
        self.tandem = tandem
        self.dir = directory
        self.shared = shared  # --shared: what the scenarios share (the reference run)

    def path(self, name):
        return os.path.join(self.dir, name)

    def threaded(self, study, db, *extra):
        code, out = run([self.tandem, "sweep", study, "--db", db, "-j", "2", "--progress", "none",
                         *extra])
        check(code == 0, f"threaded sweep exited {code}:\n{out}")
        return out

    def sweep_arguments(self, study, db, *extra):
        return [self.tandem, "sweep", study, "--db", db, "-j", "1", "--progress", "none", *extra]

    def mpi_command(self, study, db, *extra):
        return [MPIRUN, *MPI_OPTIONS, "-n", "3", *self.sweep_arguments(study, db, *extra)]

    def mpi(self, study, db, *extra, expect=0):
        code, out = run(self.mpi_command(study, db, *extra))
        if expect is not None:
            check(code == expect, f"mpirun sweep exited {code}, not {expect}:\n{out}")
        return code, out

    def write_study(self, name, study):
        path = self.path(name)
        with open(path, "w") as f:
            json.dump(study, f, indent=2)
        return path


def assert_equal(reference, db, what):
    diff = study_db.differences(reference, db)
    check(not diff, f"{what}: the database differs from the threaded run's:\n" + "\n".join(diff))


def assert_whole(reference, db):
    """No duplicate and no gap: the case indices are the reference's, once each."""
    indices = study_db.case_indices(db)
    check(len(indices) == len(set(indices)), "a case recorded twice")
    check(indices == study_db.case_indices(reference), "the case indices differ (a gap?)")
    con = study_db.connect(db)
    try:
        check(con.execute("PRAGMA integrity_check").fetchone()[0] == "ok", "integrity_check")
    finally:
        con.close()


def source_study(relative):
    with open(os.path.join(SOURCE, relative)) as f:
        study = json.load(f)
    base = study.get("base_config")
    if base is not None:
        study["base_config"] = os.path.normpath(
            os.path.join(SOURCE, os.path.dirname(relative), base))
    study.pop("database", None)
    return study


def lhs_study(samples):
    """The full Wigeon convergence (without the controller tuning) over a Latin hypercube."""
    study = source_study("configs/studies/wigeon_lhs.json")
    study["design"]["samples"] = samples
    return study


def map_study():
    """A one-discipline map (wing_placement, the Fig 6 plane, 41 x 41)."""
    return os.path.join(SOURCE, "configs/studies/fig06_cm_alpha_map.json")


def mpirun_child(mpirun_pid, rank):
    """The pid of rank `rank` among mpirun's children (one node: mpirun forks the ranks)."""
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        children = []
        for entry in os.listdir("/proc"):
            try:
                # /proc/PID/stat: "pid (comm) state ppid ..."; comm may hold spaces.
                stat = open(f"/proc/{entry}/stat").read()
                if int(stat.rsplit(")", 1)[1].split()[1]) == mpirun_pid:
                    children.append(entry)
            except (OSError, ValueError, IndexError):
                continue
        for child in children:
            try:
                environ = open(f"/proc/{child}/environ", "rb").read().split(b"\0")
            except OSError:
                continue
            if f"OMPI_COMM_WORLD_RANK={rank}".encode() in environ:
                return int(child)
        time.sleep(0.01)
    raise Failure(f"no rank {rank} among mpirun's children")


def interrupted_reference(sweeps, fresh=False):
    """The study the interruption scenarios interrupt and its uninterrupted threaded run: made
    by the ctest fixture `reference` in --shared, or here when there is none newer than tandem."""
    study_json = lhs_study(INTERRUPTED_CASES)
    study = os.path.join(sweeps.shared, f"lhs_{INTERRUPTED_CASES}.json")
    reference = os.path.join(sweeps.shared, f"lhs_{INTERRUPTED_CASES}_threaded.sqlite")
    text = json.dumps(study_json, indent=2)
    current = (not fresh and os.path.exists(study) and open(study).read() == text and
               os.path.exists(reference) and
               os.path.getmtime(reference) > os.path.getmtime(sweeps.tandem))
    if current:
        meta = study_db.metadata(reference)
        current = meta.get("state") == "complete" and \
            study_db.row_count(reference) == INTERRUPTED_CASES
    if not current:
        with open(study, "w") as f:
            f.write(text)
        if os.path.exists(reference):
            os.remove(reference)
        sweeps.threaded(study, reference)
    return study, reference


def reference(sweeps):
    interrupted_reference(sweeps, fresh=True)


def interrupt(sweeps, study, db, total, act):
    """Starts mpirun, waits for recorded cases, calls act(mpirun pid), waits for the end; returns
    (exit code, output, cases recorded)."""
    log = open(sweeps.path("interrupted.log"), "w+")
    process = subprocess.Popen(sweeps.mpi_command(study, db), stdout=log,
                               stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while study_db.row_count(db) == 0:
            check(process.poll() is None, "mpirun ended before recording a case")
            check(time.monotonic() < deadline, "no case recorded within 60 s")
            time.sleep(0.01)
        act(process.pid)
        try:
            code = process.wait(timeout=COMMAND_LIMIT_S)
        except subprocess.TimeoutExpired:
            log.seek(0)
            raise Failure(f"mpirun did not end within {COMMAND_LIMIT_S} s:\n{log.read()}")
    except BaseException:
        process.send_signal(signal.SIGTERM)  # mpirun ends its job
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
        raise
    log.seek(0)
    output = log.read()
    recorded = study_db.row_count(db)
    check(code != 0, f"an interrupted job exited 0:\n{output}")
    check(0 < recorded < total, f"not part-way: {recorded} of {total} cases recorded:\n{output}")
    return code, output, recorded


# ---------------------------------------------------------------------------------------------
# Scenarios


def equal_map(sweeps):
    study = map_study()
    reference, db = sweeps.path("threaded.sqlite"), sweeps.path("mpi.sqlite")
    sweeps.threaded(study, reference)
    _, out = sweeps.mpi(study, db)
    check("on 3 ranks (2 workers, 2 threads)" in out, f"the summary names the ranks:\n{out}")
    assert_equal(reference, db, "one-discipline map")
    meta = study_db.metadata(db)
    check(meta["last_run_ranks"] == "3" and meta["last_run_threads"] == "2",
          f"rank and thread counts recorded: {meta['last_run_ranks']}, {meta['last_run_threads']}")
    check(study_db.metadata(reference)["last_run_ranks"] == "1", "a threaded run records 1 rank")
    # Nothing left to run: the same command again records nothing and changes nothing.
    before = study_db.contents(db)
    _, out = sweeps.mpi(study, db)
    check("1681 recorded before, 0 run now" in out, f"nothing left to run:\n{out}")
    check(study_db.contents(db) == before, "a run with nothing left changed the database")


def equal_lhs(sweeps):
    study = sweeps.write_study("lhs.json", lhs_study(300))
    reference, db = sweeps.path("threaded.sqlite"), sweeps.path("mpi.sqlite")
    sweeps.threaded(study, reference)
    sweeps.mpi(study, db)
    assert_equal(reference, db, "full-convergence Latin hypercube")
    # MPI resumes what a run recorded, and a threaded run what MPI recorded: one database.
    for name, resume in (("mpi_resumes.sqlite", sweeps.mpi), ("threads_resume.sqlite",
                                                              sweeps.threaded)):
        partial = sweeps.path(name)
        shutil.copy(db, partial)
        con = sqlite3.connect(partial)
        con.execute("DELETE FROM cases WHERE case_index % 3 = 1")
        con.commit()
        con.close()
        out = resume(study, partial)
        out = out[1] if isinstance(out, tuple) else out
        check("200 recorded before, 100 run now" in out, f"the recorded cases are skipped:\n{out}")
        assert_equal(reference, partial, f"{name}: a database with gaps completed")


def one_case(sweeps):
    study = sweeps.write_study("one.json", lhs_study(1))
    reference, db = sweeps.path("threaded.sqlite"), sweeps.path("mpi.sqlite")
    sweeps.threaded(study, reference)
    _, out = sweeps.mpi(study, db)
    check("1 cases (0 recorded before, 1 run now" in out, out)
    assert_equal(reference, db, "a study of one case")
    # Nothing left to run.
    _, out = sweeps.mpi(study, db)
    check("1 recorded before, 0 run now" in out, f"nothing left to run:\n{out}")
    assert_equal(reference, db, "a study with nothing left to run")


def sigint_resume(sweeps):
    total = INTERRUPTED_CASES
    study, reference = interrupted_reference(sweeps)
    db = sweeps.path("mpi.sqlite")
    # Ctrl-C: mpirun sends SIGTERM to every rank about a second after its SIGINT.
    _, output, recorded = interrupt(sweeps, study, db, total,
                                    lambda pid: os.kill(pid, signal.SIGINT))
    check(study_db.metadata(db)["state"] == "interrupted", "the database is marked interrupted")
    check("run the same command again" in output, f"rank 0 reports the interruption:\n{output}")
    _, out = sweeps.mpi(study, db)
    check(f"{recorded} recorded before, {total - recorded} run now" in out, out)
    assert_equal(reference, db, "resumed after SIGINT")
    assert_whole(reference, db)
    check(study_db.metadata(db)["state"] == "complete", "complete after the resume")


def sigkill_worker(sweeps):
    total = INTERRUPTED_CASES
    study, reference = interrupted_reference(sweeps)
    db = sweeps.path("mpi.sqlite")
    # One worker killed: mpirun names it and sends SIGTERM to the others; rank 0 stops cleanly.
    code, output, recorded = interrupt(
        sweeps, study, db, total, lambda pid: os.kill(mpirun_child(pid, 1), signal.SIGKILL))
    check("rank 1" in output, f"mpirun names the lost rank:\n{output}")
    check(study_db.metadata(db)["state"] == "interrupted", "the database is marked interrupted")
    _, out = sweeps.mpi(study, db)
    check(f"{recorded} recorded before, {total - recorded} run now" in out, out)
    assert_equal(reference, db, "resumed after SIGKILL of a worker")
    assert_whole(reference, db)


def sigterm_worker(sweeps):
    total = INTERRUPTED_CASES
    study, reference = interrupted_reference(sweeps)
    db = sweeps.path("mpi.sqlite")
    # A signal to one worker alone stops the whole study, cleanly: every rank finalizes.
    code, output, recorded = interrupt(
        sweeps, study, db, total, lambda pid: os.kill(mpirun_child(pid, 2), signal.SIGTERM))
    check(code == 130, f"rank 0's exit status 130 comes out of mpirun: {code}\n{output}")
    check("MPI_ABORT" not in output and "did not answer" not in output,
          f"a clean stop, no rank lost:\n{output}")
    _, out = sweeps.mpi(study, db)
    check(f"{recorded} recorded before" in out, out)
    assert_equal(reference, db, "resumed after SIGTERM to a worker")


def silent_worker(sweeps):
    total = INTERRUPTED_CASES
    study, reference = interrupted_reference(sweeps)
    db = sweeps.path("mpi.sqlite")
    # A node that stops answering while mpirun notices nothing (SIGSTOP to a worker): rank 0
    # takes it as lost after the silence limit (3 s here), stops and aborts the job.
    os.environ["TANDEM_MPI_SILENCE_LIMIT"] = "3"
    try:
        code, output, recorded = interrupt(
            sweeps, study, db, total, lambda pid: os.kill(mpirun_child(pid, 1), signal.SIGSTOP))
    finally:
        del os.environ["TANDEM_MPI_SILENCE_LIMIT"]
    check("rank 1 (" in output and "did not answer" in output, f"rank 0 names it:\n{output}")
    check(study_db.metadata(db)["state"] == "interrupted", "the database is marked interrupted")
    _, out = sweeps.mpi(study, db)
    check(f"{recorded} recorded before" in out, out)
    assert_equal(reference, db, "resumed after a silent worker")
    assert_whole(reference, db)


def refusals(sweeps):
    study_json = lhs_study(20)
    study = sweeps.write_study("lhs.json", study_json)
    db = sweeps.path("mpi.sqlite")
    sweeps.mpi(study, db)
    before = open(db, "rb").read()
    # A changed study is refused, the database untouched, unless --restart.
    study_json["design"]["seed"] = 7
    changed = sweeps.write_study("lhs.json", study_json)
    _, out = sweeps.mpi(changed, db, expect=2)
    check("--restart" in out, f"the refusal names --restart:\n{out}")
    check(open(db, "rb").read() == before, "a refused run changed the database")
    _, out = sweeps.mpi(changed, db, "--restart")
    check("0 recorded before, 20 run now" in out, out)
    # A worker that reads another study (another file at the study's path on its node), or none.
    fresh = sweeps.path("fresh.sqlite")
    for worker_study, message in ((sweeps.write_study("other.json", lhs_study(21)),
                                   "reads another study than rank 0"),
                                  (sweeps.path("missing.json"), "cannot read the study")):
        code, out = run([MPIRUN, *MPI_OPTIONS, "-n", "1", *sweeps.sweep_arguments(changed, fresh),
                         ":", "-n", "2", *sweeps.sweep_arguments(worker_study, fresh)])
        check(code == 2 and message in out, f"a worker's other study: exit {code}:\n{out}")
        check("rank 1" in out, f"the error names the worker:\n{out}")
        check(not os.path.exists(fresh), "the database was created although a worker disagreed")


def equal_refine(sweeps):
    study_json = source_study("configs/studies/fig06_cm_alpha_map.json")
    for axis in study_json["inputs"]:
        axis["linspace"]["count"] = 9
    study_json["design"]["refine"] = {"levels": 3}
    study = sweeps.write_study("refine.json", study_json)
    reference, db = sweeps.path("threaded.sqlite"), sweeps.path("mpi.sqlite")
    out = sweeps.threaded(study, reference)
    check("refine level 2" in out, f"the refinement runs:\n{out}")
    check(len(study_db.case_indices(reference)) > 81, "refined cases recorded")
    sweeps.mpi(study, db)
    assert_equal(reference, db, "a refined grid")
    # Resumed with some grid cases and some of every refinement level missing.
    con = sqlite3.connect(db)
    con.execute("DELETE FROM cases WHERE case_index % 4 = 3")
    con.commit()
    con.close()
    _, out = sweeps.mpi(study, db)
    check("refine level 3" in out, out)
    assert_equal(reference, db, "a refined grid, resumed")


def equal_uncertainty(sweeps):
    study_json = source_study("configs/studies/wigeon_uncertainty.json")
    study_json["design"]["samples"] = 12
    study_json["without"] = ["cruise_control"]
    study_json["outputs"] = [o for o in study_json["outputs"] if not o.startswith("dynamics.")]
    study_json["statistics"]["bootstrap_samples"] = 100
    study = sweeps.write_study("uncertainty.json", study_json)
    reference, db = sweeps.path("threaded.sqlite"), sweeps.path("mpi.sqlite")
    sweeps.threaded(study, reference)
    check(len(study_db.contents(reference)) > 2, "the statistics tables are written")
    sweeps.mpi(study, db)
    assert_equal(reference, db, "an uncertainty study and its statistics")


SCENARIOS = {
    "reference": reference,
    "equal_map": equal_map,
    "equal_lhs": equal_lhs,
    "one_case": one_case,
    "sigint_resume": sigint_resume,
    "sigkill_worker": sigkill_worker,
    "sigterm_worker": sigterm_worker,
    "silent_worker": silent_worker,
    "refusals": refusals,
    "equal_refine": equal_refine,
    "equal_uncertainty": equal_uncertainty,
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tandem", required=True)
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--shared", help="a directory for what the scenarios share "
                        "(default: the system's temporary directory)")
    parser.add_argument("scenario", choices=sorted(SCENARIOS))
    args = parser.parse_args()
    global MPIRUN
    MPIRUN = args.mpirun
    if shutil.which(MPIRUN) is None:
        print(f"{MPIRUN} not found (scripts/setup.sh installs openmpi-bin)")
        return 1
    directory = tempfile.mkdtemp(prefix=f"tandem_mpi_{args.scenario}_")
    start = time.monotonic()
    try:
        shared = os.path.abspath(args.shared or tempfile.gettempdir())
        os.makedirs(shared, exist_ok=True)
        SCENARIOS[args.scenario](Sweeps(os.path.abspath(args.tandem), directory, shared))
    except Failure as failure:
        print(f"FAILED {args.scenario}: {failure}")
        print(f"(files kept in {directory})")
        return 1
    print(f"passed {args.scenario} in {time.monotonic() - start:.1f} s")
    shutil.rmtree(directory, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
