"""Reference counting and threads: 10^4 calls in a loop do not grow memory; Python threads share
one Problem; Ctrl-C in a long call raises KeyboardInterrupt (no hang)."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import tandem
from conftest import ROOT


def rss_kib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


@pytest.fixture(scope="module")
def small():
    """The Wigeon's design loop without the post-convergence analyses: every kind of result
    (scalars, vectors, constraints) at about 0.3 ms per call."""
    import json

    config = json.loads((ROOT / "configs/wigeon.json").read_text())
    for section in ["cruise_control", "cruise_dynamics", "stability_derivatives"]:
        config.pop(section, None)
    return tandem.Problem(config)


def exercise(problem, i):
    result = problem.converge({"wing.area_ratio": 0.9 + (i % 7) * 0.05})
    _ = result.outputs["mass.mtom_kg"], result.margins, result.constraints[0].margin
    if i % 50 == 0:
        _ = result.to_dict(), result.json, result.outputs.to_dict()
    if i % 100 == 0:
        try:
            problem.converge({"wing.area_ratio": -1.0})
        except tandem.InputError:
            pass


def test_ten_thousand_calls_do_not_grow_memory(small):
    for i in range(1000):  # warm up: allocator pools, caches
        exercise(small, i)
    before = rss_kib()
    for i in range(10_000):
        exercise(small, i)
    grown = rss_kib() - before
    assert grown < 2048, f"RSS grew by {grown} KiB over 10^4 calls"


def test_threads_share_a_problem(small):
    expected = {k: small.converge({"wing.area_ratio": 0.9 + k * 0.05}).json for k in range(7)}
    errors = []

    def work(offset):
        try:
            for i in range(300):
                k = (i + offset) % 7
                if small.converge({"wing.area_ratio": 0.9 + k * 0.05}).json != expected[k]:
                    errors.append(k)
        except Exception as error:  # noqa: BLE001
            errors.append(error)

    before = rss_kib()
    threads = [threading.Thread(target=work, args=(t,)) for t in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert rss_kib() - before < 2048


def test_gil_is_released():
    """While one thread converges (the full Wigeon, 0.1 s per call with the controller tuning),
    another Python thread keeps running: the call holds no GIL."""
    problem = tandem.Problem(ROOT / "configs/wigeon.json")
    ticks = [0]
    running = [True]

    def count():
        while running[0]:
            ticks[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    time.sleep(0.05)
    # The counter's rate with this thread asleep (no GIL held by it).
    before, start = ticks[0], time.perf_counter()
    time.sleep(0.3)
    rate = (ticks[0] - before) / (time.perf_counter() - start)
    start_ticks = ticks[0]
    start = time.perf_counter()
    for _ in range(3):
        problem.converge()
    seconds = time.perf_counter() - start
    during = ticks[0] - start_ticks
    running[0] = False
    counter.join()
    # With the GIL held the counter would run only between the three calls (a switch interval,
    # 5 ms, each: under 4 % of the 0.4 s); released, it runs most of the time.
    assert during > 0.2 * rate * seconds, (during, rate, seconds)


INTERRUPTED = textwrap.dedent("""
    import json, sys, time
    import numpy as np
    import tandem
    config = json.load(open(sys.argv[1]))
    problem = tandem.Problem(config)
    print("ready", flush=True)
    start = time.perf_counter()
    try:
        {call}
    except KeyboardInterrupt:
        print("KeyboardInterrupt after %.2f s" % (time.perf_counter() - start), flush=True)
        sys.exit(7)
    print("finished", flush=True)
""")


@pytest.mark.parametrize("call", [
    # 10^5 designs with the controller tuning: hours; interrupted within a second.
    "problem.evaluate_many(np.full((100000, 1), 1.0), ['wing.area_ratio'], jobs=2)",
    "tandem.optimize(dict(config, optimization={'objective': 'mass.mtom_kg', 'design_variables': "
    "[{'name': 'wing.area_ratio', 'lower': 0.8, 'upper': 1.2}], 'max_evaluations': 100000, "
    "'x_relative_tolerance': 1e-300, 'f_relative_tolerance': 0}))",
], ids=["evaluate_many", "optimize"])
def test_ctrl_c_raises_keyboard_interrupt(call):
    script = INTERRUPTED.format(call=call)
    process = subprocess.Popen([sys.executable, "-c", script, str(ROOT / "configs/wigeon.json")],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               env=dict(os.environ))
    assert process.stdout.readline().strip() == "ready"
    time.sleep(1.0)
    sent = time.perf_counter()
    process.send_signal(signal.SIGINT)
    line = process.stdout.readline()
    elapsed = time.perf_counter() - sent
    assert line.startswith("KeyboardInterrupt"), process.stderr.read()
    assert elapsed < 5.0
    process.kill() if call.startswith("tandem.optimize") else None
    process.wait(timeout=60)


def test_ctrl_c_stops_a_sweep_cleanly(tmp_path):
    """The study stops as the CLI's does: the cases in flight are recorded, KeyboardInterrupt."""
    import json

    (tmp_path / "study.json").write_text(json.dumps({
        "base_config": str(ROOT / "configs/wigeon.json"), "run": "converge",
        "design": {"type": "latin_hypercube", "samples": 400, "seed": 3},
        "inputs": [{"name": "wing.area_ratio", "lower": 0.9, "upper": 1.1}],
        "outputs": ["mass.mtom_kg"]}))
    script = textwrap.dedent("""
        import time, tandem
        print("ready", flush=True)
        try:
            tandem.sweep("study.json", jobs=2, db="s.sqlite")
        except KeyboardInterrupt as error:
            print("KeyboardInterrupt", len(tandem.read_study("s.sqlite")), flush=True)
    """)
    process = subprocess.Popen([sys.executable, "-c", script], cwd=tmp_path, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    assert process.stdout.readline().strip() == "ready"
    time.sleep(1.5)
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=60)
    word, cases = out.split()
    assert word == "KeyboardInterrupt", err
    metadata = tandem.read_study_metadata(tmp_path / "s.sqlite")
    assert metadata["state"] == "interrupted"
    assert 0 <= int(cases) < 400
