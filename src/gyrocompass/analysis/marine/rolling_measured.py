"""The rolling error measured on a simulation: the exact solution on the rolling deck,
settled, and its mean azimuth over whole roll periods against the static settle point
(:mod:`gyrocompass.analysis.marine.rolling` predicts it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from gyrocompass.analysis.marine.rolling_motion import RollingMotion, rolling_scenario
from gyrocompass.model import ComputationError, InputError, Scenario
from gyrocompass.solvers import simulate


@dataclass(frozen=True)
class MeasuredRollingError:
    """The rolling error measured on a simulation.

    Attributes
    ----------
    course, motion
        As in :class:`~gyrocompass.analysis.marine.rolling.RollingError`.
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
