"""Stability on a periodically moving base: Floquet analysis and stability charts."""

from gyrocompass.analysis.stability.chart import (
    Boundary,
    Region,
    Resonance,
    StabilityChart,
    chart_grid,
    resonances,
    stability_chart,
)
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
    SlowFloquetResult,
    excited,
    floquet,
    linear_periodic_system,
    rest_point,
    slow_floquet,
)

__all__ = [
    "EXCITATION_AXES",
    "Boundary",
    "Excitation",
    "FloquetError",
    "FloquetResult",
    "LinearPeriodicSystem",
    "PeriodicSystem",
    "Region",
    "Resonance",
    "SlowFloquetResult",
    "StabilityChart",
    "VariationalFlow",
    "chart_grid",
    "classify",
    "excited",
    "floquet",
    "linear_periodic_system",
    "periodic_floquet",
    "resonances",
    "rest_point",
    "slow_floquet",
    "stability_chart",
]
