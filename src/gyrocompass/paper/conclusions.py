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

import itertools
import math
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass, replace

import numpy as np
from threadpoolctl import threadpool_limits

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.analysis.approximation.drift import DriftFit, exact_drift
from gyrocompass.analysis.marine.settling import SETTLE_BAND, settle_point
from gyrocompass.analysis.marine.signal import fit_sine
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.analysis.steady.modes import Modes
from gyrocompass.model import Damping, InitialState, Scenario
from gyrocompass.paper.claims import (
    AZIMUTH_DAMPING,
    MUCH_LARGER,
    NOTICEABLE,
    SPINS,
    SWING_PERIODS,
    TILT,
    Claim,
    ClaimVerdict,
    Evidence,
    conditions,
    deg,
    fixed,
)
from gyrocompass.paper.claims import COMBINATION_CHECK as COMBINATION_CHECK
from gyrocompass.paper.claims import VIBRATION as VIBRATION
from gyrocompass.paper.reproduce import DRIFT_RUN, NUTATION_RATE, Reproduction
from gyrocompass.paper.runs import with_rates
from gyrocompass.paper.stability_claims import (
    STABILITY_AXES,
    boundaries_in_paper,
    combination_frequencies,
    stability_checks,
)
from gyrocompass.solvers import simulate

_RATE2 = "rad/s per (rad/s)²"


def _slow_swing(mo: Modes, sc: Scenario) -> float:
    """Amplitude of α in the slow (north-seeking) mode that the start of ``sc`` excites,
    by the exact linearisation at the steady position (rad)."""
    eq = mo.equilibrium
    i = sc.initial
    offset = np.array([i.alpha - eq.alpha, i.beta - eq.beta, i.alpha_rate, i.beta_rate])
    lam, vectors = np.linalg.eig(mo.state_matrix)
    weights = np.linalg.solve(vectors, offset)
    # The slow pair: the two eigenvalues of smallest modulus; each carries half the swing.
    slow = np.argsort(np.abs(lam))[:2]
    return float(sum(abs(weights[k] * vectors[0, k]) for k in slow))


def _north(sc: Scenario) -> Claim:
    at_rest = fixed(sc)
    undamped = settle_point(at_rest)
    period = undamped.damped_period
    swing = _slow_swing(undamped.modes, at_rest)
    # The averaged model resolves hours of the slow motion in a fraction of a second;
    # the exact solution's nutation would take a minute a period to follow.
    run = simulate(
        at_rest, duration=SWING_PERIODS * period, output_step=period / 720.0, model="averaged"
    )
    high, low = float(np.max(run.alpha)), float(np.min(run.alpha))
    run_period = 2.0 * math.pi / fit_sine(run.t, run.alpha).angular_frequency
    damped = replace(
        at_rest,
        instrument=replace(at_rest.instrument, damping=Damping(azimuth=AZIMUTH_DAMPING)),
    )
    settled = settle_point(damped)
    settle_time = settled.predicted_settle_time(swing)
    where, start = conditions(at_rest), conditions(at_rest, start=True)
    decay = undamped.decay_rate + 0.0  # no -0.0
    north = abs(undamped.alpha) < NOTICEABLE and abs(0.5 * (high + low)) < NOTICEABLE
    verdict: ClaimVerdict = (
        "does not hold" if not north else "holds" if decay > 0.0 else "holds in part"
    )
    damped_where = f"{where}; damping in azimuth c_a = {AZIMUTH_DAMPING:g} N·m·s/rad"
    return Claim(
        "introduction",
        "on a base fixed to the Earth the axis of the gyrocompass settles pointing north",
        (
            Evidence("steady azimuth α*", None, undamped.alpha, "rad", where),
            Evidence("decay rate of the slow mode", None, decay, "1/s", where),
            Evidence("period of the slow mode, small swings", None, period, "s", where),
            Evidence("period of the swing", run_period, None, "s", start),
            Evidence(
                "swing of α about north (half the range)",
                0.5 * (high - low),
                swing,
                "rad",
                start,
            ),
            Evidence("mean azimuth over the swing", 0.5 * (high + low), None, "rad", start),
            Evidence("steady azimuth α*, damped", None, settled.alpha, "rad", damped_where),
            Evidence(
                "decay rate of the slow mode, damped", None, settled.decay_rate, "1/s", damped_where
            ),
            Evidence(
                f"time to settle from the swing to within {deg(SETTLE_BAND / 2)}",
                None,
                settle_time,
                "s",
                damped_where,
            ),
        ),
        verdict,
        f"{'the instrument is undamped' if decay == 0.0 else 'the instrument'}: started at "
        f"α0 = {deg(at_rest.initial.alpha)}, β0 = {deg(at_rest.initial.beta)} on a base at "
        f"rest it {'does not settle but ' if decay == 0.0 else ''}swings ±{deg(swing)} about "
        f"north (mean {deg(0.5 * (high + low))}) with the slow period {period / 3600:.3g} h"
        f"{' for ever' if decay == 0.0 else ''} "
        f"(exact linearisation: decay rate {decay:.2g} 1/s; the nutation-averaged model "
        f"over two periods gives the swing ±{deg(0.5 * (high - low))} and, the swing "
        f"being wide, a period {run_period / period - 1.0:.1%} longer); it points north on "
        "average"
        + (", and settles there only with damping" if decay == 0.0 else "")
        + f": with damping in azimuth of {AZIMUTH_DAMPING:g} N·m·s/rad (damping "
        f"ratio {settled.damping_ratio:.2g}) it settles at {deg(settled.alpha)} within "
        f"{deg(SETTLE_BAND / 2)} in {settle_time / 3600:.3g} h",
    )


def _any_turn(sc: Scenario) -> Claim:
    courses = (0.0, math.pi / 2, math.pi, 3 * math.pi / 2)
    cases = [("the example's base", sc.base.acceleration)]
    if any(sc.base.acceleration):
        cases.append(("a steady voyage (no acceleration)", (0.0, 0.0, 0.0)))
    evidence, azimuths = [], []
    for label, acc in cases:
        alphas = []
        for k in courses:
            s = replace(sc, base=replace(sc.base, course=k, acceleration=acc))
            alphas.append(equilibrium(s).alpha)
            evidence.append(
                Evidence(
                    f"steady azimuth α* at course {math.degrees(k):.0f}°, {label}",
                    None,
                    alphas[-1],
                    "rad",
                    conditions(s),
                )
            )
        azimuths.append(alphas)
    first = azimuths[0]
    spread = max(first) - min(first)
    steady = (
        f"; on a steady voyage (a = 0) the speed error alone gives {deg(azimuths[1][0])} "
        f"and {deg(azimuths[1][2])} at courses 0° and 180°"
        if len(azimuths) > 1
        else ""
    )
    return Claim(
        "model",
        "whatever turns the ship makes, the axis always points north",
        tuple(evidence),
        "does not hold" if spread > NOTICEABLE else "holds",
        f"with the example's speed, latitude and constant acceleration (a = "
        f"{sc.base.acceleration} m/s² east, north, up, held in geographic axes as the paper "
        f"holds it) the steady azimuth is {deg(first[0])}, {deg(first[1])}, "
        f"{deg(first[2])} and {deg(first[3])} at courses 0°, 90°, 180° and 270° (spread "
        f"{deg(spread)}){steady}; a turn also starts a transient about the new steady "
        "azimuth",
    )


def _no_deviation(sc: Scenario, rep: Reproduction) -> Claim:
    cf = ap.closed_form(sc)
    fa = ap.first_approximation(sc, corrected=True)
    slope = rep.runs.drift_alpha.alpha_zero
    eq, eq_fixed = equilibrium(sc), equilibrium(fixed(sc))
    d_alpha, d_beta = eq.alpha - eq_fixed.alpha, eq.beta - eq_fixed.beta
    noticeable = max(abs(d_alpha), abs(d_beta)) > NOTICEABLE
    from_rest = conditions(with_rates(sc, 0.0, 0.0), start=True)
    against = f"{conditions(sc)}, against {conditions(fixed(sc))}"
    return Claim(
        "after (21)",
        "if the base moves, its motion causes no deviation of the rotor's frames",
        (
            Evidence("azimuth drift from rest, C_α1", cf.C_alpha1, slope.slope, "rad/s", from_rest),
            Evidence(
                "azimuth drift from the zeroth-order torque",
                fa.precession_rates[0],
                slope.slope,
                "rad/s",
                from_rest,
            ),
            Evidence("steady azimuth α*, moving minus fixed base", None, d_alpha, "rad", against),
            Evidence("steady elevation β*, moving minus fixed base", None, d_beta, "rad", against),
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
                "nutation amplitude of α per unit initial rate",
                row.recomputed,
                row.exact,
                "s",
                conditions(with_rates(rep.scenario, NUTATION_RATE, 0.0), start=True),
            ),
        ),
        "holds" if abs(ratio - 1.0) < 0.01 else "holds in part",
        f"the exact nutation amplitude is {row.exact:.4g} s × the initial rate, "
        f"{ratio:.4f} × J_e/H: proportional to the rate",
    )


def nutation_per_rate(sc: Scenario) -> float:
    """The exact nutation amplitude of α per unit initial rate α̇0, s: the run from
    ``sc``'s angles with α̇0 = :data:`NUTATION_RATE` minus the run from rest, over 30
    nutation periods, fitted with a sinusoid."""
    period = 2.0 * math.pi * sc.instrument.equatorial_inertia / sc.instrument.angular_momentum
    kw = {"duration": 30.0 * period, "output_step": period / 40.0, "tolerance": 1e-15}
    run = simulate(with_rates(sc, NUTATION_RATE, 0.0), **kw)  # type: ignore[arg-type]
    rest = simulate(with_rates(sc, 0.0, 0.0), **kw)  # type: ignore[arg-type]
    return fit_sine(run.t, run.alpha - rest.alpha).amplitude / NUTATION_RATE


def _fast_spin(sc: Scenario) -> Claim:
    rotor = sc.instrument.rotor
    spun = [
        replace(
            sc,
            instrument=replace(sc.instrument, rotor=replace(rotor, spin_rate=f * rotor.spin_rate)),
        )
        for f in SPINS
    ]
    quiet = [replace(s, base=replace(s.base, acceleration=(0.0, 0.0, 0.0))) for s in spun]
    evidence, nutation, steady, speed = [], [], [], []
    for s, q in zip(spun, quiet, strict=True):
        je_h = s.instrument.equatorial_inertia / s.instrument.angular_momentum
        nutation.append(nutation_per_rate(s))
        steady.append(equilibrium(s).alpha)
        speed.append(equilibrium(q).alpha)
        evidence += [
            Evidence(
                "nutation amplitude of α per unit initial rate",
                je_h,
                nutation[-1],
                "s",
                conditions(with_rates(s, NUTATION_RATE, 0.0), start=True, spin=True),
            ),
            Evidence("steady azimuth α*", None, steady[-1], "rad", conditions(s, spin=True)),
            Evidence(
                "steady azimuth α*, no acceleration",
                None,
                speed[-1],
                "rad",
                conditions(q, spin=True),
            ),
        ]
    rpms = [s.instrument.rotor.spin_rate * 30.0 / math.pi for s in spun]
    nutation_falls = all(b < a for a, b in itertools.pairwise(nutation))
    steady_falls = all(abs(b) < abs(a) for a, b in itertools.pairwise(steady))
    verdict: ClaimVerdict = (
        "holds"
        if nutation_falls and steady_falls
        else "holds in part"
        if nutation_falls or steady_falls
        else "does not hold"
    )
    spins = ", ".join(f"{r:.5g}" for r in rpms)
    constancy = nutation[0] * rpms[0] / (nutation[-1] * rpms[-1])
    return Claim(
        "after (21)",
        "to reduce the deviation, spin the rotor as fast as possible",
        tuple(evidence),
        verdict,
        f"at {spins} rpm the exact nutation amplitude per unit initial rate is "
        + ", ".join(f"{x:.4g}" for x in nutation)
        + f" s (amplitude × spin the same to {constancy:.4f}): the nutation falls as the "
        "spin rises; the steady azimuth does not: with the example's constant acceleration "
        "it is "
        + ", ".join(deg(x) for x in steady)
        + ", and on a steady voyage the speed error, "
        + ", ".join(deg(x) for x in speed)
        + ", does not depend on the spin at all",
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
        rates = (NUTATION_RATE, 0.0) if which == "alpha" else (0.0, NUTATION_RATE)
        start = conditions(with_rates(rep.scenario, *rates), start=True)
        evidence += [
            Evidence(f"⟨α̇2⟩ / {label}²", pa, ea, _RATE2, start),
            Evidence(f"⟨β̇2⟩ / {label}²", pb, eb, _RATE2, start),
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


@dataclass(frozen=True)
class TiltDrift:
    """The mean azimuth drift after α̇0 = :data:`NUTATION_RATE` from one initial tilt,
    per unit rate² (rad/s per (rad/s)²), on the scenario's base and on a base at rest.

    Attributes
    ----------
    beta0
        The initial tilt, rad.
    label
        What the tilt is.
    moving, rest
        The complete second-order average on the scenario's base and on a base at rest.
    moving_exact, rest_exact
        The same measured on the exact solution (:func:`exact_drift`, the part even in
        the rates), with their uncertainties.
    moving_conditions, rest_conditions
        The conditions of each (:func:`conditions`).
    """

    beta0: float
    label: str
    moving: float
    rest: float
    moving_exact: DriftFit
    rest_exact: DriftFit
    moving_conditions: str
    rest_conditions: str

    @property
    def base_part(self) -> float:
        """The part of the drift the base motion causes, by averaging."""
        return self.moving - self.rest

    @property
    def base_part_exact(self) -> float:
        """The same on the exact solution."""
        return self.moving_exact.slope - self.rest_exact.slope

    @property
    def base_part_uncertainty(self) -> float:
        """Its uncertainty (the two fits' combined)."""
        return math.hypot(self.moving_exact.uncertainty, self.rest_exact.uncertainty)


def tilt_drifts(sc: Scenario) -> tuple[TiltDrift, ...]:
    """The azimuth drift's two parts at the paper's β0 = 0, at the steady tilt β* of
    ``sc``'s base and at the stated :data:`TILT` (each started at α0 of ``sc`` with
    α̇0 = :data:`NUTATION_RATE`)."""
    tilts = (
        (0.0, "β0 = 0 (the paper's)"),
        (equilibrium(sc).beta, "β0 = β*, the example's steady tilt"),
        (TILT, f"β0 = {TILT:g} rad"),
    )
    scale = NUTATION_RATE**2
    out = []
    for beta0, label in tilts:
        init = InitialState(sc.initial.alpha, beta0, NUTATION_RATE, 0.0)
        moving, rest = replace(sc, initial=init), replace(fixed(sc), initial=init)
        fits = [exact_drift(v, duration=DRIFT_RUN).alpha_even for v in (moving, rest)]
        out.append(
            TiltDrift(
                beta0,
                label,
                av.averaged_drift(moving).alpha_rate / scale,
                av.averaged_drift(rest).alpha_rate / scale,
                replace(
                    fits[0], slope=fits[0].slope / scale, uncertainty=fits[0].uncertainty / scale
                ),
                replace(
                    fits[1], slope=fits[1].slope / scale, uncertainty=fits[1].uncertainty / scale
                ),
                conditions(moving, start=True),
                conditions(rest, start=True),
            )
        )
    return tuple(out)


def _drift_evidence(d: TiltDrift) -> list[Evidence]:
    return [
        Evidence(
            f"⟨α̇2⟩ / α̇0², {d.label}, moving base",
            d.moving,
            d.moving_exact.slope,
            _RATE2,
            d.moving_conditions,
        ),
        Evidence(
            f"⟨α̇2⟩ / α̇0², {d.label}, base at rest",
            d.rest,
            d.rest_exact.slope,
            _RATE2,
            d.rest_conditions,
        ),
        Evidence(
            f"⟨α̇2⟩ / α̇0², {d.label}: the base's part (moving minus at rest)",
            d.base_part,
            d.base_part_exact,
            _RATE2,
            d.moving_conditions,
        ),
    ]


def _magnus_plus_base(drifts: Sequence[TiltDrift]) -> Claim:
    evidence = _drift_evidence(drifts[0])
    ratios = []
    for d in drifts[1:]:
        ratio = abs(d.base_part_exact / d.rest_exact.slope)
        ratios.append(ratio)
        evidence += [
            *_drift_evidence(d),
            Evidence(
                f"the base's part over the part at rest, {d.label}",
                abs(d.base_part / d.rest),
                ratio,
                "",
                d.moving_conditions,
            ),
        ]
    same = [0.1 < r < 10.0 for r in ratios]
    verdict: ClaimVerdict = (
        "holds" if all(same) else "holds in part" if any(same) else "does not hold"
    )
    zero, *tilted = drifts
    told = "; ".join(
        f"at {d.label} ({deg(d.beta0)}) the drift is {d.moving_exact.slope:.3g}, at rest "
        f"{d.rest_exact.slope:.3g}: the base's part is {r:.3g} times the rest"
        for d, r in zip(tilted, ratios, strict=True)
    )
    return Claim(
        "after (23)",
        "the azimuth drift is Magnus's term plus a part of the same order caused by the "
        "base motion",
        tuple(evidence),
        verdict,
        f"at β0 = 0 the part without the base vanishes (exact {zero.rest_exact.slope:.2g} ± "
        f"{zero.rest_exact.uncertainty:.1g}, averaging {zero.rest:.2g} rad/s per (rad/s)²) "
        f"and the drift is the base's alone ({zero.base_part_exact:.3g}); where the paper's "
        f"formula has both parts (β0 ≠ 0), exact: {told}; the base's part hardly changes "
        "with the tilt, the rest grows with it, so they are of the same order only at "
        "large tilts",
    )


def _base_part_at_zero_tilt(sc: Scenario, drifts: Sequence[TiltDrift]) -> Claim:
    zero, *tilted = drifts
    # The Earth-rate terms vanish at β0 = 0: bound them by the exact fit's 2σ.
    earth_bound = abs(zero.rest_exact.slope) + 2.0 * zero.rest_exact.uncertainty
    small = abs(zero.base_part_exact) * MUCH_LARGER < earth_bound
    horizontal = sc.earth.rate * math.cos(sc.base.latitude)
    per_rate = abs(zero.base_part_exact) * NUTATION_RATE**2
    return Claim(
        "after (23)",
        "with the inner frame started level (β0 = 0) the additional drift rate caused by "
        "the base motion is quite small",
        (
            *_drift_evidence(zero),
            *(_drift_evidence(d)[2] for d in tilted),
            Evidence(
                f"the base's part after α̇0 = {NUTATION_RATE:g} rad/s, β0 = 0",
                None,
                per_rate,
                "rad/s",
                zero.moving_conditions,
            ),
            Evidence(
                "the Earth's horizontal rate ω cos φ", None, horizontal, "rad/s", conditions(sc)
            ),
        ),
        "holds" if small else "does not hold",
        f"at β0 = 0 the terms without the base (Earth rate, gravity) vanish (exact "
        f"{zero.rest_exact.slope:.2g} ± {zero.rest_exact.uncertainty:.1g} rad/s per "
        f"(rad/s)²), and the base's part, {zero.base_part_exact:.3g}, is the whole drift, "
        "as large as at "
        + " and ".join(f"{d.label} ({d.base_part_exact:.3g})" for d in tilted)
        + f": not small beside the rest. In itself it is tiny, {per_rate:.2g} rad/s after "
        f"α̇0 = {NUTATION_RATE:g} rad/s ({per_rate / horizontal:.1g} of ω cos φ), as every "
        "second-order drift of the example is",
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
            Evidence("largest Re λ of (24)", growth, None, "1/s", conditions(sc, start=True)),
            Evidence(
                f"mean azimuth drift after α̇0 = {NUTATION_RATE:g} rad/s",
                None,
                exact_rate,
                "rad/s",
                conditions(with_rates(sc, NUTATION_RATE, 0.0), start=True),
            ),
        ),
        "holds" if unstable else "does not hold",
        "a constant forcing of (22)–(23), whose operator is that of (16) with roots on the "
        f"imaginary axis (largest Re λ = {growth:.2g} 1/s), makes the angles drift at a "
        "constant mean rate (exact: "
        f"{exact_rate:.3g} rad/s): a drift, not a loss of stability",
    )


def _inner_frame(sc: Scenario, rep: Reproduction) -> Claim:
    moving, at_rest = sc, fixed(sc)
    accelerated = replace(at_rest, base=replace(at_rest.base, acceleration=sc.base.acceleration))
    sailing = replace(sc, base=replace(sc.base, acceleration=(0.0, 0.0, 0.0)))
    tilt = {k: equilibrium(v).beta for k, v in (("moving", moving), ("rest", at_rest))}
    tilt |= {k: equilibrium(v).beta for k, v in (("acc", accelerated), ("speed", sailing))}
    d_beta = tilt["moving"] - tilt["rest"]
    _, eb, _, pb = _drift_pair(rep, "alpha")
    # The inner frame's mean drift after an initial rate of NUTATION_RATE, over an hour.
    drift_hour = abs(eb) * NUTATION_RATE**2 * 3600.0
    noticeable = max(abs(d_beta), drift_hour) > NOTICEABLE
    start = conditions(with_rates(sc, NUTATION_RATE, 0.0), start=True)
    return Claim(
        "conclusion",
        "the base motion causes no noticeable deviation of the inner frame",
        (
            Evidence(
                "steady elevation β* of the spin axis",
                None,
                tilt["rest"],
                "rad",
                conditions(at_rest),
            ),
            Evidence(
                "steady elevation β* of the spin axis",
                None,
                tilt["moving"],
                "rad",
                conditions(moving),
            ),
            Evidence(
                "steady elevation β*, moving minus fixed base",
                None,
                d_beta,
                "rad",
                f"{conditions(moving)}, against {conditions(at_rest)}",
            ),
            Evidence(
                "steady elevation β*, constant acceleration alone minus fixed base",
                None,
                tilt["acc"] - tilt["rest"],
                "rad",
                conditions(accelerated),
            ),
            Evidence(
                "steady elevation β*, speed alone minus fixed base",
                None,
                tilt["speed"] - tilt["rest"],
                "rad",
                conditions(sailing),
            ),
            Evidence("⟨β̇2⟩ / α̇0²", pb, eb, "rad/s per (rad/s)²", start),
            Evidence(
                "inner frame's mean drift in an hour",
                abs(pb) * NUTATION_RATE**2 * 3600.0,
                drift_hour,
                "rad",
                start,
            ),
        ),
        "does not hold" if noticeable else "holds",
        f"the inner frame (the inner gimbal, angle β: the spin axis's elevation) does not "
        f"drift noticeably ({drift_hour:.2g} rad in an hour after α̇0 = {NUTATION_RATE} "
        f"rad/s), but the base motion moves its steady position by {deg(d_beta)} (from "
        f"{deg(tilt['rest'])} on a base at rest to {deg(tilt['moving'])} on the example's), "
        f"{abs(d_beta) / NOTICEABLE:.3g} times the {deg(NOTICEABLE)} that counts as noticeable: "
        f"the constant acceleration alone moves it by {deg(tilt['acc'] - tilt['rest'])} (the "
        f"pendulum follows the apparent vertical), the speed alone by "
        f"{deg(tilt['speed'] - tilt['rest'])}",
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
            drifts = tilt_drifts(sc)
            return (
                _north(sc),
                _any_turn(sc),
                _no_deviation(sc, rep),
                _small_rates(rep),
                _fast_spin(sc),
                _outer_exceeds(rep),
                _magnus_plus_base(drifts),
                _base_part_at_zero_tilt(sc, drifts),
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
