"""``gyrocompass equilibrium`` and ``gyrocompass modes``: steady position and small
oscillations of a scenario's gyrocompass."""

from __future__ import annotations

import argparse
import math
from typing import Any

from gyrocompass.cli import _common

#: Exit status of both commands: a search that finds no steady position is a failed
#: computation (the scenario is valid), one that is undefined for the base is bad input.
EPILOG = (
    "exit status: 0 done; 1 no steady position was found (the root finder's search from "
    "the classical guess did not converge; the line says where it ended); 2 bad input or "
    "usage, including a base with no horizontal rotation, where the steady position is "
    "undefined (one line on stderr names the argument); 130 interrupted"
)


def register(subparsers: Any) -> None:
    """Add the ``equilibrium`` and ``modes`` commands."""
    eq = subparsers.add_parser(
        "equilibrium",
        help="steady position of the spin axis (speed error and tilt)",
        description=(
            "Solve the full nonlinear equations for the steady position (alpha*, beta*) of "
            "the spin axis under the base motion of SCENARIO at the start of its voyage, and "
            "compare alpha* with the classical speed error."
        ),
        epilog=EPILOG,
    )
    eq.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    eq.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    eq.set_defaults(handler=run_equilibrium)

    mo = subparsers.add_parser(
        "modes",
        help="nutation and north-seeking frequencies about the steady position",
        description=(
            "Linearise the full equations of SCENARIO about its steady position and print "
            "the eigenvalues: the nutation and the slow north-seeking oscillation."
        ),
        epilog=EPILOG,
    )
    mo.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    mo.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    mo.set_defaults(handler=run_modes)


def _power(k: int) -> str:
    return "lambda" if k == 1 else f"lambda^{k}"


def _angle(x: float) -> str:
    """An angle in degrees and arc-minutes."""
    return f"{math.degrees(x):.6g} deg = {math.degrees(x) * 60.0:.6g} arcmin"


def _conditions_note(steady: bool) -> str:
    if steady:
        return "steady base motion"
    return "conditions at the start of the voyage (the voyage is not steady)"


def equilibrium_text(name: str, eq: Any) -> str:
    """Human-readable report of an :class:`~gyrocompass.analysis.Equilibrium`."""
    return "\n".join(
        [
            f"{name}: steady position of the spin axis ({_conditions_note(eq.steady)})",
            f"  alpha*          = {_angle(eq.alpha)}  (azimuth from the meridian, + west)",
            f"  beta*           = {_angle(eq.beta)}  (elevation above the horizon)",
            f"  speed error     = {_angle(eq.classical_speed_error)}  (delta: classical "
            "tan d = v cos K/(R W cos phi + v sin K))",
            f"  alpha* - delta  = {_angle(eq.difference)}  (the latitude error: what damping "
            "and the acceleration terms add to the speed error)",
            f"  tilt w/o J_e    = {_angle(eq.tilt_estimate)}  (pendulous balance)",
            f"  residual        = {eq.residual:.3g} rad/s^2 ({eq.iterations} evaluations)",
        ]
    )


def modes_text(name: str, mo: Any) -> str:
    """Human-readable report of a :class:`~gyrocompass.analysis.Modes`."""
    eq = mo.equilibrium
    if math.isfinite(mo.slow_period):
        slow = (
            f"{mo.slow_angular_frequency:.6g} rad/s, period {mo.slow_period:.6g} s "
            f"= {mo.slow_period / 60.0:.6g} min"
        )
    else:
        slow = "no oscillation (the slow pair is real)"
    from gyrocompass.analysis.approximation.roots import coefficients_to_rounding, zero_to_rounding

    # Values zero to rounding are printed as 0 (the JSON keeps them as computed); the
    # growth rates are real parts of the eigenvalues, with the same allowance.
    shown = zero_to_rounding(mo.eigenvalues)
    lam = ", ".join(f"{z.real:.4g}{z.imag:+.10g}i" for z in shown)
    poly = coefficients_to_rounding(mo.characteristic_polynomial, mo.eigenvalues)
    n = len(mo.eigenvalues)  # 5 with a liquid ballistic
    growth = zero_to_rounding(
        [*mo.eigenvalues, complex(mo.nutation_growth), complex(mo.slow_growth)]
    )[n:]
    return "\n".join(
        [
            f"{name}: small oscillations about alpha* = {_angle(eq.alpha)}, "
            f"beta* = {_angle(eq.beta)} ({_conditions_note(eq.steady)})",
            f"  nutation        = {mo.nutation_angular_frequency:.10g} rad/s "
            f"= {mo.nutation_frequency:.8g} Hz",
            f"  north-seeking   = {slow}",
            f"  growth rates    = nutation {growth[0].real:.3g} 1/s, slow "
            f"{growth[1].real:.3g} 1/s ({'stable' if mo.stable else 'UNSTABLE'})",
            f"  eigenvalues     = {lam} (1/s)",
            f"  det(lambda I - A) = lambda^{n} "
            + " ".join(f"{poly[i]:+.6g} {_power(n - i)}" for i in range(1, n))
            + f" {poly[n]:+.6g}",
        ]
    )


def run_equilibrium(args: argparse.Namespace) -> int:
    """Print the equilibrium of the scenario file."""
    from gyrocompass.analysis import equilibrium

    scenario = _common.load(args.scenario, simulation=False)  # nothing is integrated
    eq = equilibrium(scenario)
    if args.json:
        _common.print_json({"scenario": scenario.name, **eq.to_dict()})
    else:
        print(equilibrium_text(scenario.name, eq))
    return 0


def run_modes(args: argparse.Namespace) -> int:
    """Print the modes of the scenario file."""
    from gyrocompass.analysis import modes

    scenario = _common.load(args.scenario, simulation=False)  # nothing is integrated
    mo = modes(scenario)
    if args.json:
        _common.print_json({"scenario": scenario.name, **mo.to_dict()})
    else:
        print(modes_text(scenario.name, mo))
    return 0
