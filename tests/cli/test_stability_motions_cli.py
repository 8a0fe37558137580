"""``gyrocompass stability`` next to the direct resonance: every periodic motion with its
verdict in the single point's JSON, the combination tongue located by --combination,
and the bad uses of --combination refused in one line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gyrocompass.cli.main import main

PAPER = Path(__file__).resolve().parents[2] / "examples" / "paper.toml"


def test_the_point_lists_every_periodic_motion(capsys: pytest.CaptureFixture[str]) -> None:
    args = ["--axis", "sway", "--frequency", "3648.3018785 rad/s", "--amplitude", "1e-3 m/s^2"]
    assert main(["stability", str(PAPER), *args, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    motions = data["periodic_motions"]
    assert motions["verdict"] == "stable and unstable periodic motions coexist"
    assert [m["verdict"] for m in motions["motions"]] == ["unstable", "unstable", "stable"]
    # The top-level result is the motion continued from the rest point, the smallest.
    assert data["verdict"] == "unstable" and data["converged"]
    assert data["largest_exponent_1_s"] == pytest.approx(4.6e-8, rel=0.03)


def test_the_combination_tongue_is_located(capsys: pytest.CaptureFixture[str]) -> None:
    args = ["--axis", "sway", "--combination", "sum", "--amplitude", "1e-4 m/s^2", "--json"]
    assert main(["stability", str(PAPER), *args]) == 0
    data = json.loads(capsys.readouterr().out)
    # 44.6 first-order widths above the first order's centre (the analysis's own test
    # pins it against the Floquet engine).
    assert data["displacement_first_order_widths"] == pytest.approx(44.6, rel=0.01)
    assert abs(data["prediction_error_floquet_widths"]) < 0.25


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--combination", "sum", "--amplitude", "0..1 m/s^2"], "one positive amplitude"),
        (["--combination", "sum", "--amplitude", "1 m/s^2", "--frequency", "1 rad/s"], "drop"),
        (["--combination", "sum", "--amplitude", "1 deg", "--axis", "roll"], "--combination"),
        (["--amplitude", "1 m/s^2"], "--frequency is required"),
    ],
)
def test_bad_uses_one_line(
    args: list[str], fragment: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["stability", str(PAPER), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert fragment in err and len(err.splitlines()) == 1
