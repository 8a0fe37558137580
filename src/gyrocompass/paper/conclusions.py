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
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass, replace
from typing import Any, Literal

from threadpoolctl import threadpool_limits

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.analysis.approximation.drift import exact_drift
from gyrocompass.analysis.stability import Excitation, slow_floquet
from gyrocompass.analysis.stability.periodic import ExcitationAxis
from gyrocompass.analysis.stability.vibration import floquet_exponent, vibration_analysis
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.analysis.steady.modes import modes
from gyrocompass.model import InitialState, Scenario
from gyrocompass.paper import _generated as generated
from gyrocompass.paper.reproduce import DRIFT_RUN, NUTATION_RATE, Reproduction

ClaimVerdict = Literal["holds", "holds in part", "does not hold"]

#: A deviation of the spin axis that counts as noticeable: 0.1° (the heading accuracy
#: expected of a marine gyrocompass is of this order).
NOTICEABLE = math.radians(0.1)
#: A ratio of mean drift rates that counts as "far exceeds".
MUCH_LARGER = 10.0
#: Amplitude of the base vibration for the stability claims, m/s² (the paper's example
#: acceleration).
VIBRATION = 1.0
#: Amplitude at which the combination tongue is checked, m/s².
COMBINATION_CHECK = 0.01


@dataclass(frozen=True)
class Evidence:
    """One number behind a claim.

    Attributes
    ----------
    quantity
        What it is.
    approximate
        By the paper's method (first or second approximation, averaging), or ``None``.
    exact
        From the exact solution of the full equations (or their exact linearisation),
        or ``None`` where none applies.
    unit
        SI unit.
    """

    quantity: str
    approximate: float | None
    exact: float | None
    unit: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "quantity": self.quantity,
            "approximate": self.approximate,
            "exact": self.exact,
            "unit": self.unit,
        }


@dataclass(frozen=True)
class Claim:
    """One statement of the paper with its evidence and verdict.

    Attributes
    ----------
    place
        Where the paper makes it (``"introduction"``, ``"after (21)"``, ``"after (23)"``,
        ``"after (24)"``, ``"conclusion"``).
    claim
        The statement, in English.
    evidence
        The numbers that test it.
    verdict
        ``"holds"``, ``"holds in part"`` or ``"does not hold"``, decided from the
        evidence (the exact values where there are some).
    note
        Why, in one or two sentences with the numbers.
    """

    place: str
    claim: str
    evidence: tuple[Evidence, ...]
    verdict: ClaimVerdict
    note: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "place": self.place,
            "claim": self.claim,
            "evidence": [e.to_dict() for e in self.evidence],
            "verdict": self.verdict,
            "note": self.note,
        }


def _deg(x: float) -> str:
    return f"{math.degrees(x):.3g}°"


def _fixed(sc: Scenario) -> Scenario:
    """The same instrument on a base at rest on the Earth."""
    return replace(sc, base=replace(sc.base, speed=0.0, acceleration=(0.0, 0.0, 0.0)))


def _north(sc: Scenario) -> Claim:
    eq_fixed, eq = equilibrium(_fixed(sc)), equilibrium(sc)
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
        f"on a fixed base the axis settles at {_deg(eq_fixed.alpha)} from north; on the "
        f"example's moving base at {_deg(eq.alpha)} (the classical speed error alone would "
        f"be {_deg(eq.classical_speed_error)}; the example's constant acceleration moves it)",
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
        f"the steady azimuth moves with the course by {_deg(spread)} between courses 0° and "
        "180° (the speed error changes sign); a turn also starts a transient about the new "
        "steady azimuth",
    )


def _no_deviation(sc: Scenario, rep: Reproduction) -> Claim:
    cf = ap.closed_form(sc)
    fa = ap.first_approximation(sc, corrected=True)
    slope = rep.runs.drift_alpha.alpha_zero
    eq, eq_fixed = equilibrium(sc), equilibrium(_fixed(sc))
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
        f"motion moves the steady position by {_deg(d_alpha)} in azimuth and {_deg(d_beta)} "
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


def _combination_frequencies(sc: Scenario) -> Claim:
    m = modes(sc)
    second = av.second_approximation(sc)
    slow24 = min(abs(z) for z in second.characteristic.roots)
    w_n, w_s = m.nutation_angular_frequency, m.slow_angular_frequency
    printed = 677.0
    return Claim(
        "after (24), conclusion",
        "the example's combination frequencies are ω1 = 677 rad/s and ω2 = 3600 rad/s",
        (
            Evidence("slow root |λ| of (24)", slow24, w_s, "rad/s"),
            Evidence(
                "nutation root |λ| of (24)", second.characteristic.nutation_frequency, w_n, "rad/s"
            ),
            Evidence("combination ω_n + ω_s", None, w_n + w_s, "rad/s"),
            Evidence("combination ω_n − ω_s", None, w_n - w_s, "rad/s"),
        ),
        "does not hold" if abs(w_s - printed) > 0.5 * printed else "holds",
        f"the slow (north-seeking) frequency is {w_s:.3g} rad/s "
        f"(period {2 * math.pi / w_s / 3600:.2f} h), "
        f"not 677 rad/s: the combination frequencies ω_n ± ω_s are {w_n:.7g} ± {w_s:.2g} rad/s",
    )


def _inner_frame(sc: Scenario, rep: Reproduction) -> Claim:
    eq, eq_fixed = equilibrium(sc), equilibrium(_fixed(sc))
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
        f"by {_deg(d_beta)} from that on a fixed base",
    )


@dataclass(frozen=True)
class _AxisCheck:
    """The first-order tongues of one axis at :data:`VIBRATION`, with the exact checks."""

    evidence: tuple[Evidence, ...]
    predicted_unstable: tuple[bool, ...]
    exact_unstable: tuple[bool, ...]
    opened: frozenset[str]
    closed: frozenset[str]


def _axis_check(sc: Scenario, axis: ExcitationAxis, exact: bool) -> _AxisCheck:
    evidence: list[Evidence] = []
    unstable_pred, unstable_exact = [], []
    opened: set[str] = set()
    closed: set[str] = set()
    va = vibration_analysis(sc, axis)
    for r in va.first_order():
        t = r.tongue(VIBRATION)
        if t is None:
            closed.add(r.label)
            continue
        opened.add(r.label)
        ex = None
        if exact and r.label == "principal 2ω[nutation]":
            ex = floquet_exponent(sc, axis)(t.centre, VIBRATION)
            unstable_exact.append(ex > 0.5 * t.growth_rate)
        elif exact and r.label == "principal 2ω[slow]":
            # One excitation period is hours: the reduced (scaled-inertia) analysis.
            ex = slow_floquet(sc, Excitation(axis, VIBRATION, t.centre)).largest_exponent
            unstable_exact.append(ex > 0.5 * t.growth_rate)
        unstable_pred.append(t.growth_rate > 0.0)
        evidence.append(
            Evidence(
                f"{axis} {VIBRATION:g} m/s²: growth at the centre of {r.label}",
                t.growth_rate,
                ex,
                "1/s",
            )
        )
        evidence.append(
            Evidence(f"{axis} {VIBRATION:g} m/s²: width of {r.label}", t.width, None, "rad/s")
        )
    return _AxisCheck(
        tuple(evidence),
        tuple(unstable_pred),
        tuple(unstable_exact),
        frozenset(opened),
        frozenset(closed),
    )


def _combination_check(sc: Scenario) -> tuple[Evidence, bool] | None:
    # The combination tongue lies next to the direct resonance, where the forced
    # response is large: it is checked at a hundredth of the amplitude.
    r = vibration_analysis(sc, "sway").resonance("combination (ω[nutation] + ω[slow])")
    t = r.tongue(COMBINATION_CHECK)
    if t is None:
        return None
    ex = floquet_exponent(sc, "sway")(t.centre, COMBINATION_CHECK)
    label = f"sway {COMBINATION_CHECK:g} m/s²: growth at the centre of {r.label}"
    return Evidence(label, t.growth_rate, ex, "1/s"), ex > 0.5 * t.growth_rate


#: The axes of the stability claim, in the order of its evidence.
STABILITY_AXES: tuple[ExcitationAxis, ...] = ("heave", "sway", "surge")


def _stability_checks(sc: Scenario, exact: bool, pool: ThreadPoolExecutor) -> Callable[[], Claim]:
    """Start the stability claim's analyses in ``pool`` (one task per axis, and the
    combination check: each integrates its own compiled equations, and heyoka releases
    the interpreter while it integrates, so they run side by side); the returned
    function waits for them and makes the claim."""
    axes = [pool.submit(_axis_check, sc, axis, exact) for axis in STABILITY_AXES]
    combination = pool.submit(_combination_check, sc) if exact else None
    return lambda: _stability(
        [f.result() for f in axes], combination.result() if combination else None, exact
    )


def _stability(
    checks: Sequence[_AxisCheck], combination: tuple[Evidence, bool] | None, exact: bool
) -> Claim:
    evidence = [e for c in checks for e in c.evidence]
    unstable_pred = [u for c in checks for u in c.predicted_unstable]
    unstable_exact = [u for c in checks for u in c.exact_unstable]
    opened = set().union(*(c.opened for c in checks))
    closed = set().union(*(c.closed for c in checks))
    combination_ok = None
    if combination is not None:
        evidence.append(combination[0])
        combination_ok = combination[1]
    verdict: ClaimVerdict
    if not unstable_exact:
        verdict = "holds" if any(unstable_pred) else "does not hold"
        checked = "not checked by the exact Floquet exponent"
    else:
        confirmed = [all(unstable_exact), bool(combination_ok)]
        verdict = (
            "holds" if all(confirmed) else "holds in part" if any(confirmed) else "does not hold"
        )
        checked = (
            "the exact Floquet exponent "
            + ("confirms" if confirmed[0] else "does not confirm")
            + " the principal tongues (nutation and north-seeking) and "
            + ("confirms" if confirmed[1] else "does not confirm")
            + f" the sum combination tongue (sway, {COMBINATION_CHECK:g} m/s²)"
        )
    return Claim(
        "conclusion",
        "the base motion can make the gyrocompass lose stability through principal and "
        "combination resonances",
        tuple(evidence),
        verdict,
        f"averaging finds tongues open at 1 m/s² for {', '.join(sorted(opened))}, closed for "
        f"{', '.join(sorted(closed - opened)) or 'none'}; {checked}",
    )


def _boundaries_in_paper(sc: Scenario) -> Claim:
    # A symbolic identity, proved when paper/_generated.py is written (SymPy seconds).
    same = generated.EQUATION_24_IS_16
    va = vibration_analysis(sc, "sway")
    t = va.resonance("principal 2ω[nutation]").tongue(VIBRATION)
    assert t is not None
    return Claim(
        "conclusion",
        "the boundaries of dynamic instability were found in the first and second "
        "approximations, by averaging (Bogolyubov's second theorem)",
        (
            Evidence("(24) minus (16), symbolically", 0.0 if same else 1.0, None, ""),
            Evidence(
                f"width of the principal nutation tongue, sway {VIBRATION:g} m/s²",
                t.width,
                None,
                "rad/s",
            ),
        ),
        "does not hold" if same else "holds in part",
        "the paper's (22)–(24) have the constant coefficients of (16): with the harmonic part "
        "of the base motion dropped no boundary can follow from them; the boundaries exist "
        "(averaging of the variational equations with the vibration kept, "
        f"e.g. {t.width:.3g} rad/s wide at 2ω_n), but are not in the paper",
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
        stability = _stability_checks(scenario, exact, pool)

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
                _combination_frequencies(sc),
                _inner_frame(sc, rep),
                stability(),
                _boundaries_in_paper(sc),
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
