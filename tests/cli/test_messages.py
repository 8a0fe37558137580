"""Every refusal is one line naming what the user typed: the option (not the model's key
it sets), the rule and the value; a usage error too; a search without a result exits 1."""

from __future__ import annotations

from pathlib import Path

import pytest

from gyrocompass.cli.main import main

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
PAPER = str(EXAMPLES / "paper.toml")
SMALL = str(EXAMPLES / "certify-small.toml")


def refusal(capsys: pytest.CaptureFixture[str], argv: list[str], code: int = 2) -> str:
    """The one line on stderr of a command that ends with ``code`` and prints nothing."""
    assert main(argv) == code
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.splitlines()
    assert len(lines) == 1, captured.err
    return lines[0]


def variant(tmp_path: Path, name: str, *changes: tuple[str, str]) -> str:
    """examples/paper.toml with each ``(old, new)`` text replaced."""
    text = Path(PAPER).read_text(encoding="utf-8")
    for old, new in changes:
        assert old in text
        text = text.replace(old, new)
    path = tmp_path / f"{name}.toml"
    path.write_text(text, encoding="utf-8")
    return str(path)


# --- model keys set by options ---------------------------------------------------------


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (
            ["--frequency", "0 rad/s", "--amplitude", "1 m/s^2"],
            "--frequency: must be positive; got 0 rad/s",
        ),
        (  # a range that starts below zero, typed without '='
            ["--frequency", "-1..1rad/s", "--amplitude", "0..1m/s^2", "--grid", "3x3"],
            "--frequency: must be positive; got -1 rad/s",
        ),
        (
            ["--frequency", "7296 rad/s", "--amplitude", "100 deg", "--axis", "roll"],
            "--amplitude: must satisfy |amplitude| < 90 deg; got 100 deg",
        ),
    ],
)
def test_stability_names_the_option_not_the_excitation_key(
    capsys: pytest.CaptureFixture[str], options: list[str], message: str
) -> None:
    line = refusal(capsys, ["stability", PAPER, *options])
    assert line == f"gyrocompass stability: error: {message}"


def test_stability_refine_is_checked_before_the_output_directory(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "chart"
    argv = ["stability", PAPER, "--frequency", "1..2 rad/s", "--amplitude", "0..1 m/s^2"]
    line = refusal(capsys, [*argv, "--grid", "3x3", "--refine", "0 rad/s", "--out", str(out)])
    assert (
        line == "gyrocompass stability: error: --refine must be a positive tolerance; got '0 rad/s'"
    )
    assert not out.exists()


def test_stability_slow_advice_is_the_option(capsys: pytest.CaptureFixture[str]) -> None:
    # 7296 rad/s is twice the nutation: not slow, and the way out is to drop --slow.
    argv = ["stability", PAPER, "--frequency", "7296 rad/s", "--amplitude", "1 m/s^2", "--slow"]
    line = refusal(capsys, argv)
    assert line.startswith("gyrocompass stability: error: --frequency: 7296 rad/s is not slow")
    assert line.endswith("; drop --slow")


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--latitudes", "90"], "--latitudes: must satisfy |latitude| < 89 deg"),
        (["--latitudes", "0 30 -95"], "--latitudes: must satisfy |latitude| < 89 deg"),
        (["--speeds", "-5"], "--speeds must not be negative; got '-5' kn"),
    ],
)
def test_errors_names_the_grid_option_not_the_base_key(
    capsys: pytest.CaptureFixture[str], options: list[str], message: str
) -> None:
    line = refusal(capsys, ["errors", PAPER, *options])
    assert line.startswith(f"gyrocompass errors: error: {message}")


def test_errors_checks_the_latitudes_before_any_work(capsys: pytest.CaptureFixture[str]) -> None:
    # The last of many latitudes is bad: refused before the first equilibrium, with the
    # value received.
    many = " ".join(["10"] * 200 + ["-89.5"])
    line = refusal(
        capsys, ["errors", PAPER, "--latitudes", many, "--speeds", "5", "--courses", "0"]
    )
    assert line.startswith("gyrocompass errors: error: --latitudes: must satisfy |latitude| < 89")
    assert line.endswith("got -89.5 deg")


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--latitude", "-95deg"], "--latitude: must satisfy |latitude| < 89 deg"),
        (["--acceleration", "-1 m/s^2"], "--acceleration must not be negative; got '-1 m/s^2'"),
    ],
)
def test_errors_rolling_options_are_named(
    capsys: pytest.CaptureFixture[str], options: list[str], message: str
) -> None:
    line = refusal(capsys, ["errors", SMALL, "--rolling", *options])
    assert line.startswith(f"gyrocompass errors: error: {message}")


def test_approximate_blames_the_files_duration(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # A 1 ms window holds fewer than 16 nutation periods (1.7 ms each): the file's key
    # set it, and --duration is the way to change it.
    short = variant(tmp_path, "short", ('duration = "1 s"', 'duration = "1 ms"'))
    line = refusal(capsys, ["approximate", short])
    assert line.startswith(
        f"gyrocompass approximate: error: {short}: simulation.duration: must span at least "
        "16 nutation periods"
    )
    assert "--duration" in line


# --- empty names ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["simulate", PAPER, "--out", ""], "--out must name a directory; got ''"),
        (["simulate", ""], "SCENARIO.toml must name a file; got ''"),
        (["equilibrium", " "], "SCENARIO.toml must name a file; got ' '"),
        (["errors", PAPER, "--plot", ""], "--plot must name a file, not a directory; got ''"),
        (["certify", SMALL, "--report", ""], "--report must name a directory; got ''"),
        (["sweep", "", "--serial"], "SWEEP.toml must name a file; got ''"),
    ],
)
def test_an_empty_name_is_refused_not_taken_for_the_default(
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    argv: list[str],
    message: str,
) -> None:
    monkeypatch.chdir(tmp_path)  # where a default output directory would appear
    command = argv[0]
    assert refusal(capsys, argv) == f"gyrocompass {command}: error: {message}"
    assert list(tmp_path.iterdir()) == []


# --- usage errors ---------------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "line"),
    [
        (
            ["simulate", PAPER, "--tolerance", "abc"],
            "gyrocompass simulate: error: argument --tolerance: invalid float value: 'abc'; "
            "see gyrocompass simulate --help",
        ),
        (
            ["simulate"],
            "gyrocompass simulate: error: the following arguments are required: "
            "SCENARIO.toml; see gyrocompass simulate --help",
        ),
        (
            ["stability", PAPER, "--frequency", "1 rad/s", "--amplitude", "1 m/s^2", "--axis", "x"],
            "gyrocompass stability: error: argument --axis: invalid choice: 'x' (choose from "
            "'heave', 'sway', 'surge', 'roll', 'pitch', 'yaw'); see gyrocompass stability --help",
        ),
    ],
)
def test_a_usage_error_is_one_line(
    capsys: pytest.CaptureFixture[str], argv: list[str], line: str
) -> None:
    assert refusal(capsys, argv) == line


def test_no_command_is_one_line_listing_them(capsys: pytest.CaptureFixture[str]) -> None:
    line = refusal(capsys, [])
    assert line.startswith("gyrocompass: error: a command is required, one of simulate, ")
    assert line.endswith("; see gyrocompass --help")


# --- values that start with '-' --------------------------------------------------------


def test_a_negative_grid_is_refused_for_its_sign(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["stability", PAPER, "--frequency", "1..2 rad/s", "--amplitude", "0..1 m/s^2"]
    line = refusal(capsys, [*argv, "--grid", "-3x3"])
    assert line == "gyrocompass stability: error: --grid: sizes must be positive integers; got -3x3"


def test_a_southern_design_latitude(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["design", PAPER, "--schuler-latitude", "-45deg"]) == 0
    south = capsys.readouterr().out
    assert "Schuler tuning at latitude -45 deg" in south
    # The tuning depends on the latitude through cos and sin^2 alone, as the north's.
    assert main(["design", PAPER, "--schuler-latitude", "45deg"]) == 0
    north = capsys.readouterr().out
    assert south.splitlines()[1:] == north.splitlines()[1:]


# --- a computation without a result ----------------------------------------------------


@pytest.mark.parametrize("command", ["equilibrium", "modes"])
def test_no_equilibrium_is_a_failed_computation(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], command: str
) -> None:
    # A free gyroscope at rest at 85 deg: its axis would point along the Earth's, beyond
    # the suspension's 80 deg.  A valid scenario whose search fails: exit 1, not 2.
    free = variant(
        tmp_path,
        "free",
        ('offset = "0.1 mm"', 'offset = "0 mm"'),
        ('latitude = "60 deg"', 'latitude = "85 deg"'),
        ('speed = "100 km/h"', 'speed = "0 km/h"'),
    )
    line = refusal(capsys, [command, free], code=1)
    assert line.startswith(
        f"gyrocompass {command}: failed: no equilibrium with |beta| < 80 deg found near the "
        "classical guess"
    )


class _Stopped:
    """A run that ended before its end, as the solvers report one that failed."""

    completed = False
    message = "the integrator failed at t = 1 s"


@pytest.mark.parametrize(
    ("module", "options", "what"),
    [
        ("schuler", ["--manoeuvres"], "the manoeuvre's simulation"),
        (
            "rolling_measured",
            ["--rolling", "--measure", "--periods", "6"],
            "the rolling simulation",
        ),
    ],
)
def test_a_simulation_that_fails_is_a_failed_computation(
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    module: str,
    options: list[str],
    what: str,
) -> None:
    # The scenario and the options are valid: a run that fails is the computation's, exit 1.
    import importlib

    analysis = importlib.import_module(f"gyrocompass.analysis.marine.{module}")
    monkeypatch.setattr(analysis, "simulate", lambda *args, **kwargs: _Stopped())
    argv = ["errors", SMALL, "--latitudes", "45", "--speeds", "10", "--courses", "45", *options]
    assert main([*argv, "--json"]) == 1
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.splitlines() == [
        f"gyrocompass errors: failed: {what} did not complete: {_Stopped.message}"
    ]


@pytest.mark.parametrize(
    ("argv", "line"),
    [
        (
            ["design", PAPER, "--schuler-latitude", "-90deg"],
            "gyrocompass design: error: --schuler-latitude must satisfy |latitude| < 89 deg; "
            "got -90 deg",
        ),
        (
            ["certify", SMALL, "--latitude", "-95deg"],
            "gyrocompass certify: error: --latitude must satisfy |latitude| < 89 deg; got -95 deg",
        ),
    ],
)
def test_a_latitude_beyond_89_deg_is_refused_in_degrees(
    capsys: pytest.CaptureFixture[str], argv: list[str], line: str
) -> None:
    assert refusal(capsys, argv) == line


def test_an_unknown_argument_is_blamed_on_its_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert refusal(capsys, ["equilibrium", PAPER, "--bogus", "-3"]) == (
        "gyrocompass equilibrium: error: unrecognized arguments: --bogus -3; "
        "see gyrocompass equilibrium --help"
    )


def test_manoeuvres_need_a_speed_to_stop_from(capsys: pytest.CaptureFixture[str]) -> None:
    # Stopping a ship at rest changes nothing: the stop's run would last its 1e12-s
    # horizon.  Refused naming the option, before any work.
    line = refusal(capsys, ["errors", PAPER, "--manoeuvres", "--speeds", "0"])
    assert line == (
        "gyrocompass errors: error: --manoeuvres stops the ship from the largest of --speeds, "
        "which must be above 0; got '0' kn"
    )


def test_a_manoeuvre_that_changes_nothing_is_refused() -> None:
    from dataclasses import replace

    from gyrocompass.analysis.marine.schuler import ballistic_deflection
    from gyrocompass.cli._common import load
    from gyrocompass.model import InputError, Leg

    sc = load(PAPER)
    at_rest = replace(sc, base=replace(sc.base, speed=0.0))
    with pytest.raises(InputError, match="needs a leg that changes the speed or the course"):
        ballistic_deflection(at_rest, Leg.speed_change(0.0, 0.5))
