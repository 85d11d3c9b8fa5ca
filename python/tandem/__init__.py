"""tandem: the stability-and-control design engine for tandem-wing eVTOL aircraft, from Python.

    import tandem
    result = tandem.converge("configs/wigeon.json")
    print(result.status, result.outputs["mass.mtom_kg"], result.constraint("wing.static_stability").margin)

Everything runs in the engine itself (the C++ of the `tandem` command line, linked into this
module): results equal the CLI's to the last bit. docs/python.md describes the whole API.
"""

import atexit as _atexit
import math as _math
import os as _os
import re as _re
import sqlite3 as _sqlite3
from contextlib import closing as _closing

from ._errors import AnalysisError, InputError, TandemError
from . import _tandem
from ._tandem import Constraint, Outputs, Result, VectorFunction, disciplines, set_log_level

__version__ = _tandem.__version__
__all__ = [
    "AnalysisError", "Batch", "Constraint", "Description", "EvalResult", "InputError",
    "OptimizeResult", "Outputs", "Problem", "Result", "SweepResult", "TandemError",
    "VectorFunction", "converge", "describe", "disciplines", "evaluate", "optimize",
    "read_study", "read_study_metadata", "set_log_level", "sweep",
]

# An optimisation interrupted by Ctrl-C finishes in a background thread (it has no stop hook);
# the interpreter waits for it at exit rather than tearing the engine down under it.
_atexit.register(_tandem._join_background)


class Problem(_tandem.Problem):
    """A config (a path or a dict) assembled once, as ``tandem converge`` assembles it.

    ``converge(inputs)`` and ``evaluate_many(x, inputs=...)`` then change inputs by name (or by
    config pointer) without re-parsing or re-assembling; ``function(inputs, outputs,
    constraints)`` is the plain vector callable for scipy, pymoo or OpenMDAO. ``warm_start`` is a
    previous Result, a result dict or a result file, as ``tandem converge --warm-start``;
    ``without`` names sections (disciplines) to leave out, as a study's "without" does.
    """

    def evaluate_many(self, x, inputs, outputs=None, constraints=None, jobs=1):
        """Converges one design per row of ``x`` (n x len(inputs)) on ``jobs`` threads.

        Returns a Batch: numpy arrays of the requested ``outputs`` (names, or name[i] for a vector
        element) and of the margins of ``constraints`` (None: every constraint), with each row's
        status and iterations. Every value is checked against its input's range before any design
        runs. Ctrl-C stops it (each thread finishes its design) and raises KeyboardInterrupt.
        """
        return Batch(self._evaluate_many(x, list(inputs), None if outputs is None else list(outputs),
                                         None if constraints is None else list(constraints), jobs))


class Batch:
    """The results of Problem.evaluate_many: one row per design.

    ``inputs`` (n x k), ``outputs`` (n x m), ``margins`` and ``holds`` (n x c) are numpy arrays;
    ``status`` (numpy array of str), ``converged`` (bool), ``iterations`` (int); the column names
    are ``input_names``, ``output_names`` and ``constraint_names``. An output of a design that did
    not converge is its last iterate; its margins are NaN when the run failed before the
    constraints were evaluated (analysis_failed).
    """

    def __init__(self, arrays):
        import numpy as np

        self.inputs = arrays["inputs"]
        self.outputs = arrays["outputs"]
        self.margins = arrays["margins"]
        self.holds = arrays["holds"]
        self.iterations = arrays["iterations"]
        self.status = np.array(arrays["status"], dtype=str)
        self.converged = self.status == "converged"
        self.input_names = list(arrays["input_names"])
        self.output_names = list(arrays["output_names"])
        self.constraint_names = list(arrays["constraint_names"])

    def __len__(self):
        return len(self.status)

    def to_frame(self):
        """A pandas DataFrame with the columns of a study database: the inputs, status,
        iterations, the outputs, then margin:<constraint> and holds:<constraint>."""
        import pandas as pd

        columns = {}
        for j, name in enumerate(self.input_names):
            columns[name] = self.inputs[:, j]
        columns["status"] = self.status
        columns["iterations"] = self.iterations
        for j, name in enumerate(self.output_names):
            columns[name] = self.outputs[:, j]
        for j, name in enumerate(self.constraint_names):
            columns["margin:" + name] = self.margins[:, j]
        for j, name in enumerate(self.constraint_names):
            columns["holds:" + name] = self.holds[:, j]
        return pd.DataFrame(columns)

    def __repr__(self):
        return (f"<tandem.Batch: {len(self)} designs, {int(self.converged.sum())} converged, "
                f"{len(self.output_names)} outputs, {len(self.constraint_names)} margins>")


def converge(config, warm_start=None):
    """Converges a config (a path or a dict), as ``tandem converge CONFIG``; releases the GIL.

    Returns a Result: status, iterations, outputs, constraints, ``to_dict()``, and ``json``,
    the text ``tandem converge -o`` writes. A design that does not converge is a status, not an
    exception (``Result.raise_for_status()`` makes it one); bad input raises InputError.
    """
    return Problem(config, warm_start=warm_start).converge()


class _Document:
    """A result document of a command: its JSON text, as the CLI wrote it, and its exit code."""

    def __init__(self, exit_code, text):
        self.exit_code = exit_code
        self.json = text
        self._dict = None

    def to_dict(self):
        if self._dict is None:
            import json

            self._dict = json.loads(self.json)
        return self._dict


class EvalResult(_Document):
    """One discipline evaluated on its own (``tandem eval``): ``json`` is what the CLI prints."""

    @property
    def status(self):
        """"evaluated", or "analysis_failed" (then ``message`` says why)."""
        return self.to_dict()["status"]

    @property
    def message(self):
        return self.to_dict().get("message", "")

    @property
    def outputs(self):
        """Every output by name: floats, numpy arrays for vectors (None for a non-finite one)."""
        import numpy as np

        outputs = self.to_dict().get("outputs", {})
        return {k: (np.array([_math.nan if x is None else x for x in v]) if isinstance(v, list) else v)
                for k, v in outputs.items()}

    @property
    def constraints(self):
        return [Constraint._from_dict(c) for c in self.to_dict().get("constraints", [])]

    def __repr__(self):
        return f"<tandem.EvalResult {self.to_dict()['discipline']}: {self.status}>"


def evaluate(discipline, inputs):
    """Evaluates one discipline on its own, as ``tandem eval DISCIPLINE INPUT``.

    ``inputs`` is the discipline's config section (a path or a dict). Returns an EvalResult whose
    ``json`` is the text the CLI prints; ``exit_code`` is the CLI's (0, 3 analysis failed,
    4 a constraint violated).
    """
    code, text = _tandem._evaluate(discipline, inputs)
    return EvalResult(code, text)


class Description:
    """What ``tandem list [CONFIG]`` shows: ``text`` is its output, ``disciplines`` the same as
    data (each with name, description, in_config, not_assessed, inputs, outputs, constraints)."""

    def __init__(self, text, disciplines):
        self.text = text
        self.disciplines = disciplines

    def __getitem__(self, name):
        for d in self.disciplines:
            if d["name"] == name:
                return d
        raise KeyError(name)

    def __repr__(self):
        return f"<tandem.Description: {len(self.disciplines)} disciplines>"

    def __str__(self):
        return self.text


def describe(config=None):
    """Every discipline with its inputs, outputs and constraints, as ``tandem list [CONFIG]``:
    with a config (a path or a dict), the structure of its assembled model."""
    return Description(_tandem._list(config), _tandem._structure(config))


_EXIT_STATUS = {0: "ok", 3: "not_converged", 4: "constraint_violated"}


class OptimizeResult(_Document):
    """An optimisation (``tandem optimize CONFIG -o``): ``json`` is the CLI's result file,
    ``summary`` what it prints, ``exit_code`` its exit code (0 success, 3 not converged, 4 a
    constraint violated at the optimum)."""

    def __init__(self, exit_code, text, summary):
        super().__init__(exit_code, text)
        self.summary = summary

    @property
    def status(self):
        return _EXIT_STATUS.get(self.exit_code, str(self.exit_code))

    @property
    def success(self):
        return self.to_dict()["success"]

    @property
    def design(self):
        """The optimum: {design variable: value}."""
        return {v["name"]: v["value"] for v in self.to_dict()["design_variables"]}

    @property
    def objective(self):
        return self.to_dict()["objective"]["value"]

    def __repr__(self):
        return f"<tandem.OptimizeResult {self.to_dict()['name']}: {self.status}, objective {self.objective}>"


def optimize(config):
    """Optimises the design variables of a config's "optimization" section, as
    ``tandem optimize CONFIG``. Ctrl-C raises KeyboardInterrupt at once; the optimisation itself
    has no stop hook and finishes in a background thread, its result discarded."""
    return OptimizeResult(*_tandem._optimize(config))


class SweepResult:
    """A study run (``tandem sweep``): ``database`` (its path), ``report`` (what the CLI prints),
    ``exit_code``; ``frame()`` reads the database into a pandas DataFrame."""

    def __init__(self, exit_code, report, database):
        self.exit_code = exit_code
        self.report = report
        self.database = database

    def frame(self):
        return read_study(self.database)

    def metadata(self):
        return read_study_metadata(self.database)

    def __repr__(self):
        return f"<tandem.SweepResult {self.database}>"


_DATABASE_LINE = _re.compile(r"^database: (.*)$", _re.MULTILINE)


def sweep(study, jobs=None, db=None, base_config=None, restart=False, csv=None, progress="none"):
    """Runs a study file, as ``tandem sweep STUDY [-j JOBS] [--db DB] [--base-config FILE]
    [--restart] [--csv FILE] [--progress STYLE]``: the same cases, the same database.

    Recorded cases are skipped (resume), a changed study is refused unless ``restart``. Ctrl-C
    stops the study cleanly (cases in flight are finished and recorded) and raises
    KeyboardInterrupt; the same call resumes it. ``progress`` ("none", "lines", "bar", "auto")
    goes to standard error.
    """
    code, report = _tandem._sweep(study, base_config, jobs, restart, db, csv, progress)
    match = _DATABASE_LINE.search(report)
    database = match.group(1) if match else (None if db is None else _os.fspath(db))
    if code == 130:
        raise KeyboardInterrupt("study interrupted; the recorded cases are kept in "
                                f"{database} and the same call resumes it\n{report}")
    return SweepResult(code, report, database)


def read_study(database):
    """A study database's cases, ordered by case index, as a pandas DataFrame: case_index (the
    index), case_hash, status, iterations, message, seconds, recorded_at, the inputs, the
    outputs, margin:<constraint> and holds:<constraint> (as booleans). A NULL is NaN."""
    import pandas as pd

    with _closing(_sqlite3.connect(f"file:{_os.fspath(database)}?mode=ro", uri=True)) as connection:
        frame = pd.read_sql_query("SELECT * FROM cases ORDER BY case_index", connection,
                                  index_col="case_index")
    for column in frame.columns:
        if column.startswith("holds:"):
            frame[column] = frame[column] == 1
    return frame


def read_study_metadata(database):
    """A study database's metadata table as a dict (study hash, study and base config JSON,
    design, case count, engine version, run times, state)."""
    with _closing(_sqlite3.connect(f"file:{_os.fspath(database)}?mode=ro", uri=True)) as connection:
        return dict(connection.execute("SELECT key, value FROM metadata").fetchall())
