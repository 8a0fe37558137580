"""The stability chart: instability tongues over excitation frequency and amplitude.

The caller computes the chart (:func:`gyrocompass.analysis.stability.stability_chart`),
the resonance it is centred on and, optionally, predicted boundary curves and notes
saying why a prediction is absent; these functions only draw them.
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from numpy.typing import NDArray

from gyrocompass.analysis.stability.chart import (
    NO_PERIODIC_MOTION,
    UNSTABLE,
    Resonance,
    StabilityChart,
)
from gyrocompass.plots._display import number
from gyrocompass.plots.trajectory import save_png


@dataclass(frozen=True)
class BoundaryCurve:
    """A predicted boundary to draw over the chart: amplitude against frequency (rad/s),
    in the chart's units, with a legend label and a matplotlib line style."""

    label: str
    frequencies: NDArray[np.float64]
    amplitudes: NDArray[np.float64]
    style: str = "-"


#: What the colour of an unstable cell shows: the largest exponent λ (1/s) or the
#: e-folding time 1/λ (s) of the growing motion.
ColourScale = Literal["exponent", "e-folding"]
COLOUR_SCALES: tuple[str, ...] = ("exponent", "e-folding")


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
    chart: StabilityChart,
    predicted: Sequence[BoundaryCurve] = (),
    *,
    title: str = "",
    reference: Resonance | None = None,
    notes: Sequence[str] = (),
    colour: ColourScale = "exponent",
) -> Figure:
    """Unstable cells coloured by the largest characteristic exponent or by its e-folding
    time (``colour``; log scale), each region labelled with its resonance at its tip;
    refined boundaries as points and ``predicted`` curves as lines.

    With a ``reference`` resonance the frequency axis is the detuning
    :math:`\\nu - \\nu_r` from it (its frequency in the title); ``notes`` (e.g. why a
    prediction is absent) are written under the title.
    """
    if colour not in COLOUR_SCALES:
        raise ValueError(f"colour must be one of {', '.join(COLOUR_SCALES)}; got {colour!r}")
    fig = Figure(figsize=(9, 6.5), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    centre = 0.0 if reference is None else reference.angular_frequency
    # The detuning, so that the ticks read as plain numbers (ν itself would need
    # matplotlib's offset notation on a chart 1e-7 of its frequency wide).
    f, a = chart.frequencies - centre, chart.amplitudes
    unstable = (chart.verdicts == UNSTABLE) | (chart.verdicts == NO_PERIODIC_MOTION)
    lam = np.where(unstable, chart.largest_exponent, np.nan)
    computed = chart.verdicts >= 0
    _cells(ax, f, a, np.where(computed, 0.0, np.nan), ListedColormap(["#e8f1e4"]))
    growing = np.where(np.isfinite(lam) & (lam > 0), lam, np.nan)
    if np.any(np.isfinite(growing)):
        if colour == "exponent":
            mesh = _cells(ax, f, a, np.log10(growing), "inferno_r")
            label = "log10 largest exponent λ [1/s]"
        else:
            mesh = _cells(ax, f, a, np.log10(1.0 / growing), "inferno")
            label = "log10 e-folding time 1/λ [s]"
        fig.colorbar(mesh, ax=ax, label=label)
    top = a[-1] if len(a) else 0.0
    for region in chart.region_info:
        text = "?" if region.resonance is None else region.resonance.symbol
        # Above the tip, inside the chart (below it where the tip is the top row).
        up = region.tip_amplitude < top
        ax.annotate(
            text,
            (region.tip_frequency - centre, region.tip_amplitude),
            xytext=(0, 8 if up else -8),
            textcoords="offset points",
            ha="center",
            va="bottom" if up else "top",
            fontsize=10,
            color="#1f3b73",
            fontweight="bold",
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.75},
            annotation_clip=True,
        )
    if chart.boundaries:
        ax.plot(
            [b.frequency - centre for b in chart.boundaries],
            [b.amplitude for b in chart.boundaries],
            "o",
            ms=3.5,
            mfc="white",
            mec="black",
            mew=0.8,
            label="Floquet boundary (bisection)",
            zorder=3,
        )
    colours = ("#1f77b4", "#2ca02c", "#17becf", "#9467bd")
    for k, curve in enumerate(predicted):
        # A solid line wide and pale enough to show under a dashed one on top of it.
        solid = curve.style == "-"
        ax.plot(
            curve.frequencies - centre,
            curve.amplitudes,
            curve.style,
            lw=3.0 if solid else 1.3,
            alpha=0.6 if solid else 1.0,
            color=colours[k % len(colours)],
            label=curve.label,
        )
    if chart.boundaries or predicted:
        # Outside the axes: a legend inside would cover a tongue's edge.
        fig.legend(loc="outside lower center", ncol=2, fontsize=8, frameon=False)
    ax.ticklabel_format(axis="x", useOffset=False)
    unit = "rad/s"
    if reference is None:
        ax.set_xlabel(f"excitation frequency ν [{unit}]")
    else:
        symbol = reference.symbol
        # ν − (ωn+ωs), not ν − ωn+ωs.
        if ("+" in symbol or "−" in symbol) and not symbol.startswith("("):
            symbol = f"({symbol})"
        ax.set_xlabel(f"detuning ν − {symbol} [{unit}]")
    ax.set_ylabel(f"{chart.axis} amplitude [{_amplitude_unit(chart.axis)}]")
    ax.set_xlim(f[0], f[-1]) if len(f) > 1 else None
    ax.set_ylim(a[0], a[-1]) if len(a) > 1 else None
    note = "" if chart.complete else " (incomplete)"
    where = (
        ""
        if reference is None
        else f", tongue {reference.symbol} = {reference.angular_frequency:.12g} rad/s"
    )
    lines = [
        f"{title or 'stability chart'}: {chart.axis} excitation{where}{note}",
        f"ωn = {chart.nutation_frequency:.6g} rad/s, "
        f"ωs = {number(chart.slow_frequency, '.4g', chart.nutation_frequency)} rad/s;"
        " pale: stable",
    ]
    lines += [textwrap.fill(n, 110) for n in notes]
    ax.set_title("\n".join(lines), fontsize=10)
    return fig


def plot_stability_chart(
    chart: StabilityChart,
    path: str | Path,
    predicted: Sequence[BoundaryCurve] = (),
    *,
    title: str = "",
    reference: Resonance | None = None,
    notes: Sequence[str] = (),
    colour: ColourScale = "exponent",
) -> Path:
    """Draw :func:`stability_figure` and write it to ``path`` as PNG (atomically)."""
    figure = stability_figure(
        chart, predicted, title=title, reference=reference, notes=notes, colour=colour
    )
    return save_png(figure, path)
