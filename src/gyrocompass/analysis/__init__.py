"""Analysis of the equations of motion: steady position, small oscillations, and more."""

from gyrocompass.analysis.equilibrium import Equilibrium, equilibrium
from gyrocompass.analysis.modes import Modes, modes

__all__ = ["Equilibrium", "Modes", "equilibrium", "modes"]
