"""Stability on a periodically moving base: Floquet analysis and stability charts."""

from gyrocompass.analysis.stability.chart import (
    CELL_BYTES,
    MAX_CHART_CELLS,
    Boundary,
    Region,
    Resonance,
    StabilityChart,
    chart_grid,
    resonances,
    stability_chart,
)
from gyrocompass.analysis.stability.exponent import LargestExponent, largest_floquet_exponent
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
    base_period,
    excited,
    floquet,
    linear_periodic_system,
    rest_point,
    slow_floquet,
)

__all__ = [
    "CELL_BYTES",
    "EXCITATION_AXES",
    "MAX_CHART_CELLS",
    "Boundary",
    "Excitation",
    "FloquetError",
    "FloquetResult",
    "LargestExponent",
    "LinearPeriodicSystem",
    "PeriodicSystem",
    "Region",
    "Resonance",
    "SlowFloquetResult",
    "StabilityChart",
    "VariationalFlow",
    "base_period",
    "chart_grid",
    "classify",
    "excited",
    "floquet",
    "largest_floquet_exponent",
    "linear_periodic_system",
    "periodic_floquet",
    "resonances",
    "rest_point",
    "slow_floquet",
    "stability_chart",
]
