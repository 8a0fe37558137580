"""The paper's claims, each with the evidence computed and a verdict.

Every statement the paper's text makes about the instrument (the introduction, the
remarks after (21) and after (23), the conclusion) becomes a :class:`Claim`: the
statement, the numbers that test it -- by the paper's approximate method and by the
exact solution of the full nonlinear equations where one applies -- and a verdict
decided from those numbers, against the exact value where there is one.

What counts as *noticeable* is :data:`NOTICEABLE`, the accuracy expected of a marine
gyrocompass's heading; a mean drift counts as *much larger* at :data:`MUCH_LARGER`.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import replace

from threadpoolctl import threadpool_limits

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.analysis.approximation.drift import exact_drift
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.model import InitialState, Scenario
from gyrocompass.paper.claims import COMBINATION_CHECK as COMBINATION_CHECK
from gyrocompass.paper.claims import (
    MUCH_LARGER,
    NOTICEABLE,
    Claim,
    ClaimVerdict,
    Evidence,
    deg,
    fixed,
)
from gyrocompass.paper.claims import VIBRATION as VIBRATION
from gyrocompass.paper.reproduce import DRIFT_RUN, NUTATION_RATE, Reproduction
from gyrocompass.paper.stability_claims import (
    STABILITY_AXES,
    boundaries_in_paper,
    combination_frequencies,
    stability_checks,
)


def _north(sc: Scenario) -> Claim:
    eq_fixed, eq = equilibrium(fixed(sc)), equilibrium(sc)
    return Claim(
        "introduction",
        "on a base fixed to the Earth the axis of the gyrocompass settles pointing north",
        (
            Evidence("steady azimuth α*, fixed base", 0.0, eq_fixed.alpha, "rad"),
            Evidence(
                "steady azimuth α*, the example's moving base",
                eq.classical_speed_error,
                eq.alpha,
                "rad",
            ),
        ),
        "holds" if abs(eq_fixed.alpha) < NOTICEABLE else "does not hold",
        f"on a fixed base the axis settles at {deg(eq_fixed.alpha)} from north; on the "
        f"example's moving base at {deg(eq.alpha)} (the classical speed error alone would "
        f"be {deg(eq.classical_speed_error)}; the example's constant acceleration moves it)",
    )


def _any_turn(sc: Scenario) -> Claim:
    courses = (0.0, math.pi / 2, math.pi)
    alphas = [
        equilibrium(
            replace(sc, base=replace(sc.base, course=k, acceleration=(0.0, 0.0, 0.0)))
        ).alpha
        for k in courses
    ]
    spread = max(alphas) - min(alphas)
    return Claim(
        "model",
        "whatever turns the ship makes, the axis always points north",
        tuple(
            Evidence(f"steady azimuth α* at course {math.degrees(k):.0f}°", None, a, "rad")
            for k, a in zip(courses, alphas, strict=True)
        ),
        "does not hold" if spread > NOTICEABLE else "holds",
        f"the steady azimuth moves with the course by {deg(spread)} between courses 0° and "
        "180° (the speed error changes sign); a turn also starts a transient about the new "
        "steady azimuth",
    )


def _no_deviation(sc: Scenario, rep: Reproduction) -> Claim:
    cf = ap.closed_form(sc)
    fa = ap.first_approximation(sc, corrected=True)
    slope = rep.runs.drift_alpha.alpha_zero
    eq, eq_fixed = equilibrium(sc), equilibrium(fixed(sc))
    d_alpha, d_beta = eq.alpha - eq_fixed.alpha, eq.beta - eq_fixed.beta
    noticeable = max(abs(d_alpha), abs(d_beta)) > NOTICEABLE
    return Claim(
        "after (21)",
        "if the base moves, its motion causes no deviation of the rotor's frames",
        (
            Evidence("azimuth drift from rest, C_α1", cf.C_alpha1, slope.slope, "rad/s"),
            Evidence(
                "azimuth drift from the zeroth-order torque",
                fa.precession_rates[0],
                slope.slope,
                "rad/s",
            ),
            Evidence("steady azimuth α*, moving minus fixed base", None, d_alpha, "rad"),
            Evidence("steady elevation β*, moving minus fixed base", None, d_beta, "rad"),
        ),
        "does not hold" if noticeable else "holds",
        f"(21) has C_α1 = 0, but from rest the exact solution precesses at "
        f"{slope.slope:.3g} rad/s ({math.degrees(slope.slope) * 60:.3g}°/min); the base "
        f"motion moves the steady position by {deg(d_alpha)} in azimuth and {deg(d_beta)} "
        "in elevation from that on a fixed base",
    )


def _small_rates(rep: Reproduction) -> Claim:
    row = rep.row("Je/H, amplitude of α1 per unit initial rate")
    assert row.exact is not None and row.recomputed is not None
    ratio = row.exact / row.recomputed
    return Claim(
        "after (21)",
        "to reduce the nutation amplitude, start with the frames' rates as small as possible",
        (
            Evidence(
                "nutation amplitude of α per unit initial rate", row.recomputed, row.exact, "s"
            ),
        ),
        "holds" if abs(ratio - 1.0) < 0.01 else "holds in part",
        f"the exact nutation amplitude is {row.exact:.4g} s × the initial rate, "
        f"{ratio:.4f} × J_e/H: proportional to the rate",
    )


def _drift_pair(rep: Reproduction, which: str) -> tuple[float, float, float, float]:
    """Exact and complete-second-order drift rates (α, β) per unit rate²."""
    label = "α̇0" if which == "alpha" else "β̇0"
    ra = rep.row(f"⟨α̇2⟩ / {label}², complete second order")
    rb = rep.row(f"⟨β̇2⟩ / {label}², complete second order")
    assert ra.exact is not None and rb.exact is not None
    assert ra.recomputed is not None and rb.recomputed is not None
    return ra.exact, rb.exact, ra.recomputed, rb.recomputed


def _outer_exceeds(rep: Reproduction) -> Claim:
    evidence, ratios = [], []
    for which in ("alpha", "beta"):
        ea, eb, pa, pb = _drift_pair(rep, which)
        label = "α̇0" if which == "alpha" else "β̇0"
        evidence += [
            Evidence(f"⟨α̇2⟩ / {label}²", pa, ea, "rad/s per (rad/s)²"),
            Evidence(f"⟨β̇2⟩ / {label}²", pb, eb, "rad/s per (rad/s)²"),
        ]
        ratios.append(abs(ea / eb))
    lo = min(ratios)
    return Claim(
        "after (23)",
        "the mean drift of the outer frame far exceeds that of the inner frame",
        tuple(evidence),
        "holds"
        if lo > MUCH_LARGER
        else "holds in part"
        if max(ratios) > MUCH_LARGER
        else "does not hold",
        f"exact |⟨α̇2⟩/⟨β̇2⟩| = {ratios[0]:.3g} after an initial α̇0 and {ratios[1]:.3g} after "
        f"an initial β̇0",
    )


def _magnus_plus_base(sc: Scenario, rep: Reproduction) -> Claim:
    quiet = replace(sc, base=replace(sc.base, acceleration=(0.0, 0.0, 0.0)))
    init = InitialState(sc.initial.alpha, sc.initial.beta, NUTATION_RATE, 0.0)
    scale = NUTATION_RATE**2
    with_base = av.averaged_drift(replace(sc, initial=init)).alpha_rate / scale
    without = av.averaged_drift(replace(quiet, initial=init)).alpha_rate / scale
    exact_with = rep.runs.drift_alpha.alpha_even.slope / scale
    exact_without = (
        exact_drift(replace(quiet, initial=init), duration=DRIFT_RUN).alpha_even.slope / scale
    )
    # The base's part against Magnus's (the drift without base acceleration).
    ratio = abs(exact_with - exact_without) / abs(exact_without)
    verdict: ClaimVerdict = (
        "holds" if 0.1 < ratio < 10.0 else "does not hold" if ratio >= 10.0 else "holds in part"
    )
    return Claim(
        "after (23)",
        "the azimuth drift is Magnus's term plus a part of the same order caused by the "
        "base motion",
        (
            Evidence("⟨α̇2⟩ / α̇0², the example's base", with_base, exact_with, "rad/s per (rad/s)²"),
            Evidence(
                "⟨α̇2⟩ / α̇0², no base acceleration", without, exact_without, "rad/s per (rad/s)²"
            ),
        ),
        verdict,
        f"without the base acceleration the exact azimuth drift is {exact_without:.3g}, with "
        f"it {exact_with:.3g} rad/s per (rad/s)²: the base's part is {ratio:.3g} times "
        "Magnus's"
        + (", not of the same order: it is nearly all of the drift" if ratio >= 10.0 else ""),
    )


def _constant_part(sc: Scenario, rep: Reproduction) -> Claim:
    second = av.second_approximation(sc)
    growth = max(z.real for z in second.characteristic.roots)
    scale = max(abs(z) for z in second.characteristic.roots)
    exact_rate = rep.runs.drift_alpha.alpha_even.slope
    unstable = growth > 1e-9 * scale
    return Claim(
        "after (23)",
        "the constant part of the right-hand sides of (22)–(23) can make the gyrocompass "
        "lose stability",
        (
            Evidence("largest Re λ of (24)", growth, None, "1/s"),
            Evidence("mean azimuth drift after α̇0 = 0.01 rad/s", None, exact_rate, "rad/s"),
        ),
        "holds" if unstable else "does not hold",
        "a constant forcing of (22)–(23), whose operator is that of (16) with roots on the "
        f"imaginary axis (largest Re λ = {growth:.2g} 1/s), makes the angles drift at a "
        "constant mean rate (exact: "
        f"{exact_rate:.3g} rad/s): a drift, not a loss of stability",
    )


def _inner_frame(sc: Scenario, rep: Reproduction) -> Claim:
    eq, eq_fixed = equilibrium(sc), equilibrium(fixed(sc))
    d_beta = eq.beta - eq_fixed.beta
    _, eb, _, pb = _drift_pair(rep, "alpha")
    # The inner frame's mean drift after an initial rate of NUTATION_RATE, over an hour.
    drift_hour = abs(eb) * NUTATION_RATE**2 * 3600.0
    small = [abs(d_beta) < NOTICEABLE, drift_hour < NOTICEABLE]
    verdict: ClaimVerdict = (
        "holds" if all(small) else "holds in part" if any(small) else "does not hold"
    )
    return Claim(
        "conclusion",
        "the base motion causes no noticeable deviation of the inner frame",
        (
            Evidence("steady elevation β*, moving minus fixed base", None, d_beta, "rad"),
            Evidence("⟨β̇2⟩ / α̇0²", pb, eb, "rad/s per (rad/s)²"),
        ),
        verdict,
        f"the mean drift of the inner frame is negligible ({drift_hour:.2g} rad in an hour "
        f"after α̇0 = {NUTATION_RATE} rad/s), but the base motion tilts its steady position "
        f"by {deg(d_beta)} from that on a fixed base",
    )


@contextmanager
def started_conclusions(
    scenario: Scenario, *, exact: bool = True
) -> Iterator[Callable[[Reproduction], tuple[Claim, ...]]]:
    """Start the claims' long analyses on ``scenario`` in threads, and yield the function
    that makes every claim from the reproduction of that same scenario.

    The stability claim's Floquet checks (most of the claims' time) need the scenario
    alone, so they can run while :func:`~gyrocompass.paper.reproduce_paper` does::

        with started_conclusions(scenario) as claims_of:
            rep = reproduce_paper(scenario)
            claims = claims_of(rep)

    :func:`conclusions` is this in one step.  Leaving the block waits for the analyses.

    Raises
    ------
    ValueError
        If the reproduction given is of another scenario.
    """
    workers = min(len(STABILITY_AXES) + 1, os.cpu_count() or 1)
    # The matrices are small: BLAS threads would only spin beside the claims' own.
    with (
        threadpool_limits(limits=1, user_api="blas"),
        ThreadPoolExecutor(max_workers=workers, thread_name_prefix="claims") as pool,
    ):
        stability = stability_checks(scenario, exact, pool)

        def claims_of(rep: Reproduction) -> tuple[Claim, ...]:
            if rep.scenario != scenario:
                raise ValueError(
                    f"the reproduction is of the scenario {rep.scenario.name!r}, not of the "
                    f"one whose analyses were started ({scenario.name!r} with other values)"
                )
            sc = scenario
            return (
                _north(sc),
                _any_turn(sc),
                _no_deviation(sc, rep),
                _small_rates(rep),
                _outer_exceeds(rep),
                _magnus_plus_base(sc, rep),
                _constant_part(sc, rep),
                combination_frequencies(sc),
                _inner_frame(sc, rep),
                stability(),
                boundaries_in_paper(sc),
            )

        yield claims_of


def conclusions(rep: Reproduction, *, exact: bool = True) -> tuple[Claim, ...]:
    """Every claim of the paper's text, with evidence and verdict.

    Parameters
    ----------
    rep
        The reproduction (its scenario and exact runs are reused).
    exact
        Confirm the stability claim by the exact Floquet exponent
        (:func:`gyrocompass.analysis.stability.floquet`) at the centre of each principal
        nutation tongue; without it that claim rests on the averaging alone and says so.
    """
    with started_conclusions(rep.scenario, exact=exact) as claims_of:
        return claims_of(rep)
