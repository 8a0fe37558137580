"""gyrocompass: dynamics of a pendulous gyrocompass on a moving base.

The public API is re-exported here; SI units and radians throughout.
"""

from importlib.metadata import version as _version

from gyrocompass.analysis import Equilibrium, Modes, equilibrium, modes
from gyrocompass.equations import base_kinematics
from gyrocompass.model import (
    BaseMotion,
    Damping,
    Earth,
    Gyrocompass,
    Harmonic,
    InitialState,
    InputError,
    Leg,
    NeglectedParts,
    Rotor,
    Scenario,
    SimulationSettings,
)
from gyrocompass.solvers import Trajectory, simulate

__version__ = _version("gyrocompass")

__all__ = [
    "BaseMotion",
    "Damping",
    "Earth",
    "Equilibrium",
    "Gyrocompass",
    "Harmonic",
    "InitialState",
    "InputError",
    "Leg",
    "Modes",
    "NeglectedParts",
    "Rotor",
    "Scenario",
    "SimulationSettings",
    "Trajectory",
    "__version__",
    "base_kinematics",
    "equilibrium",
    "modes",
    "simulate",
]
