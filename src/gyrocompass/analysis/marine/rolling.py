"""The intercardinal rolling error: the steady (rectified) azimuth deviation of the
pendulous gyrocompass on a rolling and pitching deck.

The deck rolls by :math:`\\rho = A_r\\sin(\\nu t + \\psi_r)` and pitches by
:math:`\\theta = A_p\\sin(\\nu t + \\psi_p)` (one period :math:`T = 2\\pi/\\nu`), the
compass at height :math:`h` above the roll centre (``BaseMotion.lever_arm``).  The spin
axis then swings at the roll period about a mean azimuth that differs from the static
settle point :math:`\\alpha^*`; that difference is the rolling error.  It is computed
here two ways, and :func:`measured_rolling_error` measures it on a simulation.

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
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import LinAlgWarning, lu_factor, lu_solve
from scipy.optimize import brentq

from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.equations import System
from gyrocompass.model import ComputationError, InitialState, InputError, Oscillation, Scenario
from gyrocompass.solvers import simulate

#: Samples per roll period of the harmonic balance: its harmonics fall as the tilt's
#: powers, and 32 samples give the mean within 1e-11 rad of 64 at the standards' 5 deg
#: roll and pitch (tests/analysis/marine/test_rolling.py).
SAMPLES = 32
_NEWTON_ITERATIONS = 40
_NEWTON_TOLERANCE = 1e-12


class PeriodicMotionError(ComputationError):
    """Newton's method found no periodic motion near its start (the scenario and the
    deck motion are valid; the search failed)."""


@dataclass(frozen=True)
class RollingMotion:
    """The deck's roll and pitch and the compass's place above the roll centre.

    Attributes
    ----------
    period
        :math:`T`, s (roll and pitch share it).
    roll, pitch
        Amplitudes :math:`A_r, A_p`, rad.
    pitch_phase
        :math:`\\psi_p - \\psi_r`, rad (0: in phase).
    height
        :math:`h`, the compass above the roll centre, m.
    """

    period: float
    roll: float
    pitch: float
    pitch_phase: float
    height: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.period) and self.period > 0.0):
            raise InputError(
                f"the rolling period must be a positive number of s; got {self.period!r}"
            )
        for name in ("roll", "pitch"):
            value = getattr(self, name)
            if not (math.isfinite(value) and abs(value) < math.pi / 2):
                raise InputError(
                    f"the {name} amplitude must satisfy |amplitude| < 90 deg; got {value!r} rad"
                )
        if self.roll == 0.0 and self.pitch == 0.0:
            raise InputError("rolling_error needs a roll or a pitch amplitude; got 0 and 0")
        for name in ("pitch_phase", "height"):
            if not math.isfinite(getattr(self, name)):
                raise InputError(f"the {name} must be finite; got {getattr(self, name)!r}")

    @property
    def angular_frequency(self) -> float:
        return 2.0 * math.pi / self.period

    @property
    def tilt_amplitude(self) -> float:
        """The largest tilt of the deck, :math:`\\max_t|\\boldsymbol\\phi|`, rad
        (small-angle: :math:`\\rho\\mathbf f + \\theta\\mathbf s`)."""
        c = math.cos(self.pitch_phase)
        a, b = self.roll**2, self.pitch**2
        return math.sqrt(0.5 * (a + b) + 0.5 * math.sqrt((a - b) ** 2 + 4.0 * a * b * c * c))

    @classmethod
    def with_acceleration(
        cls, period: float, roll: float, pitch: float, pitch_phase: float, acceleration: float
    ) -> RollingMotion:
        """The compass at the height that gives ``acceleration`` (m/s²) as its largest
        horizontal acceleration, :math:`h\\nu^2\\max|\\boldsymbol\\phi|` (as the
        standards state the rolling test)."""
        probe = cls(period, roll, pitch, pitch_phase, 0.0)
        if not (math.isfinite(acceleration) and acceleration >= 0.0):
            raise InputError(
                f"the horizontal acceleration must be a non-negative number of m/s^2; got "
                f"{acceleration!r}"
            )
        h = acceleration / (probe.tilt_amplitude * probe.angular_frequency**2)
        return cls(period, roll, pitch, pitch_phase, h)

    def oscillations(self) -> tuple[Oscillation, ...]:
        out = []
        if self.roll != 0.0:
            out.append(Oscillation("roll", self.roll, self.period))
        if self.pitch != 0.0:
            out.append(Oscillation("pitch", self.pitch, self.period, self.pitch_phase))
        return tuple(out)

    def to_dict(self) -> dict[str, float]:
        return {
            "period_s": self.period,
            "roll_deg": math.degrees(self.roll),
            "pitch_deg": math.degrees(self.pitch),
            "pitch_phase_deg": math.degrees(self.pitch_phase),
            "height_m": self.height,
            "max_horizontal_acceleration_m_s2": self.height
            * self.angular_frequency**2
            * self.tilt_amplitude,
        }


def rolling_scenario(scenario: Scenario, motion: RollingMotion, course: float) -> Scenario:
    """``scenario``'s instrument and Earth on a steady ship (its latitude and speed) on
    ``course``, rolling and pitching as ``motion`` says, the compass at ``motion.height``
    on the deck normal through the roll centre, started at the static settle point."""
    base = replace(
        scenario.base,
        course=course,
        legs=(),
        harmonics=(),
        follow_latitude=False,
        oscillations=motion.oscillations(),
        lever_arm=(0.0, 0.0, motion.height),
    )
    quiet = replace(scenario, base=replace(base, oscillations=(), lever_arm=(0.0, 0.0, 0.0)))
    eq = equilibrium(quiet)
    return replace(scenario, base=base, initial=InitialState(alpha=eq.alpha, beta=eq.beta))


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


def _spectral_derivative(n: int, period: float) -> NDArray[np.float64]:
    """The matrix that differentiates the trigonometric interpolant of ``n`` equally
    spaced samples of a ``period``-periodic function (the Nyquist mode dropped)."""
    k = np.fft.fftfreq(n, d=1.0 / n)
    if n % 2 == 0:
        k[n // 2] = 0.0
    nu = 2.0 * math.pi / period
    return np.real(np.fft.ifft(1j * nu * k[:, None] * np.fft.fft(np.eye(n), axis=0), axis=0))


def periodic_motion(
    scenario: Scenario,
    period: float,
    *,
    samples: int = SAMPLES,
    start: NDArray[np.float64] | None = None,
) -> tuple[NDArray[np.float64], int]:
    """The ``period``-periodic solution of ``scenario``'s equations (a steady ship whose
    deck oscillates with that period), by harmonic balance (module notes).

    Returns
    -------
    (y, iterations)
        ``y`` is ``(4, samples)``: :math:`\\alpha, \\beta, \\dot\\alpha, \\dot\\beta` at
        :math:`t_j = jT/N`, and a fifth row, the liquid's imbalance :math:`x`, for an
        instrument with a liquid ballistic.

    Raises
    ------
    InputError
        If the ship is not steady (legs, a followed latitude).
    PeriodicMotionError
        If Newton's method does not converge (no periodic motion near the start).
    """
    system = System.of(scenario)
    if not system.periodic:
        raise InputError("periodic_motion needs a steady ship (no legs, latitude not followed)")
    p = system.parameters(scenario)
    n = samples
    t = np.arange(n) * period / n
    d = _spectral_derivative(n, period)
    if start is None:
        y0 = np.array(system.initial_state(scenario), dtype=float)
        y = np.tile(y0[:, None], (1, n))
    else:
        y = np.array(start, dtype=float)

    def f(state: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.array(system.rhs(np, t, list(state), p), dtype=float)

    idx = np.arange(n)
    m = len(y)  # 4, or 5 with a liquid ballistic's imbalance
    for it in range(1, _NEWTON_ITERATIONS + 1):
        residual = (d @ y.T).T - f(y)
        jac = np.zeros((m, n, m, n))
        for i in range(m):
            jac[i, :, i, :] += d
        for j in range(m):
            # The Jacobian only steers Newton's steps; the residual is exact.
            step = np.zeros((m, 1))
            step[j] = 1e-7
            column = (f(y + step) - f(y - step)) / 2e-7
            for i in range(m):
                jac[i, idx, j, idx] -= column[i]
        with warnings.catch_warnings():
            warnings.simplefilter("error", LinAlgWarning)
            try:
                lu = lu_factor(jac.reshape(m * n, m * n), check_finite=False)
            except LinAlgWarning:  # a singular step: no periodic motion from here
                break
        delta = lu_solve(lu, residual.reshape(-1), check_finite=False).reshape(m, n)
        y = y - delta
        if not np.all(np.isfinite(y)):
            break
        if float(np.max(np.abs(delta[:2]))) < _NEWTON_TOLERANCE:
            return y, it
    raise PeriodicMotionError(
        f"no periodic motion found at the {period:g}-s roll period (Newton's method did not "
        f"converge in {_NEWTON_ITERATIONS} iterations)"
    )


def _solve_periodic(
    scenario: Scenario, motion: RollingMotion, samples: int, start: NDArray[np.float64] | None
) -> tuple[NDArray[np.float64], int]:
    """:func:`periodic_motion`, continued in the amplitude from the level deck when a
    direct start does not converge."""
    try:
        return periodic_motion(scenario, motion.period, samples=samples, start=start)
    except PeriodicMotionError:
        pass
    y: NDArray[np.float64] | None = None
    total = 0
    for fraction in (0.25, 0.5, 0.75, 1.0):
        part = replace(motion, roll=motion.roll * fraction, pitch=motion.pitch * fraction)
        step = replace(scenario, base=replace(scenario.base, oscillations=part.oscillations()))
        y, it = periodic_motion(step, motion.period, samples=samples, start=y)
        total += it
    assert y is not None
    return y, total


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
    y, iterations = _solve_periodic(rolling, motion, samples, start)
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


@dataclass(frozen=True)
class MeasuredRollingError:
    """The rolling error measured on a simulation.

    Attributes
    ----------
    course, motion
        As in :class:`RollingError`.
    settle_point
        :math:`\\alpha^*` (the run starts there, the compass settled on a level deck).
    mean, error
        The mean azimuth over the last ``window`` (whole roll periods) and
        ``mean - settle_point``, rad.
    swing
        Half the peak-to-peak azimuth over the window, rad.
    duration, window
        s.
    model
        The model that ran (``"exact"`` or ``"averaged"``) and why.
    """

    course: float
    motion: RollingMotion
    settle_point: float
    mean: float
    error: float
    swing: float
    duration: float
    window: float
    model: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "course_deg": math.degrees(self.course),
            **self.motion.to_dict(),
            "settle_point_deg": math.degrees(self.settle_point),
            "mean_deg": math.degrees(self.mean),
            "error_deg": math.degrees(self.error),
            "swing_deg": math.degrees(self.swing),
            "duration_s": self.duration,
            "window_s": self.window,
            "model": self.model,
        }


def measured_rolling_error(
    scenario: Scenario,
    motion: RollingMotion,
    course: float,
    *,
    duration: float = 8.0 * 3600.0,
    window: float = 3600.0,
    model: str = "auto",
    samples_per_period: int = 16,
) -> MeasuredRollingError:
    """Simulate the compass settled at :math:`\\alpha^*` on a level deck that starts to
    roll and pitch as ``motion`` says, and take the mean azimuth over the last
    ``window`` s (rounded down to whole roll periods) of ``duration`` s.

    The transient is the north-seeking swing the rolling starts; a damped instrument
    must have settled by ``duration - window`` (its decay time :math:`2H/c_t` for
    damping in tilt), an undamped one keeps swinging and its mean is taken over the
    window as it is.  ``model`` is :func:`~gyrocompass.solvers.simulate`'s.

    Raises
    ------
    InputError
        A window shorter than one roll period or longer than the run.
    ComputationError
        A run that did not complete.
    """
    period = motion.period
    periods = math.floor(window / period + 1e-9)
    if periods < 1 or not (window <= duration):
        raise InputError(
            f"the window must hold a whole roll period ({period:g} s) and fit in the run "
            f"({duration:g} s); got {window!r} s"
        )
    rolling = rolling_scenario(scenario, motion, course)
    n = periods * samples_per_period
    start = duration - periods * period
    times = start + np.arange(n) * (period / samples_per_period)
    run = simulate(rolling, duration=duration, output_step=period, times=times, model=model)
    if not run.completed:
        raise ComputationError(f"the rolling simulation did not complete: {run.message}")
    alpha = np.asarray(run.alpha[: len(times)])
    settle = rolling.initial.alpha
    return MeasuredRollingError(
        course=course,
        motion=motion,
        settle_point=settle,
        mean=float(np.mean(alpha)),
        error=float(np.mean(alpha)) - settle,
        swing=0.5 * float(np.ptp(alpha)),
        duration=duration,
        window=periods * period,
        model=f"{run.model} ({run.model_reason})",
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
