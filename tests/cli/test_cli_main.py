"""The command dispatcher and the shared helpers: version, usage, warnings, progress."""

from __future__ import annotations

from importlib.metadata import version
from pathlib import Path

import pytest

from gyrocompass.cli import _common, simulate
from gyrocompass.cli.main import COMMANDS, build_parser, main

PAPER = str(Path(__file__).resolve().parents[2] / "examples" / "paper.toml")


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--version"]) == 0
    assert capsys.readouterr().out == f"gyrocompass {version('gyrocompass')}\n"


def test_no_command_prints_usage_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    assert "simulate" in capsys.readouterr().err


def test_usage_error_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["simulate"]) == 2  # SCENARIO missing: argparse's own message
    assert "SCENARIO.toml" in capsys.readouterr().err


def test_listed_commands_register_their_handlers() -> None:
    assert "gyrocompass.cli.simulate" in COMMANDS
    args = build_parser().parse_args(["simulate", "x.toml", "--json"])
    assert args.handler is simulate.run
    assert (args.command, args.scenario, args.json, args.no_plots) == (
        "simulate",
        "x.toml",
        True,
        False,
    )


def test_physics_warning_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = Path(PAPER).read_text(encoding="utf-8").replace('"100 km/h"', '"300 m/s"')
    path = tmp_path / "fast.toml"
    path.write_text(text, encoding="utf-8")
    code = main(["simulate", str(path), "--duration", "1 ms", "--out", str(tmp_path), "--no-plots"])
    err = capsys.readouterr().err
    assert code == 0
    lines = [line for line in err.splitlines() if "warning" in line]
    assert len(lines) == 1 and lines[0].startswith("gyrocompass: warning: base.speed reaches 300")


def test_quantity_option_names_the_option() -> None:
    assert _common.quantity("2 min", "time", "--duration") == 120.0
    assert _common.quantity(None, "time", "--duration") is None
    with pytest.raises(_common.ScenarioError, match=r"^--duration: expected a duration"):
        _common.quantity("2 m", "time", "--duration")
