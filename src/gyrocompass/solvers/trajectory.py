"""The result of a simulation."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from gyrocompass.model import Scenario

Status = Literal["completed", "interrupted", "failed"]


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Sampled solution of the full nonlinear equations.

    Attributes
    ----------
    t
        Sample times, s.
    alpha, beta
        Azimuth of the spin axis from the meridian (positive west) and its elevation, rad.
    alpha_rate, beta_rate
        Their rates, rad/s.
    latitude, speed, course
        The ship's state along the voyage, rad, m/s, rad.
    scenario
        The inputs.
    solver, tolerance
        Solver name and the relative tolerance asked for.
    steps
        Number of integrator steps taken.
    wall_time
        Wall-clock time of the integration, s (compilation excluded; see ``setup_time``).
    setup_time
        Wall-clock time to build or fetch the integrator, s.
    status, message
        ``"completed"``; or ``"interrupted"`` / ``"failed"`` with the samples computed up to
        ``t_reached`` kept and ``message`` saying why it stopped.
    t_reached
        The last time the integrator reached, s.
    model, model_reason
        ``"exact"`` (the full equations) or ``"averaged"`` (the nutation-averaged model
        of :mod:`gyrocompass.solvers.averaged`: the guiding centre, no nutation), and
        why that model was used.
    """

    t: NDArray[np.float64]
    alpha: NDArray[np.float64]
    beta: NDArray[np.float64]
    alpha_rate: NDArray[np.float64]
    beta_rate: NDArray[np.float64]
    latitude: NDArray[np.float64]
    speed: NDArray[np.float64]
    course: NDArray[np.float64]
    scenario: Scenario
    solver: str
    tolerance: float
    steps: int
    wall_time: float
    setup_time: float
    status: Status
    message: str
    t_reached: float
    model: Literal["exact", "averaged"] = "exact"
    model_reason: str = "exact model as requested"

    @property
    def final_state(self) -> tuple[float, float, float, float]:
        """(α, β, α̇, β̇) at the last sample, rad and rad/s."""
        return (
            float(self.alpha[-1]),
            float(self.beta[-1]),
            float(self.alpha_rate[-1]),
            float(self.beta_rate[-1]),
        )

    @property
    def completed(self) -> bool:
        return self.status == "completed"

    def states(self) -> NDArray[np.float64]:
        """Samples as an ``(n, 4)`` array of (α, β, α̇, β̇)."""
        return np.column_stack([self.alpha, self.beta, self.alpha_rate, self.beta_rate])
