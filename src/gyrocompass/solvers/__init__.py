"""Integrators behind one interface: heyoka's Taylor method (default), SciPy as reference."""

from gyrocompass.solvers.averaged import (
    MODELS,
    ModelChoice,
    choose_model,
    guiding_centre,
    simulate_averaged,
)
from gyrocompass.solvers.simulate import simulate
from gyrocompass.solvers.trajectory import Trajectory

__all__ = [
    "MODELS",
    "ModelChoice",
    "Trajectory",
    "choose_model",
    "guiding_centre",
    "simulate",
    "simulate_averaged",
]
