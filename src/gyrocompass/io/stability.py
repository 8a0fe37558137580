"""Files of a stability chart: one CSV row per grid cell, the arrays as NPZ, and JSON
metadata with every input (all written atomically)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from gyrocompass._files import AtomicFile, atomic_write_text
from gyrocompass.analysis.stability.chart import VERDICTS, StabilityChart
from gyrocompass.io.export import to_json

CHART_COLUMNS = (
    "frequency_rad_s",
    "amplitude",
    "verdict",
    "spectral_radius",
    "largest_exponent_1_s",
    "margin",
    "region",
    "resonance",
    "exponent_error_1_s",
)


def write_chart_csv(chart: StabilityChart, path: str | Path) -> Path:
    """One row per cell (:data:`CHART_COLUMNS`); amplitudes in m/s² or rad.  Written a
    row of the grid at a time, so that a large chart's text is never held whole."""
    names = {r.index: ("" if r.resonance is None else r.resonance.label) for r in chart.region_info}
    with AtomicFile(path, "w") as out:
        out.file.write(",".join(CHART_COLUMNS) + "\n")
        for i, amp in enumerate(chart.amplitudes):
            lines = []
            for j, nu in enumerate(chart.frequencies):
                region = int(chart.regions[i, j])
                # repr of a Python float: the shortest text that reads back to the same
                # number (a NumPy scalar's repr is "np.float64(...)").
                lines.append(
                    f"{float(nu)!r},{float(amp)!r},{VERDICTS[int(chart.verdicts[i, j])]},"
                    f"{float(chart.spectral_radius[i, j])!r},"
                    f"{float(chart.largest_exponent[i, j])!r},"
                    f"{float(chart.margin[i, j])!r},{region},{names.get(region, '')},"
                    f"{float(chart.exponent_error[i, j])!r}\n"
                )
            out.file.write("".join(lines))
    return Path(path)


def write_chart_npz(chart: StabilityChart, path: str | Path) -> Path:
    """The chart's arrays (``frequencies``, ``amplitudes``, ``multipliers``, ...),
    streamed into the file (no copy of them in memory)."""
    arrays: dict[str, Any] = {
        "frequencies": chart.frequencies,
        "amplitudes": chart.amplitudes,
        "multipliers": chart.multipliers,
        "spectral_radius": chart.spectral_radius,
        "largest_exponent": chart.largest_exponent,
        "margin": chart.margin,
        "exponent_error": chart.exponent_error,
        "verdicts": chart.verdicts,
        "regions": chart.regions,
    }
    with AtomicFile(path, "wb") as out:
        np.savez(out.file, **arrays)
    return Path(path)


def chart_metadata(chart: StabilityChart) -> dict[str, Any]:
    """Every input of the chart and its summary, JSON-ready."""
    return {
        "inputs": chart.inputs,
        "verdict_codes": {str(k): v for k, v in VERDICTS.items()},
        "summary": chart.summary(),
    }


def write_chart_json(chart: StabilityChart, path: str | Path) -> Path:
    return atomic_write_text(path, to_json(chart_metadata(chart)))
