"""gyrocompass: dynamics of a pendulous gyrocompass on a moving base.

The public API is re-exported here; SI units and radians throughout.
"""

from importlib.metadata import version as _version

from gyrocompass.analysis import Equilibrium, Modes, equilibrium, modes
from gyrocompass.equations import base_kinematics
from gyrocompass.model import (
    BaseMotion,
    Earth,
    Gyrocompass,
    Harmonic,
    InitialState,
    InputError,
    Leg,
    Oscillation,
    Rotor,
    Scenario,
    SimulationSettings,
)
from gyrocompass.solvers import ModelChoice, Trajectory, choose_model, simulate, simulate_averaged

__version__ = _version("gyrocompass")

__all__ = [
    "BaseMotion",
    "Earth",
    "Equilibrium",
    "Gyrocompass",
    "Harmonic",
    "InitialState",
    "InputError",
    "Leg",
    "ModelChoice",
    "Modes",
    "Oscillation",
    "Rotor",
    "Scenario",
    "SimulationSettings",
    "Trajectory",
    "__version__",
    "base_kinematics",
    "choose_model",
    "equilibrium",
    "modes",
    "simulate",
    "simulate_averaged",
]
