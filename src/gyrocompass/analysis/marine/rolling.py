"""The intercardinal rolling error: the steady (rectified) azimuth deviation of the
pendulous gyrocompass on a rolling and pitching deck.

The deck rolls by :math:`\\rho = A_r\\sin(\\nu t + \\psi_r)` and pitches by
:math:`\\theta = A_p\\sin(\\nu t + \\psi_p)` (one period :math:`T = 2\\pi/\\nu`), the
compass at height :math:`h` above the roll centre (``BaseMotion.lever_arm``).  The spin
axis then swings at the roll period about a mean azimuth that differs from the static
settle point :math:`\\alpha^*`; that difference is the rolling error.  It is computed
here two ways, and :func:`measured_rolling_error` measures it on a simulation.  The
periodic motion has a module of its own
(:mod:`~gyrocompass.analysis.marine.rolling_motion`) and so has the measurement
(:mod:`~gyrocompass.analysis.marine.rolling_measured`); their names are importable from
here too.

**The periodic motion** (:func:`rolling_error`, ``mean``): the steady response of the
full equations of motion is periodic with the roll, :math:`y(t + T) = y(t)`.  It is found
by harmonic balance (spectral collocation): :math:`y` sampled at :math:`N` equally spaced
times of one period, :math:`\\dot y` by the exact derivative of its trigonometric
interpolant, and Newton's method on :math:`D_N y - f(t_j, y_j) = 0` with
:math:`f` the first-order system every integrator runs
(:meth:`gyrocompass.equations.System.rhs`, damping and friction included).  The
nutation (:math:`\\omega_n \\gg N\\nu/2`) is not resolved, nor need it be: the forced
response holds only harmonics of :math:`\\nu`, and each is solved through the whole
linear operator, the gyroscopic terms included.  Its mean over the period is the mean
reading of a settled compass (if the periodic motion attracts, which the measurement
checks).

**The classical second-order formula** (``classical_error``).  While the deck swings,
the spin axis keeps its direction in space to first order (the gyroscopic stiffness
:math:`H\\nu` far exceeds the pendulum's :math:`m l g`).  Write the deck's small tilt
as the rotation vector :math:`\\boldsymbol\\phi = \\rho\\,\\mathbf f + \\theta\\,\\mathbf s`
(:math:`\\mathbf f` forward, :math:`\\mathbf s` to starboard) and take its components
about the spin axis, :math:`\\phi_s`, and about the horizontal axis :math:`x_1` across
it, :math:`\\phi_x`.  With :math:`K' = K + \\alpha` the ship's heading measured from the
spin axis,

.. math::

    \\phi_x = \\rho\\sin K' + \\theta\\cos K', \\qquad
    \\phi_s = \\rho\\cos K' - \\theta\\sin K'.

The pendulous element is tilted with the deck about :math:`x_1` by :math:`-\\phi_x`
relative to it (the axis stays put, the deck turns), and its mass :math:`m` at
:math:`l` below the suspension then feels, across the axis, gravity's component in deck
axes :math:`g\\phi_s` and the acceleration of the compass above the roll centre
:math:`h\\nu^2\\phi_s`.  The torque about the deck normal is
:math:`Q_\\alpha = -m l\\sin\\beta_D\\,f_{x}`, whose mean is
:math:`m l (g + h\\nu^2)\\langle\\phi_x\\phi_s\\rangle`.  Along the axis the compass
accelerates by :math:`h\\nu^2\\phi_x`; its torque :math:`-m l h\\nu^2\\phi_x` about
:math:`x_1` swings the axis in azimuth by
:math:`\\delta\\alpha = (m l h\\nu^2/H)\\int\\phi_x\\,dt`, which meets the deck's rate
:math:`\\dot\\phi_s` in the gyroscopic torque :math:`-H\\,\\delta\\alpha\\,\\dot\\phi_s`:
a second mean torque :math:`m l h\\nu^2\\langle\\phi_x\\phi_s\\rangle` (by parts).  The
mean of the exact identity
:math:`Q_\\alpha = \\tfrac{d}{dt}(H\\sin\\beta_D) - H\\,\\mathbf s\\cdot
(\\boldsymbol\\omega\\times\\mathbf z_D)` over a period leaves the Earth's horizontal
rate :math:`\\omega_h` acting on the azimuth, so the settled azimuth solves

.. math::

    H\\omega_h(\\sin\\alpha - \\sin\\alpha^*) = m l\\,(g + 2h\\nu^2)\\,P(K + \\alpha),
    \\qquad P(K') = \\langle\\phi_x\\phi_s\\rangle
    = \\tfrac12\\sin 2K'\\,(\\langle\\rho^2\\rangle - \\langle\\theta^2\\rangle)
      + \\cos 2K'\\,\\langle\\rho\\theta\\rangle,

with :math:`\\langle\\rho^2\\rangle = A_r^2/2`, :math:`\\langle\\theta^2\\rangle =
A_p^2/2`, :math:`\\langle\\rho\\theta\\rangle = \\tfrac12A_rA_p\\cos(\\psi_r-\\psi_p)`.
For small errors it is the classical intercardinal rolling error of a single pendulous
rotor, :math:`\\Delta\\alpha \\approx m l (g + 2h\\nu^2)\\,A_r^2\\sin 2K/(4H\\omega_h)`
for pure roll (largest on intercardinal headings, nil on cardinal ones), the product of
the oscillating acceleration across the axis and the oscillating tilt of the pendulous
element (the mechanism of the textbooks' intercardinal rolling error; no printed formula
for this suspension, whose outer axis is the deck normal, was found to compare with, so
it is derived here and checked against the periodic motion).  It keeps only the
second order in the tilt: its relative error is :math:`O(A^2)` and
:math:`O(m l g/H\\nu)`.  Since :math:`P` depends on :math:`\\alpha`, the rolling also
changes the azimuth stiffness: on heading 45° with roll and pitch in phase the deck
tilts about the east axis, :math:`P = -\\langle\\rho^2\\rangle\\sin 2\\alpha`, which
pulls the axis towards north, so that a damping (latitude) error is mostly undone.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from gyrocompass.analysis.marine.rolling_measured import (
    MeasuredRollingError as MeasuredRollingError,
)
from gyrocompass.analysis.marine.rolling_measured import (
    measured_rolling_error as measured_rolling_error,
)
from gyrocompass.analysis.marine.rolling_motion import SAMPLES as SAMPLES
from gyrocompass.analysis.marine.rolling_motion import (
    PeriodicMotionError as PeriodicMotionError,
)
from gyrocompass.analysis.marine.rolling_motion import RollingMotion as RollingMotion
from gyrocompass.analysis.marine.rolling_motion import continued_periodic_motion
from gyrocompass.analysis.marine.rolling_motion import periodic_motion as periodic_motion
from gyrocompass.analysis.marine.rolling_motion import rolling_scenario as rolling_scenario
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.model import InputError, Scenario


@dataclass(frozen=True, eq=False)
class RollingError:
    """The steady azimuth deviation of the compass on a rolling deck, at one course.

    Attributes
    ----------
    course, latitude
        rad.
    motion
        The roll and pitch.
    settle_point
        :math:`\\alpha^*`, the static settle point (level deck), rad.
    mean
        The mean azimuth over a roll period of the periodic motion, rad.
    error
        ``mean - settle_point``: the rolling error, rad (positive west).
    classical_error
        The classical second-order formula's (module notes), rad; NaN where it has no root
        near the settle point.
    swing
        Half the peak-to-peak azimuth over the roll period, rad.
    mean_tilt, tilt_swing
        The same for the elevation :math:`\\beta` (in deck axes), rad.
    iterations
        Newton iterations of the harmonic balance.
    states
        The periodic motion, ``(4, N)``: :math:`\\alpha, \\beta, \\dot\\alpha,
        \\dot\\beta` at :math:`t_j = jT/N` (``(5, N)`` with a liquid ballistic, its
        imbalance :math:`x` last).
    """

    course: float
    latitude: float
    motion: RollingMotion
    settle_point: float
    mean: float
    error: float
    classical_error: float
    swing: float
    mean_tilt: float
    tilt_swing: float
    iterations: int
    states: NDArray[np.float64]

    def to_dict(self) -> dict[str, Any]:
        return {
            "course_deg": math.degrees(self.course),
            "latitude_deg": math.degrees(self.latitude),
            **self.motion.to_dict(),
            "settle_point_deg": math.degrees(self.settle_point),
            "mean_deg": math.degrees(self.mean),
            "error_deg": math.degrees(self.error),
            "classical_error_deg": math.degrees(self.classical_error),
            "swing_deg": math.degrees(self.swing),
            "mean_tilt_deg": math.degrees(self.mean_tilt),
            "tilt_swing_deg": math.degrees(self.tilt_swing),
        }


def classical_rolling_error(scenario: Scenario, motion: RollingMotion, course: float) -> float:
    """The classical second-order rolling error (module notes), rad; NaN where the formula
    has no root within 90 deg of the settle point."""
    quiet = replace(
        scenario,
        base=replace(
            scenario.base,
            course=course,
            legs=(),
            harmonics=(),
            oscillations=(),
            lever_arm=(0.0, 0.0, 0.0),
            follow_latitude=False,
        ),
    )
    eq = equilibrium(quiet)
    inst = quiet.instrument
    h_w = inst.angular_momentum * math.hypot(eq.rates[0], eq.rates[1])
    nu = motion.angular_frequency
    torque = inst.pendulosity * (quiet.earth.gravity + 2.0 * motion.height * nu * nu)
    rr, pp = 0.5 * motion.roll**2, 0.5 * motion.pitch**2
    rp = 0.5 * motion.roll * motion.pitch * math.cos(motion.pitch_phase)

    def balance(a: float) -> float:
        k = course + a
        mean = 0.5 * math.sin(2.0 * k) * (rr - pp) + math.cos(2.0 * k) * rp
        return h_w * (math.sin(a) - math.sin(eq.alpha)) - torque * mean

    # The root nearest the settle point: scan outwards each way for a change of sign.
    offsets = np.concatenate([[0.0], np.geomspace(1e-9, 0.5 * math.pi, 400)])
    best = math.nan
    for direction in (1.0, -1.0):
        points = eq.alpha + direction * offsets
        values = [balance(float(a)) for a in points]
        for i in range(len(points) - 1):
            if values[i] * values[i + 1] > 0.0:
                continue
            lo, hi = sorted((float(points[i]), float(points[i + 1])))
            root = lo if values[i] == 0.0 else brentq(balance, lo, hi, xtol=1e-15, rtol=1e-14)
            if math.isnan(best) or abs(root - eq.alpha) < abs(best - eq.alpha):
                best = float(root)
            break
    return best - eq.alpha


def _swing(samples: NDArray[np.float64], fine: int = 1024) -> float:
    """Half the peak-to-peak of the trigonometric interpolant of periodic ``samples``
    (evaluated at ``fine`` points: the samples alone miss the peaks)."""
    n = len(samples)
    spectrum = np.fft.rfft(samples)
    if n % 2 == 0:
        spectrum[-1] *= 0.5  # the Nyquist term splits between +-n/2
    curve = np.fft.irfft(spectrum, fine) * (fine / n)
    return 0.5 * float(np.ptp(curve))


def rolling_error(
    scenario: Scenario,
    motion: RollingMotion,
    course: float,
    *,
    samples: int = SAMPLES,
    start: NDArray[np.float64] | None = None,
) -> RollingError:
    """The rolling error of ``scenario``'s instrument on ``course`` (rad) at its latitude
    and speed, the deck rolling and pitching as ``motion`` says.

    Returns
    -------
    RollingError
        The periodic motion's mean azimuth against the static settle point, beside the
        classical formula (module notes).

    Raises
    ------
    InputError
        Bad motion, or no settle point (e.g. a laboratory base).
    PeriodicMotionError
        No periodic motion was found.
    """
    rolling = rolling_scenario(scenario, motion, course)
    y, iterations = continued_periodic_motion(rolling, motion, samples, start)
    settle = rolling.initial.alpha
    return RollingError(
        course=course,
        latitude=scenario.base.latitude,
        motion=motion,
        settle_point=settle,
        mean=float(np.mean(y[0])),
        error=float(np.mean(y[0])) - settle,
        classical_error=classical_rolling_error(scenario, motion, course),
        swing=_swing(y[0]),
        mean_tilt=float(np.mean(y[1])),
        tilt_swing=_swing(y[1]),
        iterations=iterations,
        states=y,
    )


@dataclass(frozen=True, eq=False)
class RollingErrorTable:
    """The rolling error over periods × courses.

    Attributes
    ----------
    periods, courses
        s, rad.
    errors
        :class:`RollingError` shaped ``(periods, courses)`` as nested tuples.
    """

    periods: tuple[float, ...]
    courses: tuple[float, ...]
    errors: tuple[tuple[RollingError, ...], ...]

    def array(self, field: str) -> NDArray[np.float64]:
        """One attribute of every point, ``(periods, courses)``."""
        return np.array([[getattr(e, field) for e in row] for row in self.errors])

    def rows(self) -> list[dict[str, Any]]:
        return [e.to_dict() for row in self.errors for e in row]

    def to_dict(self) -> dict[str, Any]:
        return {"rows": self.rows()}


def rolling_error_table(
    scenario: Scenario,
    periods: Sequence[float],
    courses: Sequence[float],
    *,
    roll: float,
    pitch: float = 0.0,
    pitch_phase: float = 0.0,
    height: float | None = None,
    acceleration: float | None = None,
    samples: int = SAMPLES,
) -> RollingErrorTable:
    """:func:`rolling_error` at each period (s) and course (rad), the compass at
    ``height`` (m) or, with ``acceleration`` (m/s²), at the height that gives that
    largest horizontal acceleration at each period; by default at the scenario's
    ``lever_arm`` height.  At each course the periodic motion of one period starts the
    Newton iteration of the next, so that a fine scan of periods costs a few iterations a
    point."""
    if not periods or not courses:
        raise InputError("rolling_error_table needs at least one period and one course")
    if height is not None and acceleration is not None:
        raise InputError("give the compass's height or its horizontal acceleration, not both")
    motions = []
    for period in periods:
        if acceleration is not None:
            motions.append(
                RollingMotion.with_acceleration(period, roll, pitch, pitch_phase, acceleration)
            )
        else:
            h = scenario.base.lever_arm[2] if height is None else height
            motions.append(RollingMotion(period, roll, pitch, pitch_phase, h))
    columns = []
    for course in courses:
        column: list[RollingError] = []
        for motion in motions:
            start = column[-1].states if column else None
            try:
                e = rolling_error(scenario, motion, course, samples=samples, start=start)
            except PeriodicMotionError:
                if start is None:
                    raise
                e = rolling_error(scenario, motion, course, samples=samples)
            column.append(e)
        columns.append(column)
    out = [tuple(columns[k][i] for k in range(len(courses))) for i in range(len(motions))]
    return RollingErrorTable(tuple(periods), tuple(courses), tuple(out))
