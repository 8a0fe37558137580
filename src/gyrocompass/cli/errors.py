"""``gyrocompass errors``: the speed error table and the manoeuvre deflections that a
navigator reads."""

from __future__ import annotations

import argparse
import math

from gyrocompass.cli import _common


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "errors",
        help="speed error table (exact vs classical) and manoeuvre deflections",
        description=(
            "Tabulate the steady deviation of SCENARIO's instrument over latitude x speed x "
            "course from the exact equilibrium beside the classical speed error; with "
            "--manoeuvres also the ballistic deflection of a stop and of a 180 deg turn at "
            "the scenario's latitude, exact against the classical formula."
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument("--latitudes", default="0 30 45 60 70", help="deg (default 0 30 45 60 70)")
    parser.add_argument("--speeds", default="5 10 20 30", help="kn (default 5 10 20 30)")
    parser.add_argument("--courses", default="0 45 90 135 180", help="deg")
    parser.add_argument("--manoeuvres", action="store_true", help="simulate a stop and a turn")
    parser.add_argument("--turn-rate", default="3 deg/s", help="rate of the 180 deg turn")
    parser.add_argument("--plot", metavar="FILE.png", help="write a figure of the table")
    parser.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    parser.set_defaults(handler=run)


def _numbers(text: str, option: str) -> list[float]:
    from gyrocompass.model import InputError

    try:
        values = [float(x) for x in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(f"{option} must be numbers separated by spaces; got {text!r}") from None
    if not values or not all(math.isfinite(v) for v in values):
        raise InputError(f"{option} must be finite numbers separated by spaces; got {text!r}")
    return values


def run(args: argparse.Namespace) -> int:
    from gyrocompass.analysis.schuler import ballistic_deflection
    from gyrocompass.analysis.speed_error import speed_error_table
    from gyrocompass.model import Leg

    lat = [math.radians(x) for x in _numbers(args.latitudes, "--latitudes")]
    spd = [x * 1852.0 / 3600.0 for x in _numbers(args.speeds, "--speeds")]
    crs = [math.radians(x) for x in _numbers(args.courses, "--courses")]
    rate = _common.quantity(args.turn_rate, "angular_rate", "--turn-rate")
    scenario = _common.load(args.scenario)
    table = speed_error_table(scenario, lat, spd, crs)
    out: dict[str, object] = {"scenario": scenario.name, "speed_error": table.rows()}
    if args.manoeuvres:
        from dataclasses import replace

        top = max(spd)
        moving = replace(scenario, base=replace(scenario.base, speed=top, course=0.0, legs=()))
        stop = ballistic_deflection(moving, Leg.speed_change(0.0, 0.5))
        turn = ballistic_deflection(moving, Leg.turn(math.pi, rate or math.radians(3.0)))
        out["stop"] = stop.to_dict()
        out["turn_180"] = turn.to_dict()
    if args.plot:
        from gyrocompass.plots.errors import plot_speed_errors

        _common.note(f"wrote {plot_speed_errors(table, args.plot)}")
    if args.json:
        _common.print_json(out)
        return 0
    print(f"{scenario.name}: steady deviation (deg; + west), exact vs classical")
    print(f"  {'lat':>5} {'kn':>5} {'course':>6} {'exact':>9} {'classical':>9} {'diff':>10}")
    for r in table.rows():
        print(
            f"  {r['latitude_deg']:5.0f} {r['speed_kn']:5.1f} {r['course_deg']:6.0f} "
            f"{r['exact_deg']:9.4f} {r['classical_deg']:9.4f} {r['difference_deg']:10.2e}"
        )
    for name in ("stop", "turn_180"):
        if name in out:
            d = out[name]
            assert isinstance(d, dict)
            print(
                f"  {name}: deflection exact {d['exact_deg']:.4f} deg, classical "
                f"{d['classical_deg']:.4f} deg, settle point change "
                f"{d['settle_point_change_deg']:.4f} deg, left to swing {d['residual_deg']:.4f} deg"
            )
    return 0
