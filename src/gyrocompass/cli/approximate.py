"""``gyrocompass approximate``: the paper's successive approximations for a scenario,
beside the printed formulas and checked against the exact solution."""

from __future__ import annotations

import argparse
import math
from typing import Any

from gyrocompass.cli import _common


def register(subparsers: Any) -> None:
    """Add the ``approximate`` command."""
    parser = subparsers.add_parser(
        "approximate",
        help="first and second approximations, characteristic roots, averaged drift",
        description=(
            "Expand the equations of motion of SCENARIO about its initial state (the "
            "paper's Picard-Peano successive approximations): the coefficients A1..B3 and "
            "roots of the characteristic equations (16), (17), (24) as derived and by the "
            "paper's printed expressions, the averaged drift of the second approximation, "
            "and the drift measured on the exact solution (three runs: the scenario's, one "
            "with zero initial rates, one with the rates reversed)."
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    parser.add_argument(
        "--paper-expansion",
        action="store_true",
        help="average about rest as the paper does (default: about the steady precession)",
    )
    parser.add_argument(
        "--no-exact", action="store_true", help="skip the exact runs (analytic results only)"
    )
    parser.add_argument(
        "--duration",
        metavar="QUANTITY",
        help='window of the exact drift measurement (default simulation.duration), e.g. "1 s"',
    )
    parser.add_argument(
        "--tolerance",
        type=float,
        metavar="X",
        default=1e-16,
        help="integrator tolerance of the exact runs (default 1e-16)",
    )
    parser.set_defaults(handler=run)


def _different(x: float, y: float) -> bool:
    # Rounding of the evaluation is ~1e-15; the printed J_e terms differ at ~1e-9.
    return abs(x - y) > 1e-12 * max(abs(x), abs(y), 1e-300)


def report(
    scenario: Any, *, corrected: bool, exact: bool, duration: float | None, tolerance: float
) -> dict[str, Any]:
    """The command's results as plain numbers (SI units, radians)."""
    from gyrocompass.analysis import approximation as ap
    from gyrocompass.analysis.approximation import averaging as av
    from gyrocompass.analysis.approximation import printed_numbers as pf

    fa = ap.first_approximation(scenario)
    fc = ap.first_approximation(scenario, corrected=True)
    sa = av.second_approximation(scenario)
    avg = av.averaged_drift(scenario, corrected=corrected)
    cf = ap.closed_form(scenario)
    printed = pf.printed_coefficients(scenario)
    pchar = pf.printed_characteristics(scenario)
    pdrift = pf.printed_drift(scenario)
    out = _coefficients(scenario, fa, printed, corrected=corrected)
    out.update(_first_and_second(fa, fc, sa, cf))
    out.update(_printed_characteristics(fa, pchar))
    out.update(_averaged_drift(avg, pdrift))
    if exact:
        out.update(_exact_drift(scenario, duration=duration, tolerance=tolerance))
    return out


def _coefficients(scenario: Any, fa: Any, printed: Any, *, corrected: bool) -> dict[str, Any]:
    """The expansion, its shorthand and the coefficients A1..B3 (with the printed ones
    where they differ)."""
    sh = fa.shorthand
    out: dict[str, Any] = {
        "scenario": scenario.name,
        "steady_base": fa.conditions.steady,
        "expansion": "steady precession" if corrected else "rest (paper)",
        "shorthand_rad_s": {"a": sh.a, "b": sh.b, "c": sh.c, "d": sh.d, "k": sh.k},
    }
    for name, value in fa.coefficients.as_dict().items():
        out[name] = value
    for name, value in printed.as_dict().items():
        if _different(getattr(fa.coefficients, name), value):
            out[f"{name}_paper"] = value
    return out


def _first_and_second(fa: Any, fc: Any, sa: Any, cf: Any) -> dict[str, Any]:
    """The first and second approximations: characteristic equations, roots, the
    combination frequencies and the closed form of eq. (21)."""
    return {
        "constant_torque_N_m": list(fa.constant_torque),
        "precession_rad_s": list(fa.precession_rates),
        "characteristic_first": list(fa.characteristic.coefficients),
        "roots_first": fa.characteristic.as_pairs(),
        "characteristic_spun_up": list(fa.spun_up.coefficients),
        "roots_spun_up": fa.spun_up.as_pairs(),
        "roots_first_corrected": fc.operator_characteristic.as_pairs(),
        "nutation_rad_s": fa.characteristic.nutation_frequency,
        "nutation_hz": fa.characteristic.nutation_frequency_hz,
        "roots_second": sa.characteristic.as_pairs(),
        "combination_exponents": [
            {"label": f.label, "re": f.exponent.real, "im": f.exponent.imag}
            for f in sa.combination_frequencies
        ],
        "closed_form_21": {
            "omega_rad_s": cf.omega,
            "C_alpha0": cf.C_alpha0,
            "C_beta0": cf.C_beta0,
            "C_alpha1": cf.C_alpha1,
            "A_alpha1": cf.A_alpha1,
            "A_beta1": cf.A_beta1,
            "delta_alpha1": cf.delta_alpha1,
            "delta_beta1": cf.delta_beta1,
        },
        "centre_offset_rad": list(fa.centre_offset),
    }


def _printed_characteristics(fa: Any, pchar: Any) -> dict[str, Any]:
    """The paper's printed characteristic equations and roots (the first one only where
    it differs from the computed one) and its discriminant (17)."""
    out: dict[str, Any] = {}
    if pchar.first.coefficients != fa.characteristic.coefficients:
        out["characteristic_first_paper"] = list(pchar.first.coefficients)
        out["roots_first_paper"] = pchar.first.as_pairs()
    out["roots_spun_up_paper"] = pchar.spun_up.as_pairs()
    out["characteristic_second_paper"] = list(pchar.second.coefficients)
    out["roots_second_paper"] = pchar.second.as_pairs()
    out["discriminant_17_paper"] = pchar.discriminant_printed
    out["discriminant_17_of_printed_cubic"] = pchar.discriminant
    return out


def _averaged_drift(avg: Any, pdrift: Any) -> dict[str, Any]:
    """The averaged drift of each angle by every rule, beside the paper's."""
    out: dict[str, Any] = {}
    for q in ("alpha", "beta"):
        out[f"drift_{q}_predicted_rad_s"] = getattr(avg, f"{q}_rate")
        out[f"drift_{q}_balance_rad_s"] = getattr(avg, f"{q}_rate_balance")
        out[f"drift_{q}_paper_rule_rad_s"] = getattr(avg, f"{q}_rate_paper_rule")
        out[f"drift_{q}_paper_rad_s"] = getattr(pdrift, f"{q}_rate")
        out[f"drift_{q}_paper_numeric_rad_s"] = getattr(pdrift, f"{q}_rate_numeric")
        out[f"drift_{q}_first_order_predicted_rad_s"] = getattr(avg, f"first_order_{q}_rate")
        out[f"drift_{q}_nutation_predicted_rad_s"] = getattr(avg, f"nutation_{q}_rate")
        out[f"drift_{q}_total_predicted_rad_s"] = getattr(avg, f"total_{q}_rate")
    out["centre_shift_second_order_rad"] = list(avg.centre_shift)
    return out


def _exact_drift(scenario: Any, *, duration: float | None, tolerance: float) -> dict[str, Any]:
    """The drift measured on exact runs, each part beside the second approximation's."""
    from gyrocompass.analysis.approximation import drift as dr

    ex = dr.exact_drift(scenario, duration=duration, tolerance=tolerance)
    second = dr.approximate_drift(
        scenario, duration=ex.duration, output_step=ex.output_step, corrected=True
    )
    out: dict[str, Any] = {
        "exact_duration_s": ex.duration,
        "exact_output_step_s": ex.output_step,
        "exact_tolerance": ex.tolerance,
    }
    for q in ("alpha", "beta"):
        for part, key in (
            ("", "exact"),
            ("_zero", "zero_rate"),
            ("_nutation", "nutation"),
            ("_even", "even"),
            ("_odd", "odd"),
        ):
            fit = getattr(ex, q + part)
            out[f"drift_{q}_{key}_rad_s"] = fit.slope
            out[f"drift_{q}_{key}_uncertainty_rad_s"] = fit.uncertainty
            out[f"drift_{q}_{key}_second_approximation_rad_s"] = getattr(second, q + part).slope
    return out


def _fmt(x: float) -> str:
    return f"{x: .6g}" if math.isfinite(x) else " n/a"


def _roots(pairs: list[list[float]]) -> str:
    from gyrocompass.analysis.approximation.roots import zero_to_rounding

    # Parts zero to rounding are printed as 0 (the JSON keeps them as computed).
    roots = zero_to_rounding([complex(re, im) for re, im in pairs])
    return ", ".join(f"{z.real:.4g}{z.imag:+.7g}i" for z in roots)


def text(data: dict[str, Any]) -> str:
    """Human-readable report of :func:`report`."""
    lines = [f"{data['scenario']}: successive approximations (expansion about {data['expansion']})"]
    sh = data["shorthand_rad_s"]
    lines.append("  shorthand a, b, c, d, k [rad/s]: " + ", ".join(_fmt(sh[x]) for x in "abcdk"))
    lines.append("  coefficients of (16)      derived        printed expression")
    for name in ("A1", "A2", "A3", "B1", "B2", "B3"):
        paper = data.get(f"{name}_paper")
        lines.append(
            f"    {name}                 {_fmt(data[name])}   "
            + ("(same)" if paper is None else _fmt(paper))
        )
    tq = data["constant_torque_N_m"]
    pr = data["precession_rad_s"]
    lines.append(f"  zeroth-order torque [N m]   {_fmt(tq[0])} (alpha), {_fmt(tq[1])} (beta)")
    lines.append(f"  steady precession [rad/s]   {_fmt(pr[0])} (alpha), {_fmt(pr[1])} (beta)")
    lines.append(f"  roots of (16), derived      {_roots(data['roots_first'])}")
    if "roots_first_paper" in data:
        lines.append(f"  roots of (16), printed      {_roots(data['roots_first_paper'])}")
    lines.append(f"  roots of (17), derived      {_roots(data['roots_spun_up'])}")
    lines.append(f"  roots of (17), printed      {_roots(data['roots_spun_up_paper'])}")
    lines.append(f"  roots of (24), derived      {_roots(data['roots_second'])}")
    lines.append(f"  roots of (24), printed      {_roots(data['roots_second_paper'])}")
    lines.append(
        f"  nutation                    {data['nutation_rad_s']:.7g} rad/s = "
        f"{data['nutation_hz']:.6g} Hz"
    )
    lines.append("  mean drift [rad/s]                 alpha           beta")
    rows = [
        ("second order, complete", "predicted"),
        ("gyroscopic balance", "balance"),
        ("paper's rule (derived coeffs)", "paper_rule"),
        ("paper, printed formula", "paper"),
        ("paper, printed numbers", "paper_numeric"),
        ("first order in the rates", "first_order_predicted"),
        ("nutation part, predicted", "nutation_predicted"),
        ("total, predicted", "total_predicted"),
    ]
    if "drift_alpha_exact_rad_s" in data:
        rows += [
            ("exact run", "exact"),
            ("exact, zero-rate run", "zero_rate"),
            ("exact, nutation part", "nutation"),
            ("exact, even part", "even"),
            ("second approx., even part", "even_second_approximation"),
            ("exact, odd part", "odd"),
        ]
    for label, key in rows:
        a = data[f"drift_alpha_{key}_rad_s"]
        b = data[f"drift_beta_{key}_rad_s"]
        ua = data.get(f"drift_alpha_{key}_uncertainty_rad_s")
        ub = data.get(f"drift_beta_{key}_uncertainty_rad_s")
        if ua is not None and ub is not None:
            lines.append(f"    {label:31s}{_fmt(a)} ±{ua:.2g} {_fmt(b)} ±{ub:.2g}")
        else:
            lines.append(f"    {label:31s}{_fmt(a)}   {_fmt(b)}")
    if "exact_duration_s" in data:
        lines.append(
            f"  exact runs: {data['exact_duration_s']:g} s sampled every "
            f"{data['exact_output_step_s']:.4g} s, tolerance {data['exact_tolerance']:g}"
        )
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Handler of ``gyrocompass approximate``."""
    from gyrocompass.model import InputError

    if not 1e-16 <= args.tolerance <= 1e-3:  # bad settings fail before any work
        raise InputError(f"--tolerance must lie in [1e-16, 1e-3]; got {args.tolerance:g}")
    scenario = _common.load(args.scenario)
    duration = _common.quantity(args.duration, "time", "--duration")
    if scenario.base.legs or scenario.base.harmonics or scenario.base.follow_latitude:
        _common.note(
            "note: the approximations use the base motion frozen at the start of the voyage"
        )
    try:
        data = report(
            scenario,
            corrected=not args.paper_expansion,
            exact=not args.no_exact,
            duration=duration,
            tolerance=args.tolerance,
        )
    except InputError as exc:
        # The drift window's rules, checked before its runs: --duration sets it, or
        # else the scenario's simulation.duration.
        if str(exc).startswith(("duration ", "drift window ")):
            if duration is not None:
                raise InputError(f"--duration: {exc}") from None
            raise InputError(
                f"{args.scenario}: simulation.duration: {str(exc).removeprefix('duration ')} "
                "(the window of the exact runs; choose another with --duration, or skip "
                "them with --no-exact)"
            ) from None
        raise
    if args.json:
        _common.print_json(data)
    else:
        print(text(data))
    return 0
