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
