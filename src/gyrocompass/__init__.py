"""gyrocompass: dynamics of a pendulous gyrocompass on a moving base.

The public API is re-exported here; SI units and radians throughout.  The names are
imported on first use, so that ``import gyrocompass`` (and ``gyrocompass --help``) loads
no numerics.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from gyrocompass._lazy import lazy_exports

if TYPE_CHECKING:
    from gyrocompass.analysis import Equilibrium, Modes, equilibrium, modes
    from gyrocompass.equations import base_kinematics
    from gyrocompass.model import (
        BaseMotion,
        ComputationError,
        Damping,
        Earth,
        Gyrocompass,
        Harmonic,
        InitialState,
        InputError,
        Leg,
        NeglectedParts,
        Oscillation,
        Rotor,
        Scenario,
        SimulationSettings,
    )
    from gyrocompass.solvers import (
        ModelChoice,
        Trajectory,
        choose_model,
        simulate,
        simulate_averaged,
    )

_LAZY = {
    "Equilibrium": "gyrocompass.analysis",
    "Modes": "gyrocompass.analysis",
    "equilibrium": "gyrocompass.analysis",
    "modes": "gyrocompass.analysis",
    "base_kinematics": "gyrocompass.equations",
    "BaseMotion": "gyrocompass.model",
    "ComputationError": "gyrocompass.model",
    "Damping": "gyrocompass.model",
    "Earth": "gyrocompass.model",
    "Gyrocompass": "gyrocompass.model",
    "Harmonic": "gyrocompass.model",
    "InitialState": "gyrocompass.model",
    "InputError": "gyrocompass.model",
    "Leg": "gyrocompass.model",
    "NeglectedParts": "gyrocompass.model",
    "Oscillation": "gyrocompass.model",
    "Rotor": "gyrocompass.model",
    "Scenario": "gyrocompass.model",
    "SimulationSettings": "gyrocompass.model",
    "ModelChoice": "gyrocompass.solvers",
    "Trajectory": "gyrocompass.solvers",
    "choose_model": "gyrocompass.solvers",
    "simulate": "gyrocompass.solvers",
    "simulate_averaged": "gyrocompass.solvers",
}


_exported, _listed = lazy_exports(__name__, _LAZY)


def __getattr__(name: str) -> Any:
    if name == "__version__":
        from importlib.metadata import version

        return version("gyrocompass")
    return _exported(name)


def __dir__() -> list[str]:
    return sorted([*_listed(), "__version__"])


__all__ = [
    "BaseMotion",
    "ComputationError",
    "Damping",
    "Earth",
    "Equilibrium",
    "Gyrocompass",
    "Harmonic",
    "InitialState",
    "InputError",
    "Leg",
    "ModelChoice",
    "Modes",
    "NeglectedParts",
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
