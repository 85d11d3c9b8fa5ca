"""cmake --install puts a package that imports and runs on its own (no build tree on the path)."""

import os
import subprocess
import sys

import pytest

from conftest import ROOT


def test_cmake_install(tmp_path):
    build = os.environ.get("TANDEM_BUILD_DIR")
    if not build:
        pytest.skip("TANDEM_BUILD_DIR (set by ctest) names the build to install")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True, timeout=120)
    packages = list(prefix.glob("lib/python3*/*-packages/tandem/__init__.py"))
    assert len(packages) == 1, list(prefix.rglob("*"))
    environment = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    environment["PYTHONPATH"] = str(packages[0].parent.parent)
    process = subprocess.run(
        [sys.executable, "-c", "import tandem; r = tandem.converge('configs/wigeon.json'); "
         "print(tandem.__file__); print(r.status)"],
        cwd=ROOT, env=environment, capture_output=True, text=True, timeout=120)
    assert process.returncode == 0, process.stderr
    file, status = process.stdout.split()
    assert file.startswith(str(prefix)) and status == "converged"
