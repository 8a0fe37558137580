"""The installed console script and ``python -m``: real processes, real exit codes."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

PAPER = str(Path(__file__).resolve().parents[2] / "examples" / "paper.toml")


def test_console_script_and_module(tmp_path: Path) -> None:
    # The installed console script and `python -m` run the same main(); one good run and
    # one rejected file, in real processes.
    script = Path(sys.executable).with_name("gyrocompass")
    command = [str(script)] if script.exists() else [sys.executable, "-m", "gyrocompass.cli.main"]
    env = {**os.environ, "PYTHONWARNINGS": "error"}
    good = subprocess.run(
        [*command, "simulate", PAPER, "--duration", "0.02 s", "--json", "--no-plots",
         "--out", str(tmp_path / "o")],
        capture_output=True, text=True, env=env, check=False, timeout=120,
    )  # fmt: skip
    assert good.returncode == 0, good.stderr
    summary = json.loads(good.stdout)
    assert summary["t_end_s"] == 0.02 and len(summary["final_state"]) == 4

    bad = subprocess.run(
        [sys.executable, "-m", "gyrocompass.cli.main", "simulate", str(tmp_path / "none.toml")],
        capture_output=True, text=True, env=env, check=False, timeout=120,
    )  # fmt: skip
    assert bad.returncode == 2
    assert bad.stdout == ""
    assert bad.stderr.strip().count("\n") == 0 and "Traceback" not in bad.stderr
    assert "cannot read the file" in bad.stderr
