"""The rows of the paper's example from its characteristic equations on: the roots of
(16) and (24), the constants of the first approximation and the mean drift.

Each row sets the printed number beside the one recomputed by the paper's method and,
where one applies, the exact solution's (:mod:`gyrocompass.paper.reproduce`).
"""

from __future__ import annotations

import math

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.analysis.approximation import printed_numbers as pf
from gyrocompass.analysis.marine.signal import fit_sine
from gyrocompass.model import Scenario
from gyrocompass.paper.runs import DRIFT_RUN, NUTATION_RATE, ExactRuns, with_rates
from gyrocompass.paper.table import Row


def characteristic_rows(sc: Scenario) -> list[Row]:
    """The characteristic equations (16) and (24): coefficients and roots."""
    c16 = ap.first_approximation(sc).characteristic
    c24 = av.second_approximation(sc).characteristic
    printed = pf.printed_characteristics(sc)
    return [*_rows_16(sc, c16, printed), *_rows_24(c24)]


def _rows_16(sc: Scenario, c16: ap.Characteristic, printed: pf.PrintedCharacteristics) -> list[Row]:
    """The first approximation's quartic (16) against the printed one."""
    c4, _, c2, _, c0 = c16.coefficients
    slow = min(abs(z.imag) for z in c16.roots if abs(z) < 0.5 * c16.nutation_frequency)
    je, H = sc.instrument.equatorial_inertia, sc.instrument.angular_momentum
    return [
        Row(
            "(16) coefficient of λ⁴",
            "(16)-(17)",
            "14e-8",
            c4,
            None,
            "kg²·m⁴",
            f"J_e² cos²β0 = {je**2:.4g}: the printed value is ten times too large",
        ),
        Row(
            "(16) coefficient of λ²",
            "(16)-(17)",
            "1.88",
            c2,
            None,
            "N²·m²·s²",
            f"H² + … = {H**2:.4g}: ten times too large, like λ⁴'s, so ω0 is unaffected",
        ),
        Row(
            "(16) coefficient of λ⁰",
            "(16)-(17)",
            "0",
            c0,
            None,
            "N²·m²",
            "A1·B3 − A3·B2 with the derived coefficients; the printed equation drops it",
        ),
        Row(
            "slow roots λ1,2 of (16), |Im|",
            "(16)-(17)",
            "0",
            slow,
            None,
            "rad/s",
            f"the printed zero double root is a pair ±{slow:.4g}i: the north-seeking "
            f"oscillation (period {2 * math.pi / slow / 3600:.2f} h about the initial state); "
            f"the printed coefficient formulas make it real (±{_real_slow(printed.first):.3g})",
        ),
    ]


def _rows_24(c24: ap.Characteristic) -> list[Row]:
    """The second approximation's quartic (24) against the printed one."""
    slow24 = min(abs(z) for z in c24.roots)
    roots_24_printed = sorted(
        pf.printed_roots((14e-8, 0.0, 1.88, -2e-4, 2e-8)).roots, key=lambda z: -abs(z)
    )
    shown = ", ".join(f"{z.real:.2g}{z.imag:+.5g}i" for z in roots_24_printed[::2])
    return [
        Row(
            "(24) coefficient of λ¹",
            "(24)",
            "-2e-4",
            c24.coefficients[3],
            None,
            "N²·m²·s",
            "the derived (24) is the operator of (22)-(23), the same as (16): no λ term. "
            "A real quartic with a λ term cannot have the printed imaginary roots",
        ),
        Row(
            "(24) coefficient of λ⁰",
            "(24)",
            "2e-8",
            c24.coefficients[4],
            None,
            "N²·m²",
            "the derived (24) equals (16), whose constant term is A1·B3 − A3·B2",
        ),
        Row(
            "(24) slow root |λ1,2|",
            "(24)",
            "677",
            slow24,
            None,
            "rad/s",
            f"derived (24) has the roots of (16); the printed polynomial's own roots are {shown}",
        ),
        Row(
            "(24) nutation root |λ3,4|",
            "(24)",
            "3600",
            c24.nutation_frequency,
            None,
            "rad/s",
            "ω0 again: the second approximation adds no new natural frequency, only forcing "
            "at 0, ω0, 2ω0 and combinations with the slow pair",
        ),
    ]


def _real_slow(ch: ap.Characteristic) -> float:
    return max(abs(z.real) for z in ch.roots)


def constants_rows(sc: Scenario, runs: ExactRuns) -> list[Row]:
    """The constants of (19)-(21), per unit initial rate."""
    cf = ap.closed_form(with_rates(sc, 1.0, 0.0))
    cfb = ap.closed_form(with_rates(sc, 0.0, 1.0))
    fa = ap.first_approximation(sc, corrected=True)
    rest = runs.rest
    centre_beta = fit_sine(runs.nutation_alpha.t, runs.nutation_alpha.beta - rest.beta).offset
    centre_alpha = fit_sine(runs.nutation_beta.t, runs.nutation_beta.alpha - rest.alpha).offset
    # The zero-rate run's mean slope, fitted with its nutation (0.5 s, whole periods).
    slope_rest = runs.drift_alpha.alpha_zero.slope
    return [
        Row(
            "C_α0 / β̇0",
            "(21)",
            "-2.75e-4",
            cfb.C_alpha0,
            centre_alpha / NUTATION_RATE,
            "s",
            "−J_e/h with h = H cos β0 − B1; the printed 2.75e-4 is the rounded 1.19e-4/0.433",
        ),
        Row(
            "C_β0 / α̇0",
            "(21)",
            "2.75e-4",
            cf.C_beta0,
            centre_beta / NUTATION_RATE,
            "s",
            "J_e cos²β0/h; the printed 2.75e-4 is the rounded 1.19e-4/0.433",
        ),
        Row(
            "C_α1, drift of the first approximation",
            "(21)",
            "0",
            cf.C_alpha1,
            slope_rest,
            "rad/s",
            "0 for the homogeneous (15); the exact solution precesses at the rate set by the "
            "zeroth-order torque that (15) leaves out (next row)",
        ),
        Row(
            "precession from the zeroth-order torque",
            "(15), corrected",
            None,
            fa.precession_rates[0],
            slope_rest,
            "rad/s",
            "the constant torque at the initial state, H·a − m·l·a0y in the β equation, over H",
        ),
    ]


def drift_rows(sc: Scenario, runs: ExactRuns) -> list[Row]:
    """Averaged drift rates per unit initial rate squared, at α0 = β0 = 0."""
    rows = []
    cases = (
        ("α̇0", (NUTATION_RATE, 0.0), runs.drift_alpha, runs.drift_alpha_half),
        ("β̇0", (0.0, NUTATION_RATE), runs.drift_beta, runs.drift_beta_half),
    )
    for label, rates, exact, half in cases:
        sc_r = with_rates(sc, *rates)
        scale = NUTATION_RATE**2
        pred = av.averaged_drift(sc_r)
        printed = pf.printed_drift(sc_r)
        for axis in ("alpha", "beta"):
            sym = "⟨α̇2⟩" if axis == "alpha" else "⟨β̇2⟩"
            fit = getattr(exact, f"{axis}_even")
            even, sigma = fit.slope / scale, fit.uncertainty / scale
            # The least-squares slope of r0*t + c*t^2 over [0, T] is r0 + c*T: two
            # windows give the rate at t = 0.
            fit_half = getattr(half, f"{axis}_even")
            start = (2 * fit_half.slope - fit.slope) / scale
            start_sigma = math.hypot(2 * fit_half.uncertainty, fit.uncertainty) / scale
            rule = getattr(pred, f"{axis}_rate_paper_rule") / scale
            full = getattr(pred, f"{axis}_rate") / scale
            printed_value = getattr(printed, f"{axis}_rate_numeric") / scale
            rows.append(
                Row(
                    f"{sym} / {label}², paper's rule",
                    "averaging",
                    f"{printed_value:.2g}",
                    rule,
                    even,
                    "rad/s per (rad/s)²",
                    "printed: the printed numerical formula at these conditions, "
                    f"{printed_value / even:.3g} × the exact drift; recomputed: the constant "
                    "part of (22)-(23) over the gyroscopic coefficient (the paper's rule), "
                    f"{rule / even:.3g} × the exact drift; exact: the drift even in the "
                    f"rates at {NUTATION_RATE} rad/s, least squares over {DRIFT_RUN} s",
                )
            )
            rows.append(
                Row(
                    f"{sym} / {label}², complete second order",
                    "averaging, corrected",
                    None,
                    full,
                    even,
                    "rad/s per (rad/s)²",
                    "with the stiffness acting on the second-order shift of the nutation "
                    f"centre, which the paper's rule leaves out: {full / even - 1:+.2%} from "
                    "the exact drift"
                    f" (measured to ±{sigma / abs(even):.2%}); the exact drift at t = 0, "
                    f"extrapolated from windows of {DRIFT_RUN / 2:g} s and {DRIFT_RUN:g} s, is "
                    f"{start:.4g} ± {start_sigma:.1g}: {full / start - 1:+.2%} from it",
                )
            )
    return rows
