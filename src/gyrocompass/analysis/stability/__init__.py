"""Stability on a periodically moving base: Floquet analysis and stability charts."""

from gyrocompass.analysis.stability.chart import (
    CELL_BYTES,
    MAX_CHART_CELLS,
    Boundary,
    CheckpointError,
    Region,
    Resonance,
    StabilityChart,
    chart_grid,
    finest_refinement,
    resonances,
    stability_chart,
)
from gyrocompass.analysis.stability.combination import CombinationTongue, combination_tongue
from gyrocompass.analysis.stability.exponent import LargestExponent, largest_floquet_exponent
from gyrocompass.analysis.stability.floquet import floquet, slow_floquet
from gyrocompass.analysis.stability.monodromy import (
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
    PeriodicMotion,
    PeriodicMotions,
    PeriodicSystem,
    base_period,
    excited,
    linear_periodic_system,
    periodic_motions,
    rest_point,
)
from gyrocompass.analysis.stability.slow import SLOW_METHODS, SlowFloquetResult

__all__ = [
    "CELL_BYTES",
    "EXCITATION_AXES",
    "MAX_CHART_CELLS",
    "SLOW_METHODS",
    "Boundary",
    "CheckpointError",
    "CombinationTongue",
    "Excitation",
    "FloquetError",
    "FloquetResult",
    "LargestExponent",
    "LinearPeriodicSystem",
    "PeriodicMotion",
    "PeriodicMotions",
    "PeriodicSystem",
    "Region",
    "Resonance",
    "SlowFloquetResult",
    "StabilityChart",
    "VariationalFlow",
    "base_period",
    "chart_grid",
    "classify",
    "combination_tongue",
    "excited",
    "finest_refinement",
    "floquet",
    "largest_floquet_exponent",
    "linear_periodic_system",
    "periodic_floquet",
    "periodic_motions",
    "resonances",
    "rest_point",
    "slow_floquet",
    "stability_chart",
]
