"""The example scripts run: the scipy optimum agrees with tandem optimize, the trade study draws
its figure."""

import os
import subprocess
import sys

from conftest import ROOT


def run(script, *args, cwd):
    process = subprocess.run([sys.executable, str(ROOT / "scripts" / script), *map(str, args)],
                             cwd=cwd, capture_output=True, text=True, timeout=240,
                             env=dict(os.environ, MPLBACKEND="Agg"))
    return process


def test_scipy_optimize_agrees_with_tandem_optimize(tmp_path):
    process = run("example_scipy_optimize.py", cwd=tmp_path)
    assert process.returncode == 0, process.stdout + process.stderr
    assert "agree with tandem optimize" in process.stdout


def test_trade_study_draws_its_figure(tmp_path):
    figure = tmp_path / "trade.png"
    process = run("example_trade_study.py", "--count", 11, "--output", figure, "--csv",
                  tmp_path / "trade.csv", cwd=tmp_path)
    assert process.returncode == 0, process.stdout + process.stderr
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert figure.stat().st_size > 20_000
    assert (tmp_path / "trade.csv").read_text().count("\n") == 122
    assert "121 designs" in process.stdout
