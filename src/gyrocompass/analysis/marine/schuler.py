"""Schuler tuning and the ballistic deflection of a speed or course change.

A gyrocompass whose undamped north-seeking period equals Schuler's
:math:`T_S = 2\\pi\\sqrt{R/g}` (84.4 min on the Earth) is deflected by a change of the
ship's north speed exactly by the change of its speed error: it moves to its new settle
point and does not swing about it.  :func:`schuler_design` finds the spin or the
pendulosity that tune an instrument at a design latitude, from the exact linearised
equations (beside the classical formula); :func:`ballistic_deflection` measures the
deflection of a manoeuvre on the exact solution.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Literal

from scipy.optimize import brentq

from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.analysis.steady.modes import modes
from gyrocompass.model import (
    BaseMotion,
    ComputationError,
    Damping,
    Earth,
    Gyrocompass,
    InitialState,
    InputError,
    Leg,
    Scenario,
)
from gyrocompass.model.base import MAX_LATITUDE
from gyrocompass.solvers import simulate

Keep = Literal["spin", "pendulosity"]
# Widenings of the root's bracket, by e^2 each side, before the design gives up.
_WIDENINGS = 8


def schuler_period(earth: Earth) -> float:
    """:math:`T_S = 2\\pi\\sqrt{R/g}`, s (5064 s = 84.4 min for WGS-84 R and standard g)."""
    return 2.0 * math.pi * math.sqrt(earth.radius / earth.gravity)


def undamped_period(instrument: Gyrocompass, earth: Earth, latitude: float) -> float:
    """The exact linear north-seeking period of ``instrument`` without its damping, on a
    base at rest at ``latitude``, s."""
    bare = replace(instrument, damping=Damping())
    return modes(Scenario(bare, BaseMotion(latitude=latitude), earth)).slow_period


@dataclass(frozen=True)
class SchulerDesign:
    """Spin and pendulosity that make the undamped period Schuler's at a latitude.

    Attributes
    ----------
    latitude
        Design latitude, rad.
    schuler_period
        :math:`T_S`, s.
    keep
        ``"spin"`` (the rotor's spin kept, the pendulosity chosen) or ``"pendulosity"``.
    spin_rate, angular_momentum, pendulosity, offset
        The tuned instrument: rad/s, N·m·s, kg·m, m.
    classical_spin_rate, classical_pendulosity
        From the classical condition :math:`m l/H = 1/(R\\omega\\cos\\varphi)`.
    classical_period
        The exact undamped period of the classical design, s.
    instrument
        The tuned instrument (damping and parts as given).
    """

    latitude: float
    schuler_period: float
    keep: Keep
    spin_rate: float
    angular_momentum: float
    pendulosity: float
    offset: float
    classical_spin_rate: float
    classical_pendulosity: float
    classical_period: float
    instrument: Gyrocompass

    def to_dict(self) -> dict[str, Any]:
        return {
            "latitude_deg": math.degrees(self.latitude),
            "schuler_period_min": self.schuler_period / 60.0,
            "keep": self.keep,
            "spin_rate_rad_s": self.spin_rate,
            "spin_rpm": self.spin_rate * 30.0 / math.pi,
            "angular_momentum_N_m_s": self.angular_momentum,
            "pendulosity_kg_m": self.pendulosity,
            "offset_m": self.offset,
            "classical_spin_rate_rad_s": self.classical_spin_rate,
            "classical_pendulosity_kg_m": self.classical_pendulosity,
            "classical_period_min": self.classical_period / 60.0,
        }


def _with(instrument: Gyrocompass, keep: Keep, x: float) -> Gyrocompass:
    if keep == "spin":
        return replace(instrument, offset=x / instrument.mass)
    return replace(instrument, rotor=replace(instrument.rotor, spin_rate=x))


@dataclass(frozen=True)
class _ClassicalDesign:
    """The classical design a tuning starts from: its pendulosity, kg·m, its spin, rad/s,
    and ``x0``, the value of the quantity chosen (pendulosity or spin)."""

    pendulosity: float
    spin_rate: float
    x0: float


def _check_design_input(earth: Earth, latitude: float, keep: Keep) -> None:
    """Refuse a ``keep``, a latitude or an Earth for which no Schuler design is defined."""
    if keep not in ("spin", "pendulosity"):
        raise InputError(f"keep must be 'spin' or 'pendulosity'; got {keep!r}")
    if not abs(latitude) < MAX_LATITUDE:
        raise InputError(
            "--schuler-latitude must satisfy |latitude| < 89 deg; got "
            f"{math.degrees(latitude):g} deg"
        )
    # Undefined, not failed, where there is no period to tune: no gravity (Schuler's
    # period is infinite), no Earth rate (no north-seeking motion), a top-heavy pendulum
    # (its slow pair is real at any spin).
    if not earth.gravity > 0.0:
        raise InputError(
            "Schuler tuning needs earth.gravity > 0 (the Schuler period 2 pi sqrt(R/g) is "
            f"infinite without gravity); got {earth.gravity:g} m/s^2"
        )
    if earth.rate == 0.0:
        raise InputError(
            "Schuler tuning needs earth.rate other than 0 (on a laboratory base the "
            "instrument has no north-seeking period to tune); got 0 rad/s"
        )


def _check_reachable(earth: Earth, t_s: float, horizontal: float) -> None:
    """Refuse an Earth whose horizontal rate alone is above Schuler's frequency."""
    # omega_s^2 ~ omega_h (m l g/H + omega_h) >= omega_h^2 whatever m l/H: no design
    # reaches Schuler's frequency sqrt(g/R) if the Earth's horizontal rate exceeds it.
    w_h, w_schuler = horizontal / earth.radius, 2.0 * math.pi / t_s
    if not w_h < w_schuler:
        raise InputError(
            f"Schuler tuning needs the Earth's horizontal rate |earth.rate| cos(latitude) = "
            f"{w_h:.3g} rad/s below Schuler's frequency sqrt(g/R) = {w_schuler:.3g} rad/s (its "
            "gyroscopic stiffness alone makes the north-seeking period shorter than "
            f"{t_s / 60.0:.3g} min); got earth.rate {earth.rate:g} rad/s, earth.gravity "
            f"{earth.gravity:g} m/s^2"
        )


def _classical_design(instrument: Gyrocompass, keep: Keep, horizontal: float) -> _ClassicalDesign:
    """The classical condition :math:`m l/H = 1/(R\\omega\\cos\\varphi)` solved for the
    quantity not kept (``horizontal`` is :math:`R|\\omega|\\cos\\varphi`)."""
    h = instrument.angular_momentum
    if keep == "spin":
        classical_ml = abs(h) / horizontal
        classical_spin = instrument.rotor.spin_rate
        x0 = classical_ml
    else:
        if instrument.pendulosity == 0.0:
            raise InputError("keep='pendulosity' needs pendulum.offset > 0; got 0")
        if instrument.pendulosity < 0.0:
            raise InputError(
                "keep='pendulosity' needs pendulum.offset > 0: a top-heavy pendulum has no "
                "north-seeking period at any spin (its slow pair is real); got "
                f"{instrument.offset:g} m (keep the spin to choose the offset)"
            )
        classical_ml = instrument.pendulosity
        classical_spin = math.copysign(
            classical_ml * horizontal / instrument.rotor.axial_inertia, instrument.rotor.spin_rate
        )
        x0 = classical_spin
    return _ClassicalDesign(pendulosity=classical_ml, spin_rate=classical_spin, x0=x0)


def _tuned_value(
    instrument: Gyrocompass, earth: Earth, latitude: float, keep: Keep, x0: float, t_s: float
) -> float:
    """The pendulosity or spin (``keep``) near ``x0`` whose exact undamped period is ``t_s``."""

    def mismatch(log_x: float) -> float:
        x = math.copysign(math.exp(log_x), x0)
        return math.log(undamped_period(_with(instrument, keep, x), earth, latitude) / t_s)

    # The period goes as (H/ml)^(1/2): a bracket of a factor 1.5 each side holds it,
    # widened where the Earth rate's stiffness is near Schuler's (the period then
    # moves slowly with m l/H).
    lo, hi = math.log(abs(x0)) - 0.4, math.log(abs(x0)) + 0.4
    for _ in range(_WIDENINGS):
        if mismatch(lo) * mismatch(hi) < 0.0:
            break
        lo, hi = lo - 2.0, hi + 2.0
    else:
        raise InputError(
            f"no {'pendulosity' if keep == 'spin' else 'spin'} found within a factor "
            f"{math.exp(hi - math.log(abs(x0))):.3g} of the classical design that gives "
            f"Schuler's period at latitude {math.degrees(latitude):g} deg"
        )
    return math.copysign(math.exp(brentq(mismatch, lo, hi, xtol=1e-13, rtol=1e-13)), x0)


def schuler_design(
    instrument: Gyrocompass, earth: Earth, latitude: float, *, keep: Keep = "spin"
) -> SchulerDesign:
    """Tune ``instrument`` to Schuler's period at ``latitude``.

    Parameters
    ----------
    instrument
        The rotor and pendulum mass (and damping, parts) to tune; with ``keep="spin"``
        its offset is chosen, with ``keep="pendulosity"`` its spin (same sense).
    earth
        Rate, radius and gravity.
    latitude
        Design latitude, rad, :math:`|\\varphi| < 89^\\circ`.

    Notes
    -----
    Classically :math:`\\omega_s^2 = m l g\\,\\omega\\cos\\varphi/H = g/R`, i.e.
    :math:`m l/H = 1/(R\\omega\\cos\\varphi)`.  The exact linear period
    (:func:`~gyrocompass.analysis.steady.modes`) adds the gyroscopic stiffness of the Earth rate,
    :math:`\\omega_s^2 \\approx \\omega_h(m l g/H + \\omega_h)`, a relative change of
    :math:`R\\omega_h^2/g \\approx 3.5\\cdot10^{-3}\\cos^2\\varphi`; the design solves
    the exact period for :math:`T_S` (Brent's method about the classical value).
    """
    _check_design_input(earth, latitude, keep)
    t_s = schuler_period(earth)
    # The period does not depend on the sense of the Earth's rotation.
    horizontal = abs(earth.rate) * earth.radius * math.cos(latitude)
    _check_reachable(earth, t_s, horizontal)
    start = _classical_design(instrument, keep, horizontal)
    classical = _with(instrument, keep, start.x0)
    classical_period = undamped_period(classical, earth, latitude)
    x = _tuned_value(instrument, earth, latitude, keep, start.x0, t_s)
    tuned = _with(instrument, keep, x)
    return SchulerDesign(
        latitude=latitude,
        schuler_period=t_s,
        keep=keep,
        spin_rate=tuned.rotor.spin_rate,
        angular_momentum=tuned.angular_momentum,
        pendulosity=tuned.pendulosity,
        offset=tuned.offset,
        classical_spin_rate=start.spin_rate,
        classical_pendulosity=start.pendulosity,
        classical_period=classical_period,
        instrument=tuned,
    )


@dataclass(frozen=True)
class BallisticDeflection:
    """The deflection of the spin axis during a speed or course change.

    Attributes
    ----------
    exact
        :math:`\\alpha(t_1) - \\alpha(0)` on the exact solution started at the settle
        point, :math:`t_1` the end of the manoeuvre, rad.
    classical
        :math:`(m l/H)\\,\\Delta v_N`, rad (:math:`\\Delta v_N` the change of the north
        speed).
    settle_point_change
        :math:`\\alpha^*_1 - \\alpha^*_0`, the change of the exact settle point, rad.
    residual
        :math:`\\alpha(t_1) - \\alpha^*_1`: what the axis is left to swing about its new
        settle point, rad (zero for a tuned instrument).
    duration
        :math:`t_1`, s.
    north_speed_change
        :math:`\\Delta v_N`, m/s.
    """

    exact: float
    classical: float
    settle_point_change: float
    residual: float
    duration: float
    north_speed_change: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "exact_deg": math.degrees(self.exact),
            "classical_deg": math.degrees(self.classical),
            "settle_point_change_deg": math.degrees(self.settle_point_change),
            "residual_deg": math.degrees(self.residual),
            "duration_s": self.duration,
            "north_speed_change_m_s": self.north_speed_change,
        }


def manoeuvre_start(scenario: Scenario, leg: Leg) -> Scenario:
    """``scenario``'s steady start with ``leg`` as its only leg, started at rest at the
    settle point (the compass settled before the manoeuvre)."""
    base = replace(scenario.base, legs=(leg,), harmonics=(), follow_latitude=False)
    eq = equilibrium(replace(scenario, base=replace(base, legs=())))
    return replace(scenario, base=base, initial=InitialState(alpha=eq.alpha, beta=eq.beta))


def _after(scenario: Scenario, leg: Leg) -> Scenario:
    """The steady conditions after ``leg``."""
    b = scenario.base
    speed = leg.speed if leg.kind == "speed" and leg.speed is not None else b.speed
    course = leg.course if leg.kind == "turn" and leg.course is not None else b.course
    return replace(scenario, base=replace(b, speed=speed, course=course, legs=()))


def ballistic_deflection(scenario: Scenario, leg: Leg) -> BallisticDeflection:
    """Measure the deflection of the spin axis during the manoeuvre ``leg``.

    Parameters
    ----------
    scenario
        The instrument and the steady conditions before the manoeuvre (its legs are
        replaced by ``leg``).
    leg
        A speed change or a turn.

    Raises
    ------
    InputError
        If ``leg`` is a steady leg, or one that changes neither the speed nor the course
        (a stop of a ship at rest): there is no manoeuvre to measure.
    ComputationError
        If the manoeuvre's simulation does not complete.
    """
    if leg.kind == "steady":
        raise InputError("ballistic_deflection needs a speed change or a turn; got a steady leg")
    start = manoeuvre_start(scenario, leg)
    t1 = start.base.segments(math.inf)[0].end  # the whole manoeuvre, however long
    if not math.isfinite(t1):  # the leg changes nothing: the run would never end
        b = scenario.base
        raise InputError(
            f"ballistic_deflection needs a leg that changes the speed or the course; the "
            f"{leg.kind} leg keeps both (speed {b.speed:g} m/s, course "
            f"{math.degrees(b.course):g} deg)"
        )
    run = simulate(start, duration=t1, output_step=t1)
    if not run.completed:
        raise ComputationError(f"the manoeuvre's simulation did not complete: {run.message}")
    after = _after(scenario, leg)
    eq0 = equilibrium(replace(scenario, base=replace(scenario.base, legs=())))
    eq1 = equilibrium(after)
    b0, b1 = scenario.base, after.base
    dvn = b1.speed * math.cos(b1.course) - b0.speed * math.cos(b0.course)
    inst = scenario.instrument
    alpha1 = float(run.alpha[-1])
    return BallisticDeflection(
        exact=alpha1 - eq0.alpha,
        classical=inst.pendulosity / inst.angular_momentum * dvn,
        settle_point_change=eq1.alpha - eq0.alpha,
        residual=alpha1 - eq1.alpha,
        duration=t1,
        north_speed_change=dvn,
    )
