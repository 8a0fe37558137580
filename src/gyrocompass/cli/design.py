"""``gyrocompass design``: Schuler tuning of a scenario's rotor."""

from __future__ import annotations

import argparse
import math

from gyrocompass.cli import _common


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "design",
        help="propose the spin or pendulosity that Schuler-tune an instrument",
        description=(
            "For SCENARIO's rotor and pendulum mass, find the pendulum offset (or, with "
            "--keep pendulosity, the spin) that makes the undamped north-seeking period "
            "2 pi sqrt(R/g) (84.4 min) at the design latitude, from the exact linearised "
            "equations beside the classical formula."
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument(
        "--schuler-latitude", required=True, help="design latitude, e.g. '45 deg' or 45deg"
    )
    parser.add_argument(
        "--keep",
        choices=("spin", "pendulosity"),
        default="spin",
        help="what to keep: the spin (choose the offset) or the pendulosity (choose the spin)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from gyrocompass.analysis.marine.schuler import schuler_design

    latitude = _common.quantity(args.schuler_latitude, "angle", "--schuler-latitude")
    assert latitude is not None
    scenario = _common.load(args.scenario)
    d = schuler_design(scenario.instrument, scenario.earth, latitude, keep=args.keep)
    if args.json:
        _common.print_json({"scenario": scenario.name, **d.to_dict()})
        return 0
    print(
        "\n".join(
            [
                f"{scenario.name}: Schuler tuning at latitude {math.degrees(latitude):g} deg "
                f"(keep {d.keep})",
                f"  Schuler period  = {d.schuler_period / 60.0:.6g} min = 2 pi sqrt(R/g)",
                f"  spin            = {d.spin_rate:.8g} rad/s = {d.spin_rate * 30 / math.pi:.8g} "
                f"rpm (H = {d.angular_momentum:.6g} N m s)",
                f"  pendulosity m l = {d.pendulosity:.6g} kg m, offset l = {d.offset * 1e3:.6g} mm",
                f"  classical       = m l {d.classical_pendulosity:.6g} kg m, spin "
                f"{d.classical_spin_rate:.8g} rad/s: exact period "
                f"{d.classical_period / 60.0:.6g} min",
            ]
        )
    )
    return 0
