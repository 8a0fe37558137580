"""What the exact and the averaged runs share: the settings a run takes, the samples it
keeps, the message of a run that stopped and the :class:`Trajectory` of its samples."""

from __future__ import annotations

import math
import signal
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.model import Scenario, SimulationSettings
from gyrocompass.solvers.trajectory import SampleStats, Status, Trajectory


def run_settings(
    scenario: Scenario,
    *,
    duration: float | None,
    output_step: float | None,
    solver: str | None,
    tolerance: float | None,
) -> SimulationSettings:
    """The scenario's settings with the given overrides (None: the scenario's own),
    validated, and the voyage checked over their duration, before any work."""
    base = scenario.simulation
    settings = SimulationSettings(
        duration=base.duration if duration is None else duration,
        output_step=base.output_step if output_step is None else output_step,
        solver=base.solver if solver is None else solver,
        tolerance=base.tolerance if tolerance is None else tolerance,
    )
    scenario.base.check_track(settings.duration, scenario.earth.radius)
    return settings


def keep_stride(n_samples: int, keep: int | None) -> int:
    """The stride of the samples a trajectory keeps so that about ``keep`` of
    ``n_samples`` remain (1, all of them, without ``keep``)."""
    return 1 if keep is None else max(1, math.ceil(n_samples / max(keep, 1)))


@dataclass(frozen=True)
class RunEnd:
    """How an integration ended.

    Attributes
    ----------
    status, message
        As :class:`Trajectory`'s, before :func:`stopped_message` adds where it stopped.
    wall_time
        Seconds of the integration.
    chunk_lost
        Whether a ``KeyboardInterrupt`` raised inside a chunk of samples lost them.
    """

    status: Status
    message: str
    wall_time: float
    chunk_lost: bool = False


def interrupted_message(signum: int | None) -> str:
    """What interrupted a run: the stop signal ``signum``, or the user (a
    ``KeyboardInterrupt``, ``stop`` or a callback)."""
    by = signal.Signals(signum).name if signum else "the user"
    return f"interrupted by {by}"


def stopped_message(status: Status, message: str, t_reached: float, t_end: float) -> str:
    """``message``, and where the run stopped unless it completed."""
    if status == "completed":
        return message
    return f"{message}; stopped at t = {t_reached:.9g} s of {t_end:g} s"


def trajectory(
    t: NDArray[np.float64], data: NDArray[np.float64], stats: SampleStats | None, **fields: Any
) -> Trajectory:
    """A :class:`Trajectory` of the samples ``data`` (``(n, 7)``, the output columns, or
    ``(n, 8)`` with a liquid ballistic's imbalance last) at times ``t``; ``fields`` are
    its other attributes."""
    cols = [np.ascontiguousarray(data[:, i]) for i in range(data.shape[1])]
    return Trajectory(
        t=np.asarray(t, dtype=np.float64),
        alpha=cols[0],
        beta=cols[1],
        alpha_rate=cols[2],
        beta_rate=cols[3],
        latitude=cols[4],
        speed=cols[5],
        course=cols[6],
        stats=stats,
        liquid=cols[7] if len(cols) > 7 else None,
        **fields,
    )
