"""``gyrocompass errors --rolling``: the rolling table as JSON and a figure, the same
numbers as the API, and one-line errors before any work."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import pytest

from gyrocompass.analysis.marine.rolling import RollingMotion, rolling_error
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario

SMALL = Path(__file__).parents[2] / "examples" / "certify-small.toml"
ARGS = ["errors", str(SMALL), "--latitudes", "70", "--speeds", "0", "--courses", "0 45"]


def test_rolling_json_and_plot_match_the_api(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    png = tmp_path / "rolling.png"
    argv = [*ARGS, "--rolling", "--roll", "1 deg", "--periods", "6 15", "--latitude", "70 deg"]
    argv += ["--acceleration", "0.044 m/s^2", "--json", "--rolling-plot", str(png)]
    assert main(argv) == 0
    rows = json.loads(capsys.readouterr().out)["rolling_error"]
    assert [(r["period_s"], r["course_deg"]) for r in rows] == [
        (6.0, 0.0),
        (6.0, 45.0),
        (15.0, 0.0),
        (15.0, 45.0),
    ]
    assert png.stat().st_size > 1000
    # The degrees and units at the edge are those of the API in SI.
    sc = load_scenario(SMALL)
    sc = replace(sc, base=replace(sc.base, latitude=math.radians(70.0)))
    motion = RollingMotion.with_acceleration(15.0, math.radians(1.0), 0.0, 0.0, 0.044)
    api = rolling_error(sc, motion, math.radians(45.0))
    row = rows[3]
    assert row["error_deg"] == pytest.approx(math.degrees(api.error), rel=1e-9)
    assert row["height_m"] == pytest.approx(motion.height, rel=1e-12)
    assert row["max_horizontal_acceleration_m_s2"] == pytest.approx(0.044, rel=1e-12)
    # 1 deg of roll on heading 45 deg at 70 deg: 7.76 deg west, the classical formula's
    # within 1e-3 (its second order at this tilt; tests/analysis/marine/test_rolling.py).
    assert row["error_deg"] == pytest.approx(row["classical_error_deg"], rel=1e-3)
    assert 7.0 < row["error_deg"] < 8.5


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--periods", "6 x"], "--periods must be numbers"),
        (["--periods", "-6"], "--periods must be positive numbers of s; got '-6'"),
        (["--roll", "5 m"], "--roll"),
        (["--roll", "0 deg"], "--rolling needs --roll or --pitch other than 0"),
        (["--height", "2 m", "--acceleration", "0.2 m/s^2"], "not allowed with"),
    ],
)
def test_bad_rolling_options_are_one_line(
    extra: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main([*ARGS, "--rolling", *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err
    assert len(err.splitlines()) == 1 or "usage" in err


def test_rolling_measure_simulates_each_point(capsys: pytest.CaptureFixture[str]) -> None:
    # --measure adds a simulation of each point: 8 h of rolling from the settle point,
    # the mean azimuth over the last hour.  It is a second, independent route to the
    # error (an integration of the equations against the harmonic balance's periodic
    # motion): they agree within 0.5 % (the mean over a window that still holds some of
    # the swing the rolling starts; tests/analysis/marine/test_rolling.py bounds the same).
    argv = ["errors", str(SMALL), "--latitudes", "70", "--speeds", "0", "--courses", "45"]
    argv += ["--rolling", "--roll", "1 deg", "--periods", "15", "--latitude", "70 deg"]
    argv += ["--acceleration", "0.044 m/s^2", "--measure"]
    assert main([*argv, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    (row,) = out["rolling_error"]
    (measured,) = out["rolling_error_measured"]
    assert (measured["period_s"], measured["course_deg"]) == (15.0, 45.0)
    assert measured["duration_s"] == 8 * 3600.0 and measured["window_s"] == 3600.0
    assert measured["model"].startswith("exact")  # the 10 rad/s nutation: auto's choice
    assert measured["settle_point_deg"] == pytest.approx(row["settle_point_deg"], rel=1e-12)
    assert measured["error_deg"] == pytest.approx(row["error_deg"], rel=5e-3)
    # The table prints the measured column beside the others.
    assert main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    header = next(i for i, line in enumerate(lines) if "measured" in line)
    assert lines[header + 1].split()[-1] == f"{measured['error_deg']:.4f}"


@pytest.mark.parametrize(
    ("option", "where", "message"),
    [
        ("--plot", ".", "--plot must name a file, not a directory"),
        ("--rolling-plot", "missing/rolling.png", "--rolling-plot must be in a directory that"),
    ],
)
def test_figure_files_are_checked_before_the_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], option: str, where: str, message: str
) -> None:
    argv = [*ARGS, "--rolling", "--roll", "1 deg", "--periods", "6", option, str(tmp_path / where)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err
