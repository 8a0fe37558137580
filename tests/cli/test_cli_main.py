"""The command dispatcher and the shared helpers: version, usage, warnings, progress."""

from __future__ import annotations

import subprocess
import sys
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


def test_summaries_in_commands_are_the_modules_own() -> None:
    # --help lists the commands by the summaries of COMMANDS without importing them.
    full = build_parser()
    registered = {a.dest: a.help for a in full._subparsers._group_actions[0]._choices_actions}  # type: ignore[union-attr]
    listed = {name: text for cmds in COMMANDS.values() for name, text in cmds.items()}
    assert registered == listed


def test_help_imports_no_numerics_and_states_the_exit_codes() -> None:
    probe = (
        "import sys, contextlib, io\n"
        "from gyrocompass.cli.main import main\n"
        "out = io.StringIO()\n"
        "with contextlib.redirect_stdout(out):\n"
        "    code = main(['--help'])\n"
        "heavy = [m for m in ('numpy', 'scipy', 'sympy', 'pint', 'heyoka') if m in sys.modules]\n"
        "print(code, heavy, out.getvalue().replace(chr(10), ' '))\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert done.stdout.startswith("0 [] ")
    text = " ".join(done.stdout.split())
    assert "exit status: 0 success; 1 a computation failed; 2 bad input" in text
    assert "130 interrupted" in text


def test_the_parser_for_one_command_is_complete() -> None:
    args = build_parser(["modes", "x.toml"]).parse_args(["modes", "x.toml"])
    assert args.command == "modes" and callable(args.handler)
