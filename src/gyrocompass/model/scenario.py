"""Initial state, simulation settings and the scenario that bundles a whole problem."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from gyrocompass.model._checks import InputError, finite, positive
from gyrocompass.model.base import BaseMotion
from gyrocompass.model.earth import Earth
from gyrocompass.model.rotor import Gyrocompass

SOLVERS = ("taylor", "dop853", "radau")
#: What a run may cost by default, checked before any work (``simulate``'s limits and
#: each sweep point's): output samples, estimated seconds of integration at the
#: reference speed per step, estimated seconds of compilation; and the estimated seconds
#: per simulated second above which the motion's rate, not the duration, is at fault.
MAX_SAMPLES = 10_000_000
MAX_RUN_TIME = 86_400.0
MAX_COMPILE = 300.0
SLOW_PER_SECOND = 1000.0
MAX_TILT = math.radians(80.0)


@dataclass(frozen=True)
class InitialState:
    """Initial conditions (paper eq. 7): angles in rad, rates in rad/s.

    ``alpha`` is the azimuth of the spin axis from north (positive towards west: a turn
    about the upward vertical), ``beta`` its elevation above the horizon.
    """

    alpha: float = 0.0
    beta: float = 0.0
    alpha_rate: float = 0.0
    beta_rate: float = 0.0

    def __post_init__(self) -> None:
        for name in ("alpha", "beta", "alpha_rate", "beta_rate"):
            object.__setattr__(self, name, finite(f"initial.{name}", getattr(self, name)))
        if abs(self.beta) >= MAX_TILT:
            raise InputError(
                "initial.beta must satisfy |beta| < 80 deg (the Cardan suspension locks at 90 deg, "
                f"where the azimuth equation's mass J_e cos^2(beta) vanishes); "
                f"got {math.degrees(self.beta):.6g} deg"
            )

    def as_tuple(self) -> tuple[float, float, float, float]:
        return (self.alpha, self.beta, self.alpha_rate, self.beta_rate)


@dataclass(frozen=True)
class SimulationSettings:
    """How to integrate: duration and output step in s, solver name, relative tolerance.

    ``output_step=None`` chooses a step that resolves the nutation for short runs and
    keeps long runs to at most 100 000 samples.
    """

    duration: float = 1.0
    output_step: float | None = None
    solver: str = "taylor"
    tolerance: float = 1e-14

    def __post_init__(self) -> None:
        object.__setattr__(self, "duration", positive("simulation.duration", self.duration, "s"))
        if self.output_step is not None:
            step = positive("simulation.output_step", self.output_step, "s")
            if step > self.duration:
                raise InputError(
                    "simulation.output_step must not exceed simulation.duration; "
                    f"got {step:g} s > {self.duration:g} s"
                )
            object.__setattr__(self, "output_step", step)
        if self.solver not in SOLVERS:
            raise InputError(
                f"simulation.solver must be one of {', '.join(SOLVERS)}; got {self.solver!r}"
            )
        tol = positive("simulation.tolerance", self.tolerance)
        if not 1e-16 <= tol <= 1e-3:
            raise InputError(f"simulation.tolerance must lie in [1e-16, 1e-3]; got {tol:g}")
        object.__setattr__(self, "tolerance", tol)

    def step(self) -> float:
        """The output step in force (see the class notes)."""
        if self.output_step is not None:
            return self.output_step
        return max(self.duration / 100_000.0, 1e-4) if self.duration > 10.0 else 1e-4


@dataclass(frozen=True)
class Scenario:
    """A whole problem: instrument, Earth, base motion, initial state and settings."""

    instrument: Gyrocompass
    base: BaseMotion
    earth: Earth = field(default_factory=lambda: Earth.preset("wgs84"))
    initial: InitialState = field(default_factory=InitialState)
    simulation: SimulationSettings = field(default_factory=SimulationSettings)
    name: str = "scenario"

    def __post_init__(self) -> None:
        surface = abs(self.earth.rate) * self.earth.radius * math.cos(self.base.latitude)
        if surface > 0.0:  # a laboratory base has no north-seeking moment to lose
            self.base.check_speed(surface)
