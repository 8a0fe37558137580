"""Integrators behind one interface: heyoka's Taylor method (default), SciPy as reference."""

from gyrocompass.solvers.averaged import simulate_averaged
from gyrocompass.solvers.averaged_system import guiding_centre
from gyrocompass.solvers.batch import batch_key, recommended_lanes, simulate_batch
from gyrocompass.solvers.model_choice import (
    MODELS,
    ModelChoice,
    choose_model,
    start_nutation_growth,
)
from gyrocompass.solvers.simulate import simulate
from gyrocompass.solvers.trajectory import Trajectory

__all__ = [
    "MODELS",
    "ModelChoice",
    "Trajectory",
    "batch_key",
    "choose_model",
    "guiding_centre",
    "recommended_lanes",
    "simulate",
    "simulate_averaged",
    "simulate_batch",
    "start_nutation_growth",
]
