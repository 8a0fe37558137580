"""The periodic motion of the gyrocompass on a rolling and pitching deck, by harmonic
balance: the deck motion, the scenario it makes and the steady periodic response that
:mod:`gyrocompass.analysis.marine.rolling` reads the rolling error from.

**The periodic motion** (:func:`~gyrocompass.analysis.marine.rolling.rolling_error`,
``mean``): the steady response of the full equations of motion is periodic with the
roll, :math:`y(t + T) = y(t)`.  It is found by harmonic balance (spectral collocation):
:math:`y` sampled at :math:`N` equally spaced times of one period, :math:`\\dot y` by
the exact derivative of its trigonometric interpolant, and Newton's method on
:math:`D_N y - f(t_j, y_j) = 0` with :math:`f` the first-order system every integrator runs
(:meth:`gyrocompass.equations.System.rhs`, damping and friction included).  The nutation
(:math:`\\omega_n \\gg N\\nu/2`) is not resolved, nor need it be: the forced response
holds only harmonics of :math:`\\nu`, and each is solved through the whole linear
operator, the gyroscopic terms included.  Its mean over the period is the mean reading
of a settled compass (if the periodic motion attracts, which the measurement checks).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import LinAlgWarning, lu_factor, lu_solve

from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.equations import System
from gyrocompass.model import ComputationError, InitialState, InputError, Oscillation, Scenario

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


def continued_periodic_motion(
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
