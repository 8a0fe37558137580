"""``gyrocompass errors``: the speed error table, the manoeuvre deflections and the
intercardinal rolling error that a navigator reads."""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from typing import Any

from gyrocompass.cli import _common


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "errors",
        help="speed error table (exact vs classical) and manoeuvre deflections",
        description=(
            "Tabulate the steady deviation of SCENARIO's instrument over latitude x speed x "
            "course from the exact equilibrium beside the classical speed error; with "
            "--manoeuvres also the ballistic deflection of a stop and of a 180 deg turn at "
            "the scenario's latitude, exact against the classical formula; with --rolling "
            "also the rolling error: the mean azimuth of the periodic motion on a rolling "
            "and pitching deck against the static settle point, per period and course, "
            "beside the classical second-order formula (and, with --measure, a simulation)."
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument("--latitudes", default="0 30 45 60 70", help="deg (default 0 30 45 60 70)")
    parser.add_argument("--speeds", default="5 10 20 30", help="kn (default 5 10 20 30)")
    parser.add_argument("--courses", default="0 45 90 135 180", help="deg")
    parser.add_argument("--manoeuvres", action="store_true", help="simulate a stop and a turn")
    parser.add_argument("--turn-rate", default="3 deg/s", help="rate of the 180 deg turn")
    parser.add_argument("--plot", metavar="FILE.png", help="write a figure of the table")
    rolling = parser.add_argument_group("rolling error (--rolling)")
    rolling.add_argument("--rolling", action="store_true", help="tabulate the rolling error")
    rolling.add_argument("--roll", default="5 deg", help="roll amplitude (default 5 deg)")
    rolling.add_argument("--pitch", default="0 deg", help="pitch amplitude (default 0 deg)")
    rolling.add_argument("--pitch-phase", default="0 deg", help="pitch's lead over the roll")
    rolling.add_argument("--periods", default="6 10.5 15", help="s (default 6 10.5 15)")
    rolling.add_argument("--latitude", help="latitude of the rolling table (default: scenario's)")
    place = rolling.add_mutually_exclusive_group()
    place.add_argument("--height", help="compass above the roll centre (default: base.lever_arm)")
    place.add_argument(
        "--acceleration", help="largest horizontal acceleration at the compass, e.g. 0.22 m/s^2"
    )
    rolling.add_argument(
        "--measure", action="store_true", help="also simulate each point (--model auto, 8 h)"
    )
    rolling.add_argument("--rolling-plot", metavar="FILE.png", help="error against course")
    parser.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    parser.set_defaults(handler=run)


#: What each column of the speed error table is, printed above it.
COLUMNS = (
    "exact: the settle point alpha* of the full equations (damping, Coriolis included)",
    "tan: speed error of tan d = v cos K/(R W cos phi + v sin K), K the course",
    "sin: speed error of sin d = v cos K/(R W cos phi), K read as the compass heading "
    "(manufacturers' tables)",
    "latitude: classical latitude error of the damping, -c_t tan phi/(m l g)",
    "classical = tan + latitude; diff = exact - classical",
)


#: Most rows of the speed error table (an equilibrium each, about a millisecond) and of
#: the rolling table (a harmonic balance each, about a tenth of a second).
MAX_TABLE_ROWS, MAX_ROLLING_ROWS = 100_000, 10_000


def _check_size(counts: dict[str, int], limit: int, what: str) -> None:
    """Refuse, before any work, a table of more than ``limit`` rows, naming the options
    whose lists make it (``counts``: option → number of values)."""
    from gyrocompass.model import InputError

    rows = math.prod(counts.values())
    if rows > limit:
        sizes = " x ".join(f"{n:,} {option}" for option, n in counts.items())
        raise InputError(
            f"{', '.join(counts)}: the {what} would have {sizes} = {rows:,} rows, more than "
            f"{limit:,}; give fewer values"
        )


def _check_turn(scenario: Any, rate: float, text: str) -> None:
    """Refuse a 180 deg turn whose exact run would take longer than a ``simulate`` run
    may (the integrator's steps estimated from the scenario alone), naming --turn-rate."""
    from dataclasses import replace

    from gyrocompass.model import InputError
    from gyrocompass.solvers.estimate import estimate_run

    duration = math.pi / abs(rate)
    quiet = replace(scenario, base=replace(scenario.base, legs=(), harmonics=()))
    est = estimate_run(quiet, duration=duration, output_step=duration, calibrate=False)
    if not est.reference_seconds <= _common.MAX_RUN_TIME:
        raise InputError(
            f"--turn-rate: a 180 deg turn at {text} lasts {duration:.3g} s, about "
            f"{est.steps:.2g} integrator steps ({_common.wall_time(est.reference_seconds)}), "
            f"more than the {_common.MAX_RUN_TIME_TEXT} a run may take; turn faster"
        )


def _numbers(text: str, option: str) -> list[float]:
    from gyrocompass.model import InputError

    try:
        values = [float(x) for x in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(f"{option} must be numbers separated by spaces; got {text!r}") from None
    if not values or not all(math.isfinite(v) for v in values):
        raise InputError(f"{option} must be finite numbers separated by spaces; got {text!r}")
    return values


@dataclass(frozen=True)
class _Grid:
    """The speed error table's axes in SI, and the rate of the 180 deg turn."""

    latitudes: list[float]
    speeds: list[float]
    courses: list[float]
    turn_rate: float


def _grid(args: argparse.Namespace) -> _Grid:
    """The table's options and --turn-rate in SI, checked before any work."""
    from gyrocompass.model import InputError

    lat = [math.radians(x) for x in _numbers(args.latitudes, "--latitudes")]
    knots = _numbers(args.speeds, "--speeds")
    if min(knots) < 0.0:  # said in the knots typed, not in the model's m/s
        raise InputError(f"--speeds must not be negative; got {args.speeds!r} kn")
    if args.manoeuvres and max(knots) == 0.0:  # no speed to stop from
        raise InputError(
            "--manoeuvres stops the ship from the largest of --speeds, which must be above "
            f"0; got {args.speeds!r} kn"
        )
    spd = [x * 1852.0 / 3600.0 for x in knots]
    crs = [math.radians(x) for x in _numbers(args.courses, "--courses")]
    rate = _common.quantity(args.turn_rate, "angular_rate", "--turn-rate")
    assert rate is not None  # the option has a default
    if args.manoeuvres and not (math.isfinite(rate) and rate != 0.0):
        # A turn at no rate never ends: there is no 180 deg turn to simulate.
        raise InputError(
            f"--turn-rate must be a finite rate other than 0 (a turn at 0 never ends); "
            f"got {args.turn_rate!r}"
        )
    return _Grid(lat, spd, crs, rate)


def _check_sizes(grid: _Grid, rolling: dict[str, object] | None) -> None:
    """Refuse, before any work, a speed error or rolling table with too many rows."""
    counts = {
        "--latitudes": len(grid.latitudes),
        "--speeds": len(grid.speeds),
        "--courses": len(grid.courses),
    }
    _check_size(counts, MAX_TABLE_ROWS, "speed error table")
    if rolling is not None:
        periods = rolling["periods"]
        assert isinstance(periods, list)
        counts = {"--periods": len(periods), "--courses": len(grid.courses)}
        _check_size(counts, MAX_ROLLING_ROWS, "rolling table")


def run(args: argparse.Namespace) -> int:
    from gyrocompass.analysis.marine.speed_error import speed_error_table

    grid = _grid(args)
    rolling = _rolling_options(args) if args.rolling else None
    _check_sizes(grid, rolling)
    # The figures' files are checked before the work, not after it.
    plot = _common.output_file(args.plot, "--plot") if args.plot is not None else None
    rolling_plot = (
        _common.output_file(args.rolling_plot, "--rolling-plot")
        if args.rolling_plot is not None
        else None
    )
    scenario = _common.load(args.scenario)
    _check_bases(scenario, grid.latitudes, grid.speeds, grid.courses, rolling)
    if args.manoeuvres:
        _check_turn(scenario, grid.turn_rate, args.turn_rate)
    table = speed_error_table(scenario, grid.latitudes, grid.speeds, grid.courses)
    out: dict[str, object] = {"scenario": scenario.name, "speed_error": table.rows()}
    if args.manoeuvres:
        out.update(_manoeuvres(scenario, grid))
    if plot is not None:
        from gyrocompass.plots.errors import plot_speed_errors

        _common.note(f"wrote {plot_speed_errors(table, plot)}")
    roll_table = None
    if rolling is not None:
        roll_table = _rolling_output(scenario, rolling, grid.courses, rolling_plot, out)
    if args.json:
        _common.print_json(out)
        return 0
    _print_report(scenario.name, table, out, rolling=roll_table is not None)
    return 0


def _manoeuvres(scenario: Any, grid: _Grid) -> dict[str, object]:
    """The deflections of a stop from the largest speed and of a 180 deg turn, as the
    output's ``stop`` and ``turn_180``."""
    from dataclasses import replace

    from gyrocompass.analysis.marine.schuler import ballistic_deflection
    from gyrocompass.model import Leg

    top = max(grid.speeds)
    moving = replace(scenario, base=replace(scenario.base, speed=top, course=0.0, legs=()))
    stop = ballistic_deflection(moving, Leg.speed_change(0.0, 0.5))
    turn = ballistic_deflection(moving, Leg.turn(math.pi, grid.turn_rate))
    return {"stop": stop.to_dict(), "turn_180": turn.to_dict()}


def _rolling_output(
    scenario: Any,
    rolling: dict[str, Any],
    courses: list[float],
    rolling_plot: Any,
    out: dict[str, object],
) -> Any:
    """Compute the rolling table into ``out`` (and its figure, if asked); return it."""
    roll_table, measured = _rolling(scenario, rolling, courses)
    out["rolling_error"] = roll_table.rows()
    if measured:
        out["rolling_error_measured"] = [m.to_dict() for m in measured]
    if rolling_plot is not None:
        from gyrocompass.plots.errors import plot_rolling_errors

        _common.note(f"wrote {plot_rolling_errors(roll_table, rolling_plot)}")
    return roll_table


def _print_report(scenario_name: str, table: Any, out: dict[str, Any], *, rolling: bool) -> None:
    """Print the speed error table, the rolling table and the manoeuvres for a reader."""
    print(f"{scenario_name}: steady deviation (deg; + west), exact vs classical")
    for line in COLUMNS:
        print(f"  {line}")
    print(
        f"  {'lat':>5} {'kn':>5} {'course':>6} {'exact':>9} {'tan':>8} {'sin':>8} "
        f"{'latitude':>8} {'classical':>9} {'diff':>10}"
    )
    for r in table.rows():
        print(
            f"  {r['latitude_deg']:5.0f} {r['speed_kn']:5.1f} {r['course_deg']:6.0f} "
            f"{r['exact_deg']:9.4f} {r['speed_error_tangent_deg']:8.4f} "
            f"{r['speed_error_sine_deg']:8.4f} {r['latitude_error_deg']:8.4f} "
            f"{r['classical_deg']:9.4f} {r['difference_deg']:10.2e}"
        )
    if rolling:
        _print_rolling(out)
    for name in ("stop", "turn_180"):
        if name in out:
            d = out[name]
            assert isinstance(d, dict)
            print(
                f"  {name}: deflection exact {d['exact_deg']:.4f} deg, classical "
                f"{d['classical_deg']:.4f} deg, settle point change "
                f"{d['settle_point_change_deg']:.4f} deg, left to swing {d['residual_deg']:.4f} deg"
            )


def _check_bases(
    scenario: Any,
    latitudes: list[float],
    speeds: list[float],
    courses: list[float],
    rolling: dict[str, object] | None,
) -> None:
    """Each latitude, speed and course of the tables as the model checks a base, before
    any work; an error names the option that gave the value, not the model's key."""
    import warnings
    from dataclasses import replace

    base = replace(
        scenario.base, legs=(), harmonics=(), acceleration=(0.0, 0.0, 0.0), follow_latitude=False
    )
    options = {
        "--latitudes": ("latitude", latitudes),
        "--speeds": ("speed", speeds),
        "--courses": ("course", courses),
    }
    latitude = None if rolling is None else rolling["latitude"]
    if isinstance(latitude, float):
        options["--latitude"] = ("latitude", [latitude])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the tables' own warnings are shown as they run
        for option, (key, values) in options.items():
            with _common.options_named({f"base.{key}": option}):
                for value in values:
                    replace(base, **{key: value})


def _rolling_options(args: argparse.Namespace) -> dict[str, object]:
    """The rolling table's options in SI, checked before any work."""
    from gyrocompass.model import InputError

    periods = _numbers(args.periods, "--periods")
    if not all(p > 0.0 for p in periods):
        raise InputError(f"--periods must be positive numbers of s; got {args.periods!r}")
    options: dict[str, object] = {
        "periods": periods,
        "roll": _common.quantity(args.roll, "angle", "--roll"),
        "pitch": _common.quantity(args.pitch, "angle", "--pitch"),
        "pitch_phase": _common.quantity(args.pitch_phase, "angle", "--pitch-phase"),
        "latitude": _common.quantity(args.latitude, "angle", "--latitude"),
        "height": _common.quantity(args.height, "length", "--height"),
        "acceleration": _common.quantity(args.acceleration, "acceleration", "--acceleration"),
        "measure": args.measure,
    }
    for key in ("roll", "pitch"):
        value = options[key]
        assert isinstance(value, float)
        if not abs(value) < math.pi / 2:
            raise InputError(
                f"--{key} must satisfy |amplitude| < 90 deg; got {getattr(args, key)!r}"
            )
    acceleration = options["acceleration"]
    if isinstance(acceleration, float) and acceleration < 0.0:
        raise InputError(f"--acceleration must not be negative; got {args.acceleration!r}")
    if options["roll"] == 0.0 and options["pitch"] == 0.0:
        raise InputError("--rolling needs --roll or --pitch other than 0; got both 0")
    return options


def _rolling(scenario: Any, options: dict[str, Any], courses: list[float]) -> tuple[Any, list[Any]]:
    from dataclasses import replace

    from gyrocompass.analysis.marine.rolling import measured_rolling_error, rolling_error_table

    if options["latitude"] is not None:
        scenario = replace(scenario, base=replace(scenario.base, latitude=options["latitude"]))
    table = rolling_error_table(
        scenario,
        options["periods"],
        courses,
        roll=options["roll"],
        pitch=options["pitch"],
        pitch_phase=options["pitch_phase"],
        height=options["height"],
        acceleration=options["acceleration"],
    )
    measured = []
    if options["measure"]:
        for row in table.errors:
            for e in row:
                measured.append(measured_rolling_error(scenario, e.motion, e.course))
    return table, measured


def _print_rolling(out: dict[str, Any]) -> None:
    rows = out["rolling_error"]
    first = rows[0]
    print(
        f"rolling error (deg; + west) at latitude {first['latitude_deg']:g} deg: roll "
        f"{first['roll_deg']:g} deg, pitch {first['pitch_deg']:g} deg (phase "
        f"{first['pitch_phase_deg']:g} deg); periodic motion's mean less the settle point, "
        "beside the classical formula"
    )
    measured = {(m["period_s"], m["course_deg"]): m for m in out.get("rolling_error_measured", [])}
    head = f"  {'T s':>5} {'course':>6} {'h m':>6} {'settle':>8} {'error':>9} {'classical':>9}"
    print(head + f" {'swing':>7}" + (f" {'measured':>9}" if measured else ""))
    for r in rows:
        line = (
            f"  {r['period_s']:5.1f} {r['course_deg']:6.0f} {r['height_m']:6.2f} "
            f"{r['settle_point_deg']:8.4f} {r['error_deg']:9.4f} {r['classical_error_deg']:9.4f} "
            f"{r['swing_deg']:7.4f}"
        )
        m = measured.get((r["period_s"], r["course_deg"]))
        print(line + (f" {m['error_deg']:9.4f}" if m else ""))
