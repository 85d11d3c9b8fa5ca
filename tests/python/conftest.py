"""Shared fixtures of the Python module's tests (tests/python, run by ctest: python/CMakeLists.txt).

The module comes from PYTHONPATH (<build>/python) and the CLI it is compared with from TANDEM_BIN;
both default to the build directory `build`.
"""

import copy
import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
if not any(pathlib.Path(p, "tandem", "__init__.py").exists() for p in sys.path if p):
    sys.path.insert(0, str(ROOT / "build" / "python"))

# The example scripts run in other directories: the module's path made absolute for them.
os.environ["PYTHONPATH"] = os.pathsep.join(
    str(pathlib.Path(p).resolve()) for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p) \
    or str(ROOT / "build" / "python")

import tandem  # noqa: E402

TANDEM_BIN = str(pathlib.Path(os.environ.get("TANDEM_BIN", ROOT / "build" / "app" / "tandem")).resolve())


def run_cli(*args, cwd=ROOT, check_codes=(0, 3, 4)):
    """Runs the tandem CLI; returns (exit code, stdout, stderr)."""
    process = subprocess.run([TANDEM_BIN, *map(str, args)], cwd=cwd, capture_output=True,
                             text=True, timeout=300)
    assert process.returncode in check_codes, process.stderr
    return process.returncode, process.stdout, process.stderr


def load(name):
    return json.loads((ROOT / "configs" / name).read_text())


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def wigeon_fast_dict():
    """configs/wigeon.json without the controller tuning (0.1 s per design): the design loop,
    the derivatives and the open-loop dynamics, about 1 ms per design."""
    config = load("wigeon.json")
    del config["cruise_control"]
    return config


@pytest.fixture(scope="session")
def wigeon_fast(wigeon_fast_dict):
    return tandem.Problem(wigeon_fast_dict)


@pytest.fixture
def fast_config_file(tmp_path, wigeon_fast_dict):
    path = tmp_path / "wigeon_fast.json"
    path.write_text(json.dumps(wigeon_fast_dict, indent=2))
    return path


def deep(value):
    return copy.deepcopy(value)
