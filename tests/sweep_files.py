"""Small sweep files over the paper's example, shared by the sweep tests."""

from __future__ import annotations

from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
PAPER = str(EXAMPLES / "paper.toml")

# 3 x 4 grid, cheap outputs (no integration); chunks of 2 so that a run has 6 parts.
GRID = f"""
name = "grid"
scenario = {PAPER!r}
outputs = ["equilibrium.alpha", "equilibrium.beta", "modes.nutation_frequency", "modes.stable"]
chunk = 2

[grid]
"base.latitude" = {{ start = "10 deg", stop = "70 deg", num = 3 }}
base.course = ["0 deg", "90 deg", "180 deg", "4.5 rad"]
"""
