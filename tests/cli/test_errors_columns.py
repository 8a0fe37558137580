"""``errors`` says which formula each column is, its figure's title names the latitude
error it includes, and ``equilibrium`` names alpha* - delta the latitude error."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from gyrocompass.analysis.marine.speed_error import speed_error_table
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario
from gyrocompass.plots.errors import speed_error_figure

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
KNOT = 1852.0 / 3600.0


def test_errors_prints_the_formula_of_each_column(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(
        [
            "errors",
            str(EXAMPLES / "certify.toml"),
            "--latitudes",
            "81",
            "--speeds",
            "50",
            "--courses",
            "0",
        ]
    )
    out = capsys.readouterr().out
    assert code == 0
    assert "tan: speed error of tan d = v cos K/(R W cos phi + v sin K)" in out
    assert "sin: speed error of sin d = v cos K/(R W cos phi), K read as the compass heading" in out
    assert "latitude: classical latitude error" in out
    row = out.strip().splitlines()[-1].split()
    # lat kn course exact tan sin latitude classical diff: the table's 20.7 at 81 deg,
    # 50 kn, heading 0 in the sin column; 19.49 in the tan column (4 decimals printed).
    assert float(row[5]) == pytest.approx(20.7277, abs=1e-4)
    assert float(row[4]) == pytest.approx(19.4903, abs=1e-4)


def test_the_table_keeps_the_latitude_error_apart() -> None:
    scenario = load_scenario(EXAMPLES / "certify.toml")
    table = speed_error_table(scenario, [math.radians(45.0)], [70 * KNOT], [math.radians(90.0)])
    row = table.rows()[0]
    # classical = tan + latitude, to rounding.
    assert row["classical_deg"] == pytest.approx(
        row["speed_error_tangent_deg"] + row["latitude_error_deg"], abs=1e-12
    )
    # Damped, exact and classical differ at 45 deg, 70 kn, 090 by 0.150 deg of the
    # 0.716 deg latitude error (the Coriolis and transport tilt of the element), not by
    # 4e-3 of it (root finder: 1e-3 deg).
    assert row["latitude_error_deg"] == pytest.approx(-0.7162, abs=1e-3)
    assert abs(row["difference_deg"]) == pytest.approx(0.150, abs=1e-3)
    title = speed_error_figure(table).axes[0].get_title()
    assert "speed and latitude error" in title and "+ latitude error" in title


def test_equilibrium_names_the_latitude_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["equilibrium", str(EXAMPLES / "certify.toml")]) == 0
    line = next(x for x in capsys.readouterr().out.splitlines() if "alpha* - delta" in x)
    assert "(the latitude error" in line
