"""Equations of motion: derived symbolically (SymPy), generated for the solvers.

Importing this package does not import SymPy; :mod:`gyrocompass.equations.derivation`
does, when a derivation or a comparison is asked for.
"""

from gyrocompass.equations.system import (
    PARAMETERS,
    STATE,
    BaseKinematics,
    HarmonicLayout,
    System,
    base_kinematics,
    initial_state,
    parameters,
    rhs,
)

__all__ = [
    "PARAMETERS",
    "STATE",
    "BaseKinematics",
    "HarmonicLayout",
    "System",
    "base_kinematics",
    "initial_state",
    "parameters",
    "rhs",
]
