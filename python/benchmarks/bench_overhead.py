#!/usr/bin/env python3
"""The overhead of Problem.converge over the C++ call, on the Wigeon (configs/wigeon.json without
the controller tuning, as tests/benchmarks/bench_converge's BM_WigeonConvergence).

The C++ loop (Problem._time_converge: converge(problem, problem.start) N times, no Python) is
timed against the Python loop (p.converge({...}) N times, then one output and one margin read),
in alternating rounds; the minimum of each is kept, so that other load on the machine counts
least. Prints the time per design of each and the overhead in percent.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/bench_overhead.py [--count N] [--rounds R]
"""

import argparse
import json
import pathlib
import time

import tandem

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--count", type=int, default=2000, help="designs per round")
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--config", default=str(ROOT / "configs/wigeon.json"))
    arguments = parser.parse_args()
    config = json.loads(pathlib.Path(arguments.config).read_text())
    config.pop("cruise_control", None)
    problem = tandem.Problem(config)
    area = problem.info("wing.area_ratio")["start"]
    inputs = {"wing.area_ratio": area}

    def python_loop(n):
        start = time.perf_counter()
        for _ in range(n):
            result = problem.converge(inputs)
            result.outputs["mass.mtom_kg"]
        return time.perf_counter() - start

    def bare_loop(n):
        start = time.perf_counter()
        for _ in range(n):
            problem.converge()
        return time.perf_counter() - start

    python_loop(200), problem._time_converge(200)  # warm up
    cpp, py, bare = [], [], []
    for _ in range(arguments.rounds):
        cpp.append(problem._time_converge(arguments.count) / arguments.count)
        py.append(python_loop(arguments.count) / arguments.count)
        bare.append(bare_loop(arguments.count) / arguments.count)
    c, p, b = min(cpp), min(py), min(bare)
    print(f"C++ converge:                      {c * 1e6:8.1f} us per design")
    print(f"Problem.converge(): (no inputs)    {b * 1e6:8.1f} us per design, overhead {100 * (b / c - 1):+.2f} %")
    print(f"Problem.converge({{input}}) + reads: {p * 1e6:8.1f} us per design, overhead {100 * (p / c - 1):+.2f} %")
    # The overhead in absolute terms: one discipline, no coupling, so the call is nearly all
    # binding (conversion of the inputs, the result object, the GIL released and taken back).
    problem = tandem.Problem({"flight_condition": config["flight_condition"]})
    inputs = {"flight.altitude_m": problem.info("flight.altitude_m")["start"]} \
        if "flight.altitude_m" in problem.inputs else {}
    cpp, py = [], []
    for _ in range(arguments.rounds):
        cpp.append(problem._time_converge(20 * arguments.count) / (20 * arguments.count))
        start = time.perf_counter()
        for _ in range(20 * arguments.count):
            problem.converge(inputs).outputs[problem.variables[-1]]
        py.append((time.perf_counter() - start) / (20 * arguments.count))
    print(f"one discipline (flight_condition): C++ {min(cpp) * 1e6:.2f} us, Python {min(py) * 1e6:.2f} us: "
          f"{(min(py) - min(cpp)) * 1e6:.2f} us of binding per call, "
          f"{100 * (min(py) - min(cpp)) / 150e-6:.2f} % of a 150 us design")


if __name__ == "__main__":
    main()
