"""Where a damped gyrocompass settles, how fast, and the settling of a sampled run.

The settle point is the exact equilibrium of the full equations with the instrument's
damping (:func:`gyrocompass.analysis.steady.equilibrium`), the decay rate that of the slow pair
of eigenvalues (:func:`gyrocompass.analysis.steady.modes`); both are compared here with the
classical formulas of gyrocompass theory.  :func:`settling_time` applies the ISO 22090-1
definition of "settled" to a sampled heading record, and :func:`simulated_settling` to
the heading record of a scenario's own run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.analysis.steady.modes import Modes, modes
from gyrocompass.model import Earth, InputError, Scenario
from gyrocompass.solvers import Trajectory, simulate

# ISO 22090-1, 3.10: three readings at 30-min intervals within a band of 0.7 deg.
SETTLE_BAND = math.radians(0.7)
SETTLE_INTERVAL = 1800.0
SETTLE_READINGS = 3
# Sampling of the heading record: a divisor of the 20- and 30-min reading intervals.
READING_STEP = 60.0


def classical_latitude_error(scenario: Scenario) -> float:
    """The damping (latitude) error of damping in tilt and of a liquid ballistic's
    offset, rad.

    Notes
    -----
    With the torque :math:`Q_\\alpha = -c_t\\sin\\beta` about the vertical, the settled
    axis must carry the tilt :math:`\\beta^* \\approx H\\omega_{0z}/(m l g)` that makes
    it follow the meridian's turn about the vertical, and the damping torque
    :math:`-c_t\\beta^*` then makes it precess in tilt unless the axis leaves the meridian
    by the angle at which the Earth's horizontal rate cancels that precession,
    :math:`H\\omega_h\\alpha^* = -c_t\\beta^*`:

    .. math::

        \\alpha^*_d = -\\frac{c_t}{m l g}\\,\\tan\\varphi

    (:math:`\\omega_{0z}/\\omega_h = \\tan\\varphi` on a base at rest).  The exact
    linear balance has :math:`m l g + H\\omega_h` in the denominator.

    A liquid ballistic (:class:`~gyrocompass.model.Damping`) settles with the tilt, so
    its link's offset is damping in tilt with :math:`c_t = \\varepsilon k_b`, and its
    liquid a negative pendulosity: the control torque per radian of tilt is
    :math:`m l g - k_b` and

    .. math::

        \\alpha^*_d = -\\frac{c_t + \\varepsilon k_b}{m l g - k_b}\\,\\tan\\varphi

    (for Sperry's non-pendulous compass, :math:`m l = 0`, this is
    :math:`\\varepsilon\\tan\\varphi`: the error is set by the pin's offset alone).
    """
    inst = scenario.instrument
    dmp = inst.damping
    control = inst.pendulosity * scenario.earth.gravity - dmp.ballistic
    if control == 0.0:
        raise InputError(
            "the latitude error of damping in tilt needs a control torque (pendulum.offset "
            "> 0, or a ballistic with m l g != k_b); got m l g - k_b = 0"
        )
    damping = dmp.tilt + dmp.ballistic_offset * dmp.ballistic
    return -damping / control * math.tan(scenario.base.latitude)


@dataclass(frozen=True)
class SettlePoint:
    """Where and how the instrument settles, exact beside classical.

    Attributes
    ----------
    alpha, beta
        The settle point :math:`(\\alpha^*, \\beta^*)`, rad: the exact equilibrium.
    speed_error
        :math:`\\delta`, the classical speed error, rad.
    latitude_error
        :math:`\\alpha^* - \\delta`, rad: what damping (and the acceleration terms) add
        to the speed error.
    classical_latitude_error
        :func:`classical_latitude_error`, rad.
    decay_rate
        :math:`-\\operatorname{Re}\\lambda` of the slow pair, 1/s (0 undamped; negative:
        unstable).
    damped_period
        :math:`2\\pi/\\operatorname{Im}\\lambda` of the slow pair, s (inf if aperiodic).
    damping_ratio
        :math:`\\zeta = -\\operatorname{Re}\\lambda/|\\lambda|` of the slow pair.
    swing_ratio
        Amplitude ratio of successive swings to opposite sides,
        :math:`e^{-\\pi\\zeta/\\sqrt{1-\\zeta^2}}` (the "damping factor" of gyrocompass
        manuals; 1 undamped).
    modes
        The full eigen-analysis.
    """

    alpha: float
    beta: float
    speed_error: float
    latitude_error: float
    classical_latitude_error: float
    decay_rate: float
    damped_period: float
    damping_ratio: float
    swing_ratio: float
    modes: Modes

    def predicted_settle_time(self, deviation: float, band: float = SETTLE_BAND / 2) -> float:
        """Time for the slow mode's envelope to shrink from ``deviation`` to ``band``
        (rad), :math:`\\ln(|\\Delta\\alpha_0|/b)/\\sigma`, s; 0 if already within, inf
        when undamped."""
        if abs(deviation) <= band:
            return 0.0
        if self.decay_rate <= 0.0:
            return math.inf
        return math.log(abs(deviation) / band) / self.decay_rate

    def to_dict(self) -> dict[str, Any]:
        period = self.damped_period if math.isfinite(self.damped_period) else None
        return {
            "alpha_deg": math.degrees(self.alpha),
            "beta_deg": math.degrees(self.beta),
            "speed_error_deg": math.degrees(self.speed_error),
            "latitude_error_deg": math.degrees(self.latitude_error),
            "classical_latitude_error_deg": math.degrees(self.classical_latitude_error),
            "decay_rate_1_s": self.decay_rate,
            "damped_period_min": None if period is None else period / 60.0,
            "damping_ratio": self.damping_ratio,
            "swing_ratio": self.swing_ratio,
        }


def settle_point(scenario: Scenario) -> SettlePoint:
    """The settle point and the decay of the slow mode of ``scenario``'s instrument.

    Raises
    ------
    InputError
        As :func:`~gyrocompass.analysis.steady.equilibrium`.
    """
    mo = modes(scenario)
    eq = mo.equilibrium
    lam = mo.eigenvalues[2]
    # Real parts below the eigen-solver's rounding (as in modes) are no decay at all.
    noise = 64.0 * np.finfo(float).eps * float(np.linalg.norm(mo.state_matrix, 2))
    if abs(lam.real) <= noise:
        lam = complex(0.0, lam.imag)
    zeta = -lam.real / abs(lam) if abs(lam) > 0.0 else 0.0
    if 0.0 <= zeta < 1.0:
        swing = math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta * zeta))
    else:
        swing = 0.0 if zeta >= 1.0 else math.inf
    return SettlePoint(
        alpha=eq.alpha,
        beta=eq.beta,
        speed_error=eq.classical_speed_error,
        latitude_error=eq.difference,
        classical_latitude_error=classical_latitude_error(scenario),
        decay_rate=-lam.real,
        damped_period=mo.slow_period,
        damping_ratio=zeta,
        swing_ratio=swing,
        modes=mo,
    )


@dataclass(frozen=True)
class Settling:
    """When a heading record first meets the "settled" definition.

    Attributes
    ----------
    settled
        True if three readings ``interval`` apart fell within ``band``.
    time
        The time of the third of those readings, s (ISO 22090-1's settling time: from
        switch-on to the third reading of the settle); inf if never.
    readings
        The three readings, rad (empty if never settled).
    band, interval
        The definition applied, rad and s.
    """

    settled: bool
    time: float
    readings: tuple[float, ...]
    band: float
    interval: float


def settling_time(
    t: ArrayLike,
    heading_error: ArrayLike,
    *,
    band: float = SETTLE_BAND,
    interval: float = SETTLE_INTERVAL,
    whole_record: bool = False,
) -> Settling:
    """Apply the definition of "settled" (ISO 22090-1, 3.10) to a sampled record.

    Parameters
    ----------
    t, heading_error
        Sample times (s, uniform) and the heading error (rad) at them.
    band, interval
        Width of the band and spacing of the three readings.
    whole_record
        Also require every sample from the first reading to the third within the band.
        The three readings alone are the standard's text; a swing whose period is near
        the reading interval (the 84-min compass read every 30 min) can put three of
        them in the band while it swings by several degrees, so the certification's
        run-ups judge the whole record (the project's reading of "settled").

    Returns
    -------
    Settling
        The earliest sample time :math:`t_3` with the readings at :math:`t_3 - 2T`,
        :math:`t_3 - T` and :math:`t_3` within the band ("any three readings": readings
        may start at any sample, not only on a grid from switch-on).

    Raises
    ------
    InputError
        If the samples are not uniform or the interval is not a whole number of steps.
    """
    tt = np.asarray(t, dtype=float)
    xx = np.asarray(heading_error, dtype=float)
    if tt.ndim != 1 or tt.shape != xx.shape or len(tt) < 2:
        raise InputError(f"settling_time needs two 1-D arrays of equal length; got {tt.shape}")
    step = float(tt[1] - tt[0])
    lag = round(interval / step)
    if lag < 1 or abs(lag * step - interval) > 1e-6 * interval:
        raise InputError(
            f"settling_time needs the reading interval {interval:g} s to be a whole number "
            f"of sample steps; got step {step:g} s"
        )
    n = len(xx) - 2 * lag
    if n <= 0:
        return Settling(False, math.inf, (), band, interval)
    a, b, c = xx[:n], xx[lag : lag + n], xx[2 * lag :]
    if whole_record:
        windows = np.lib.stride_tricks.sliding_window_view(xx, 2 * lag + 1)
        spread = windows.max(axis=1) - windows.min(axis=1)
    else:
        spread = np.maximum(np.maximum(a, b), c) - np.minimum(np.minimum(a, b), c)
    ok = np.flatnonzero(spread <= band)
    if len(ok) == 0:
        return Settling(False, math.inf, (), band, interval)
    i = int(ok[0])
    return Settling(
        True, float(tt[i + 2 * lag]), (float(a[i]), float(b[i]), float(c[i])), band, interval
    )


#: The speed correctors a heading record can be read with (:func:`speed_correction`).
CORRECTORS = ("exact", "manufacturer", "manufacturer-course", "none")
Corrector = Literal["exact", "manufacturer", "manufacturer-course", "none"]

#: What each corrector computes, as the reports and ``errors`` state it.
CORRECTOR_FORMULAS = {
    "exact": "tan d = v cos K/(R W cos phi + v sin K), K the ship's course "
    "(the exact equilibrium of an undamped compass)",
    "manufacturer": "sin d = v cos Kc/(R W cos phi), Kc the compass heading "
    "(the form of manufacturers' speed-error tables, read at the heading shown)",
    "manufacturer-course": "sin d = v cos K/(R W cos phi), K the ship's course "
    "(the manufacturers' form read at the true course)",
    "none": "no speed correction",
}


def check_corrector(corrector: str, option: str = "--corrector") -> Corrector:
    """``corrector`` if it is one of :data:`CORRECTORS`; else an :class:`InputError`
    naming ``option``."""
    if corrector not in CORRECTORS:
        raise InputError(f"{option} must be one of {', '.join(CORRECTORS)}; got {corrector!r}")
    return cast(Corrector, corrector)


def speed_correction(
    speed: ArrayLike,
    course: ArrayLike,
    latitude: ArrayLike,
    earth: Earth,
    corrector: Corrector = "exact",
    alpha: ArrayLike = 0.0,
) -> NDArray[np.float64]:
    """The speed error :math:`\\delta` a corrector subtracts from the compass, rad.

    Parameters
    ----------
    speed, course, latitude
        The ship's speed (m/s), true course and latitude (rad).
    earth
        Its rate :math:`\\Omega` and radius :math:`R`.
    corrector
        ``"exact"``: :math:`\\tan\\delta = v\\cos K/(R\\Omega\\cos\\varphi + v\\sin K)`;
        ``"manufacturer"``: :math:`\\sin\\delta = v\\cos K_c/(R\\Omega\\cos\\varphi)` at
        the compass heading :math:`K_c = K + \\alpha`; ``"manufacturer-course"``: the same
        sine at the true course :math:`K`; ``"none"``: 0.
    alpha
        The compass's azimuth (rad, + west), from which ``"manufacturer"`` reads the
        compass heading.

    Notes
    -----
    :math:`R\\Omega\\cos\\varphi\\sin\\delta = v\\cos(K + \\delta)` is the tangent form
    rearranged, so the sine read at the heading of a compass sitting at
    :math:`\\alpha = \\delta` is the exact correction: manufacturers' tables are indexed
    by the compass heading for that reason.  Read at the true course instead, the sine
    differs from the tangent by up to 3.25 deg at 81 deg, course 30 deg, 50 kn.  Where
    :math:`|v\\cos K| > R\\Omega\\cos\\varphi` the sine has no solution and the
    correction is held at 90 deg.
    """
    v, k, phi = (np.asarray(x, dtype=float) for x in (speed, course, latitude))
    r, omega = earth.radius, earth.rate
    if corrector == "exact":
        delta = np.arctan2(v * np.cos(k) / r, omega * np.cos(phi) + v * np.sin(k) / r)
    elif corrector in ("manufacturer", "manufacturer-course"):
        heading = k + np.asarray(alpha, dtype=float) if corrector == "manufacturer" else k
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = v * np.cos(heading) / (r * omega * np.cos(phi))
        delta = np.arcsin(np.clip(np.nan_to_num(ratio, nan=0.0), -1.0, 1.0))
    else:
        delta = np.zeros(np.broadcast(v, k, phi).shape)
    return np.asarray(delta, dtype=np.float64)


def heading_corrections(
    scenario: Scenario, trajectory: Trajectory, corrector: Corrector = "exact"
) -> NDArray[np.float64]:
    """:math:`\\delta(t)` + classical latitude error along ``trajectory``, rad: what a
    navigator (or the compass's correctors) subtracts from :math:`\\alpha` to read the
    heading error (:func:`speed_correction` by ``corrector``,
    :func:`classical_latitude_error` for damping in tilt)."""
    phi = trajectory.latitude
    delta = speed_correction(
        trajectory.speed, trajectory.course, phi, scenario.earth, corrector, trajectory.alpha
    )
    # classical_latitude_error's coefficient (a ballistic's offset and liquid included).
    dmp = scenario.instrument.damping
    control = scenario.instrument.pendulosity * scenario.earth.gravity - dmp.ballistic
    damping = dmp.tilt + dmp.ballistic_offset * dmp.ballistic
    latitude = -damping / control * np.tan(phi) if control > 0.0 else np.zeros_like(phi)
    return np.asarray(delta + latitude, dtype=np.float64)


@dataclass(frozen=True, eq=False)
class SettlingRun:
    """The settling of a scenario's own run.

    Attributes
    ----------
    settling
        :func:`settling_time` applied to the run's heading error.
    trajectory
        The run, sampled every :data:`READING_STEP` (its ``model`` says which model ran,
        its ``status`` whether it completed).
    heading_error
        :math:`\\alpha` less :func:`heading_corrections` at the samples, rad.
    """

    settling: Settling
    trajectory: Trajectory
    heading_error: NDArray[np.float64]


def simulated_settling(scenario: Scenario, *, model: str = "auto") -> SettlingRun:
    """When the scenario's own run settles (ISO 22090-1, 3.10).

    The scenario is integrated from its initial state over ``simulation.duration`` with
    readings every :data:`READING_STEP` (its output step is not used), and
    :func:`settling_time` is applied to the heading error: :math:`\\alpha` less the
    classical speed and latitude corrections (:func:`heading_corrections`), which
    follow the voyage.

    Parameters
    ----------
    scenario
        Any scenario; only a damped instrument settles from a heading error of more than
        the band.
    model
        ``"auto"`` (default: the nutation-averaged model where its rule holds, as the
        certification suite runs), ``"exact"`` or ``"averaged"`` (see
        :func:`~gyrocompass.simulate`).

    Raises
    ------
    InputError
        Before any work, if the duration is shorter than two reading intervals (1 h).
    """
    duration = scenario.simulation.duration
    if duration < (SETTLE_READINGS - 1) * SETTLE_INTERVAL:
        raise InputError(
            "settling needs simulation.duration of at least "
            f"{(SETTLE_READINGS - 1) * SETTLE_INTERVAL / 3600.0:g} h ({SETTLE_READINGS} "
            f"readings {SETTLE_INTERVAL / 60.0:g} min apart); got {duration:g} s"
        )
    run = simulate(scenario, output_step=READING_STEP, model=model)
    error = np.asarray(run.alpha - heading_corrections(scenario, run), dtype=np.float64)
    if len(run.t) < 2:  # a run that failed at once: nothing to read
        return SettlingRun(Settling(False, math.inf, (), SETTLE_BAND, SETTLE_INTERVAL), run, error)
    return SettlingRun(settling_time(run.t, error), run, error)
