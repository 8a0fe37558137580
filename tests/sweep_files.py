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

# 2 rates x 3 draws: the 1e160 rad/s rows (points 3-5) are refused before they are
# integrated (a run estimated at 1e158 steps); the others integrate in one batch.
SIMULATE = f"""
scenario = {PAPER!r}
outputs = ["simulate", "modes.nutation_frequency"]
samples = 3
seed = 5
chunk = 6
[grid]
"simulation.duration" = ["0.02 s"]
"initial.alpha_rate" = ["0.01 rad/s", "1e160 rad/s"]
[random]
"rotor.spin" = {{ distribution = "normal", mean = "20000 rpm", std = "200 rpm" }}
"pendulum.offset" = {{ distribution = "log-uniform", low = "0.05 mm", high = "0.2 mm" }}
"""
