"""Stability on a periodically moving base: Floquet analysis and stability charts."""

from gyrocompass.analysis.stability.floquet import (
    FloquetError,
    FloquetResult,
    VariationalFlow,
    classify,
    periodic_floquet,
)
from gyrocompass.analysis.stability.periodic import (
    EXCITATION_AXES,
    Excitation,
    LinearPeriodicSystem,
    PeriodicSystem,
    excited,
    floquet,
    linear_periodic_system,
    rest_point,
)

__all__ = [
    "EXCITATION_AXES",
    "Excitation",
    "FloquetError",
    "FloquetResult",
    "LinearPeriodicSystem",
    "PeriodicSystem",
    "VariationalFlow",
    "classify",
    "excited",
    "floquet",
    "linear_periodic_system",
    "periodic_floquet",
    "rest_point",
]
