#!/usr/bin/env python3
"""scipy.optimize.minimize drives the engine through the Python module's plain callable, on the
Wigeon optimisation of configs/wigeon_optimize.json, and its optimum is checked against
`tandem optimize` of the same config (the CLI's own code, run through tandem.optimize).

The callable is what any framework wraps (docs/python.md): Problem.function(inputs, outputs,
constraints) maps a numpy vector of design inputs to a numpy vector of outputs then constraint
margins. Here SLSQP (or COBYLA: --method COBYLA) minimises the cruise induced drag of the wing
pair over S_rear/S_fwd and AR_fwd subject to every requirement tandem optimize imposes (margin
>= 0, within its constraint tolerance). The controller, which tandem optimize checks at the
optimum outside the optimisation, is left out the same way (Problem(..., without=[...])).

    PYTHONPATH=build/python /usr/bin/python3 scripts/example_scipy_optimize.py

Exits 1 when the two optima disagree beyond the tolerances printed.
"""

import argparse
import json
import pathlib
import sys
import time

import numpy as np
import scipy.optimize

import tandem

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--config", default=str(ROOT / "configs/wigeon_optimize.json"))
    parser.add_argument("--method", default="SLSQP", choices=["SLSQP", "COBYLA"])
    arguments = parser.parse_args()

    # The reference: tandem optimize on the same config (NLopt COBYLA, the CLI's code).
    start = time.perf_counter()
    reference = tandem.optimize(arguments.config).to_dict()
    reference_seconds = time.perf_counter() - start
    section = reference  # the optimize result names what the optimisation imposed
    variables = section["design_variables"]
    names = [v["name"] for v in variables]
    lower = np.array([v["lower"] for v in variables])
    upper = np.array([v["upper"] for v in variables])
    x0 = np.array([v["initial"] for v in variables])
    objective_name = section["objective"]["name"]
    tolerance = section["constraint_tolerance"]
    constraint_names = section["constraint_names"]
    checked = section.get("checked_at_optimum", {}).get("disciplines", [])

    problem = tandem.Problem(arguments.config, without=checked)
    f = problem.function(names, [objective_name], constraint_names)
    # One converge per design vector: scipy asks for the objective and the constraints
    # separately at the same point, so the last point is remembered.
    cache = {}
    calls = [0]

    def evaluate(x):
        key = tuple(x)
        if key not in cache:
            calls[0] += 1
            cache.clear()
            cache[key] = f(np.clip(x, lower, upper))
        return cache[key]

    scale = 1.0 / abs(section["objective"]["initial_value"])  # objective of order 1
    # Scaled to [0, 1] per variable, so that one finite-difference step suits both.
    span = upper - lower

    def unscale(z):
        return lower + z * span

    objective = lambda z: scale * evaluate(unscale(z))[0]  # noqa: E731
    margins = lambda z: evaluate(unscale(z))[1:] + tolerance  # noqa: E731
    z0 = (x0 - lower) / span
    start = time.perf_counter()
    if arguments.method == "SLSQP":
        solution = scipy.optimize.minimize(
            objective, z0, method="SLSQP", bounds=[(0.0, 1.0)] * len(names),
            constraints=[{"type": "ineq", "fun": margins}],
            options={"ftol": 1e-12, "eps": 1e-6, "maxiter": 200})
    else:
        box = [{"type": "ineq", "fun": lambda z, i=i: z[i]} for i in range(len(names))] + \
              [{"type": "ineq", "fun": lambda z, i=i: 1.0 - z[i]} for i in range(len(names))]
        solution = scipy.optimize.minimize(
            objective, z0, method="COBYLA", constraints=[{"type": "ineq", "fun": margins}] + box,
            options={"rhobeg": 0.1, "tol": 1e-10, "maxiter": 2000})
    seconds = time.perf_counter() - start
    x = np.clip(unscale(solution.x), lower, upper)
    at_optimum = problem.converge(dict(zip(names, x)))
    value = at_optimum.outputs[objective_name]

    print(f"scipy {arguments.method}: {solution.message} ({calls[0]} convergences, {seconds:.2f} s)")
    print(f"tandem optimize ({reference['backend']} {reference.get('algorithm', '')}): "
          f"{reference['termination']} ({reference['evaluation_count']} convergences, "
          f"{reference_seconds:.2f} s)")
    print(f"{'':28s} {'scipy':>14s} {'tandem optimize':>16s}")
    optimum = {v["name"]: v["value"] for v in variables}
    for name, xi in zip(names, x):
        print(f"{name:28s} {xi:14.6f} {optimum[name]:16.6f}")
    print(f"{objective_name:28s} {value:14.8g} {reference['objective']['value']:16.8g}")
    violated = [c.name for c in at_optimum.constraints
                if c.name in constraint_names and c.margin < -tolerance]
    print("constraints: " + ("every imposed one holds" if not violated else "violated " + ", ".join(violated)))

    # The optima agree: each design variable within 1e-3 of its range, the objective within
    # 1e-5 relative (both optimisers stop on the static-stability boundary with AR_fwd at its
    # upper bound).
    design_error = max(abs(xi - optimum[n]) / (u - l) for n, xi, l, u in zip(names, x, lower, upper))
    objective_error = abs(value - reference["objective"]["value"]) / abs(reference["objective"]["value"])
    print(f"difference: design {design_error:.2e} of the range, objective {objective_error:.2e} relative")
    agree = design_error < 1e-3 and objective_error < 1e-5 and not violated and at_optimum.converged
    print("agree with tandem optimize" if agree else "DISAGREE with tandem optimize")
    return 0 if agree else 1


if __name__ == "__main__":
    sys.exit(main())
