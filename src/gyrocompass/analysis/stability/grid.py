"""A stability chart's inputs: its grid of frequencies and amplitudes, its workers and
the quiet base it excites, checked before any work."""

from __future__ import annotations

import math
import multiprocessing
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.stability.periodic import (
    EXCITATION_AXES,
    SEPARATION,
    TOLERANCE,
    Excitation,
    PeriodicSystem,
)
from gyrocompass.analysis.stability.slow import SlowAnalysis
from gyrocompass.model import InputError, Scenario

#: Most cells of a chart: its arrays take about :data:`CELL_BYTES` each (2000 x 2000
#: cells, 0.4 GB), finer than any figure of it shows.
MAX_CHART_CELLS = 4_000_000
#: Bytes of the chart's arrays per cell: four complex multipliers, four reals, the
#: verdict and the region label.
CELL_BYTES = 4 * 16 + 4 * 8 + 8 + 8


def _grid(
    name: str, values: Sequence[float] | NDArray[np.float64], positive: bool
) -> NDArray[np.float64]:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1 or len(arr) == 0:
        raise InputError(f"{name} must be a non-empty list of numbers; got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must be finite numbers; got {arr.tolist()!r}")
    if positive and np.any(arr <= 0.0):
        raise InputError(f"{name} must be positive; got {float(arr.min()):g}")
    if len(arr) > 1 and np.any(np.diff(arr) <= 0.0):
        raise InputError(f"{name} must increase strictly; got {arr.tolist()!r}")
    return arr


def finest_refinement(frequency: float) -> float:
    """The finest bisection tolerance at ``frequency`` (rad/s): four units in the last
    place, below which the midpoint of a bracket is one of its ends."""
    return 4.0 * math.ulp(abs(frequency))


def chart_grid(lower: float, upper: float, count: int, name: str) -> NDArray[np.float64]:
    """``count`` evenly spaced values from ``lower`` to ``upper`` (a single value when
    ``count`` is 1, then ``lower`` must equal ``upper`` or ``upper`` is ignored)."""
    if isinstance(count, bool) or not isinstance(count, int | np.integer) or count < 1:
        raise InputError(f"{name} grid size must be a positive integer; got {count!r}")
    if not (math.isfinite(lower) and math.isfinite(upper)):
        raise InputError(f"{name} range must be finite; got {lower!r}..{upper!r}")
    if count > 1 and not upper > lower:
        raise InputError(
            f"{name} range must increase (lower < upper); got {lower:.9g}..{upper:.9g}"
        )
    return np.linspace(lower, upper, count) if count > 1 else np.array([float(lower)])


@dataclass(frozen=True)
class ChartPlan:
    """A chart's validated inputs: its grid, its workers and the quiet base's modes."""

    axis: str
    freqs: NDArray[np.float64]
    amps: NDArray[np.float64]
    workers: int
    template: PeriodicSystem
    w_n: float
    w_s: float
    slow: SlowAnalysis | None


def chart_plan(
    scenario: Scenario,
    axis: str,
    frequencies: Sequence[float] | NDArray[np.float64],
    amplitudes: Sequence[float] | NDArray[np.float64],
    workers: int | None,
    refine: float | None,
    slow: bool,
    slow_method: str = "reduced",
    tolerance: float = TOLERANCE,
) -> ChartPlan:
    """Check every input of :func:`stability_chart`, before any work."""
    if axis not in EXCITATION_AXES:
        raise InputError(f"axis must be one of {', '.join(EXCITATION_AXES)}; got {axis!r}")
    freqs = _grid("frequencies", frequencies, positive=True)
    amps = _grid("amplitudes", amplitudes, positive=False)
    if np.any(amps < 0.0):
        raise InputError(f"amplitudes must not be negative; got {float(amps.min()):g}")
    if refine is not None and not (math.isfinite(refine) and refine > 0.0):
        raise InputError(f"refine must be a positive tolerance in rad/s; got {refine!r}")
    if refine is not None and refine < finest_refinement(float(freqs[-1])):
        # Finer than the numbers can tell apart: the bisection would never end.
        raise InputError(
            f"refine must be at least {finest_refinement(float(freqs[-1])):.3g} rad/s, what "
            f"floating point resolves at {float(freqs[-1]):.9g} rad/s; got {refine:.3g}"
        )
    cells = len(freqs) * len(amps)
    if cells > MAX_CHART_CELLS:
        raise InputError(
            f"frequencies x amplitudes must be at most {MAX_CHART_CELLS:,} cells (about "
            f"{MAX_CHART_CELLS * CELL_BYTES / 1e9:.1f} GB of arrays); got {len(freqs):,} x "
            f"{len(amps):,} = {cells:,}"
        )
    if workers is None:
        workers = multiprocessing.cpu_count()
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise InputError(f"workers must be a positive integer; got {workers!r}")
    # Validates the scenario and the excitation's axis and units before any work.
    template = PeriodicSystem.of(scenario, Excitation(axis, float(amps[-1]), float(freqs[0])))  # type: ignore[arg-type]
    w_n, w_s = template.mode_frequencies()
    analysis = SlowAnalysis.of(template, slow_method, tolerance=tolerance) if slow else None
    if slow and w_n <= SEPARATION * max(float(freqs[-1]), w_s):
        raise InputError(
            f"slow charts need every frequency {SEPARATION:g} times below the nutation "
            f"({w_n:.6g} rad/s); got up to {float(freqs[-1]):.6g} rad/s"
        )

    return ChartPlan(axis, freqs, amps, workers, template, w_n, w_s, analysis)
