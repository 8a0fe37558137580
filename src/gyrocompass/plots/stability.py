"""The stability chart: instability tongues over excitation frequency and amplitude.

The caller computes the chart (:func:`gyrocompass.analysis.stability.stability_chart`)
and, optionally, predicted boundary curves; these functions only draw them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from numpy.typing import NDArray

from gyrocompass.analysis.stability.chart import (
    NO_PERIODIC_MOTION,
    UNSTABLE,
    StabilityChart,
)
from gyrocompass.plots._display import number
from gyrocompass.plots.trajectory import save_png


@dataclass(frozen=True)
class BoundaryCurve:
    """A predicted boundary to draw over the chart: amplitude against frequency (rad/s),
    in the chart's units, with a legend label."""

    label: str
    frequencies: NDArray[np.float64]
    amplitudes: NDArray[np.float64]


def _amplitude_unit(axis: str) -> str:
    return "rad" if axis in ("roll", "pitch", "yaw") else "m/s²"


def _uniform(x: NDArray[np.float64]) -> bool:
    if len(x) < 2:
        return False
    step = np.diff(x)
    return bool(np.allclose(step, step[0], rtol=1e-6, atol=0.0))


def _cells(ax: Any, f: NDArray[np.float64], a: NDArray[np.float64], z: Any, cmap: Any) -> Any:
    """The cells ``z[amplitude, frequency]`` centred on the grid's points.  An evenly
    spaced grid (every chart the command line draws) is an image, resampled to the
    figure's pixels: a mesh of millions of cells would take a gigabyte to draw."""
    if _uniform(f) and _uniform(a):
        df, da = 0.5 * (f[1] - f[0]), 0.5 * (a[1] - a[0])
        return ax.imshow(
            z,
            cmap=cmap,
            origin="lower",
            aspect="auto",
            interpolation="nearest",
            extent=(f[0] - df, f[-1] + df, a[0] - da, a[-1] + da),
        )
    return ax.pcolormesh(f, a, z, cmap=cmap, shading="nearest")


def stability_figure(
    chart: StabilityChart, predicted: Sequence[BoundaryCurve] = (), *, title: str = ""
) -> Figure:
    """Unstable cells coloured by the largest characteristic exponent (log scale), each
    region labelled with its resonance at its tip; refined boundaries as points and
    ``predicted`` curves as lines."""
    fig = Figure(figsize=(9, 6), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    f, a = chart.frequencies, chart.amplitudes
    unstable = (chart.verdicts == UNSTABLE) | (chart.verdicts == NO_PERIODIC_MOTION)
    lam = np.where(unstable, chart.largest_exponent, np.nan)
    computed = chart.verdicts >= 0
    _cells(ax, f, a, np.where(computed, 0.0, np.nan), ListedColormap(["#e8f1e4"]))
    if np.any(np.isfinite(lam) & (lam > 0)):
        mesh = _cells(ax, f, a, np.log10(np.where(lam > 0, lam, np.nan)), "inferno_r")
        fig.colorbar(mesh, ax=ax, label="log10 largest exponent [1/s]")
    for region in chart.region_info:
        label = "?" if region.resonance is None else region.resonance.label
        ax.annotate(
            label.replace("wn", "ωn").replace("ws", "ωs"),
            (region.tip_frequency, region.tip_amplitude),
            xytext=(0, -14),
            textcoords="offset points",
            ha="center",
            fontsize=10,
            color="#1f3b73",
            fontweight="bold",
        )
    if chart.boundaries:
        ax.plot(
            [b.frequency for b in chart.boundaries],
            [b.amplitude for b in chart.boundaries],
            "o",
            ms=3,
            color="#1f77b4",
            label="Floquet boundary (bisection)",
        )
    for curve in predicted:
        ax.plot(curve.frequencies, curve.amplitudes, "-", lw=1.5, label=curve.label)
    if chart.boundaries or predicted:
        ax.legend(loc="upper right", fontsize=8)
    ax.set_xlabel("excitation frequency ν [rad/s]")
    ax.set_ylabel(f"{chart.axis} amplitude [{_amplitude_unit(chart.axis)}]")
    ax.set_xlim(f[0], f[-1]) if len(f) > 1 else None
    ax.set_ylim(a[0], a[-1]) if len(a) > 1 else None
    note = "" if chart.complete else " (incomplete)"
    ax.set_title(
        (title or f"stability chart, {chart.axis} excitation")
        + note
        + f"\nωn = {chart.nutation_frequency:.6g} rad/s, "
        f"ωs = {number(chart.slow_frequency, '.4g', chart.nutation_frequency)} rad/s;"
        " pale: stable"
    )
    return fig


def plot_stability_chart(
    chart: StabilityChart,
    path: str | Path,
    predicted: Sequence[BoundaryCurve] = (),
    *,
    title: str = "",
) -> Path:
    """Draw :func:`stability_figure` and write it to ``path`` as PNG (atomically)."""
    return save_png(stability_figure(chart, predicted, title=title), path)
