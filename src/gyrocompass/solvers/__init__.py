"""Integrators behind one interface: heyoka's Taylor method (default), SciPy as reference."""

from gyrocompass.solvers.simulate import simulate
from gyrocompass.solvers.trajectory import Trajectory

__all__ = ["Trajectory", "simulate"]
