"""The figures' process of ``paper --report`` loads what drawing needs and no more: no
analysis package, no SciPy, no heyoka (each a fraction of a second of CPU per run)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import gyrocompass
from gyrocompass.analysis.approximation.roots import ROUNDING
from gyrocompass.plots._display import ROUNDING as SHOWN_ROUNDING

SRC = str(Path(gyrocompass.__file__).resolve().parents[1])


def test_the_figures_process_loads_no_analysis_and_no_scipy() -> None:
    probe = (
        "import json, sys\n"
        "sys.stdin = open(__import__('os').devnull)\n"
        "import gyrocompass.plots.draw as d\n"
        "d.main()\n"
        "print(json.dumps(sorted(sys.modules)))\n"
    )
    env = {**os.environ, "PYTHONPATH": SRC}
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, env=env, check=True
    )
    heavy = ("gyrocompass.analysis", "scipy", "heyoka", "sympy")
    loaded = [m for m in json.loads(done.stdout) if m.split(".")[0] in heavy or m in heavy]
    loaded += [m for m in json.loads(done.stdout) if m.startswith("gyrocompass.analysis")]
    assert loaded == []


def test_the_figures_zero_rule_is_the_text_outputs_one() -> None:
    assert SHOWN_ROUNDING == ROUNDING
