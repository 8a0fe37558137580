"""Options whose value would be silently replaced or could never be met are refused in
one line naming the option, before any work."""

from __future__ import annotations

from pathlib import Path

import pytest

from gyrocompass.cli.main import main

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
PAPER = str(EXAMPLES / "paper.toml")


def test_a_zero_turn_rate_is_refused_not_replaced_by_3_deg_per_s(
    capsys: pytest.CaptureFixture[str],
) -> None:
    # It used to be `rate or radians(3)`: a turn at 0 deg/s gave the 3 deg/s answer.
    argv = ["errors", str(EXAMPLES / "certify-small.toml"), "--latitudes", "45"]
    argv += ["--speeds", "10", "--courses", "0", "--manoeuvres", "--turn-rate", "0 deg/s"]
    assert main(argv) == 2
    assert capsys.readouterr().err == (
        "gyrocompass errors: error: --turn-rate must be a finite rate other than 0 (a turn "
        "at 0 never ends); got '0 deg/s'\n"
    )


def test_a_turn_too_slow_to_simulate_is_refused_before_any_work(
    capsys: pytest.CaptureFixture[str],
) -> None:
    # 180 deg at 1e-12 deg/s lasts 1.8e14 s: 8.6e14 steps of the 10 rad/s nutation (3 a
    # period).  It used to run without end (and a turn beyond 1e12 s was cut there).
    argv = ["errors", str(EXAMPLES / "certify-small.toml"), "--latitudes", "45"]
    argv += ["--speeds", "10", "--courses", "0", "--manoeuvres", "--turn-rate", "1e-12 deg/s"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(
        "gyrocompass errors: error: --turn-rate: a 180 deg turn at 1e-12 deg/s lasts 1.8e+14 s"
    )
    assert "more than the 24 h a run may take" in err and err.count("\n") == 1


@pytest.mark.parametrize("command", ["simulate", "stability"])
@pytest.mark.parametrize("limit", ["-1 s", "0 s", "-0 h"])
def test_a_max_run_time_no_run_can_meet_is_refused(
    command: str, limit: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = [command, PAPER, "--max-run-time", limit, "--out", str(tmp_path / "out")]
    if command == "stability":
        argv += ["--frequency", "7296.6 rad/s", "--amplitude", "1 m/s^2"]
    assert main(argv) == 2
    assert capsys.readouterr().err == (
        f"gyrocompass {command}: error: --max-run-time must be a positive, finite duration; "
        f"got {limit!r}\n"
    )
    assert not (tmp_path / "out").exists()


def test_a_refinement_finer_than_floating_point_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # At 7296.7 rad/s doubles are 9.1e-13 apart: a bracket never gets below 1e-20 rad/s,
    # and the bisection would halve it for ever.
    argv = ["stability", PAPER, "--frequency", "7296.6..7296.7 rad/s", "--amplitude"]
    argv += ["0..10 m/s^2", "--grid", "4x3", "--refine", "1e-20 rad/s"]
    assert main([*argv, "--out", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err == (
        "gyrocompass stability: error: --refine must be at least 3.64e-12 rad/s, what "
        "floating point resolves at 7296.7 rad/s (a finer bisection never ends); got "
        "'1e-20 rad/s'\n"
    )


@pytest.mark.parametrize(
    ("lists", "message"),
    [
        (
            ["--latitudes", " ".join(["45"] * 401), "--speeds", " ".join(["1"] * 250)],
            "--latitudes, --speeds, --courses: the speed error table would have 401 "
            "--latitudes x 250 --speeds x 1 --courses = 100,250 rows, more than 100,000",
        ),
        (
            ["--rolling", "--periods", " ".join(["6"] * 10_001)],
            "--periods, --courses: the rolling table would have 10,001 --periods x 1 "
            "--courses = 10,001 rows, more than 10,000",
        ),
    ],
)
def test_a_table_too_large_is_refused_before_any_work(
    lists: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["errors", str(EXAMPLES / "certify-small.toml"), "--courses", "0"]
    defaults = ["--latitudes", "45", "--speeds", "0"]
    assert main([*argv, *defaults, *lists]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"gyrocompass errors: error: {message}") and err.count("\n") == 1
