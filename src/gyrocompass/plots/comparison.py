"""Figures that compare approximate solutions and predicted drifts with the exact ones.

The caller computes every curve and number; these functions only draw them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from matplotlib.axis import Axis
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import LogFormatterSciNotation
from numpy.typing import NDArray

from gyrocompass.plots._display import shown
from gyrocompass.plots.data import Curve, DriftCase
from gyrocompass.plots.trajectory import angle_scale, save_png

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


class _PowerLabels(LogFormatterSciNotation):
    """Matplotlib's choice of labelled ticks on a logarithmic axis, written ``10⁻⁵`` and
    ``2×10⁻³`` in plain text: the default's mathtext labels are parsed one by one, and
    the parsing was half the time of drawing the paper's figures."""

    def __call__(self, x: float, pos: int | None = None) -> str:
        if not super().__call__(x, pos):
            return ""  # a tick the default leaves unlabelled
        exponent = math.floor(math.log10(x) + 1e-9)
        mantissa = round(x / 10.0**exponent, 6)
        power = "10" + str(exponent).translate(_SUPERSCRIPT)
        return power if mantissa == 1.0 else f"{mantissa:g}×{power}"


def _power_labels(axis: Axis) -> None:
    axis.set_major_formatter(_PowerLabels())
    axis.set_minor_formatter(_PowerLabels(labelOnlyBase=False))


def plot_approximations(
    t: NDArray[np.float64],
    exact: Curve,
    approximations: Mapping[str, Curve],
    path: str | Path,
    *,
    title: str = "",
) -> Path:
    """α(t), β(t) of the exact solution and of each approximation (top), and the
    approximations' errors against the exact solution (bottom, logarithmic)."""
    fig = Figure(figsize=(11, 7.5))
    # Fixed margins, not a layout engine: the labels are the same every time, and
    # measuring every tick label's extent for a layout costs more than the drawing.
    fig.subplots_adjust(left=0.085, right=0.99, bottom=0.07, top=0.94, wspace=0.2, hspace=0.06)
    FigureCanvasAgg(fig)
    axes = fig.subplots(2, 2, sharex=True)
    scale = angle_scale(exact.alpha, exact.beta)
    # The angles as drawn: those zero to rounding beside the others shown as 0.
    curves = [exact, *approximations.values()]
    drawn = shown(*(getattr(c, n) for c in curves for n in ("alpha", "beta")))
    ms = 1e3 * t
    for col, name in enumerate(("alpha", "beta")):
        top, bottom = axes[0, col], axes[1, col]
        ref = getattr(exact, name)
        top.plot(ms, drawn[col] / scale.per_unit, color="black", lw=2.2, label="exact")
        errors = {
            label: np.abs(getattr(curve, name) - ref) / scale.per_unit
            for label, curve in approximations.items()
        }
        # Errors start at zero (same initial state): show twelve decades below the largest.
        floor = 1e-12 * max((float(e.max()) for e in errors.values()), default=1.0) or 1e-300
        for i, label in enumerate(approximations, start=1):
            top.plot(ms, drawn[2 * i + col] / scale.per_unit, lw=1.0, label=label)
            bottom.semilogy(ms, np.maximum(errors[label], floor), lw=0.9, label=label)
        bottom.set_ylim(bottom=floor)
        _power_labels(bottom.yaxis)
        symbol = "α" if name == "alpha" else "β"
        top.set_ylabel(f"{symbol}, {scale.unit}")
        bottom.set_ylabel(f"|{symbol} − exact|, {scale.unit}")
        bottom.set_xlabel("time, ms")
        top.grid(alpha=0.3)
        bottom.grid(alpha=0.3, which="both")
    axes[0, 0].legend(fontsize=8, loc="best")
    axes[1, 0].legend(fontsize=8, loc="best")
    if title:
        fig.suptitle(title, fontsize=11)
    return save_png(fig, path)


def plot_drifts(cases: Sequence[DriftCase], path: str | Path, *, title: str = "") -> Path:
    """The ``|drift|`` of each case on a logarithmic axis: the measured value with its error bar
    and each prediction; hollow markers are negative values."""
    height = 0.6 * len(cases) + 2.2
    fig = Figure(figsize=(10, height))
    # Fixed margins in inches (see plot_approximations): room for the case labels on
    # the left, the axis label below and the title above.
    fig.subplots_adjust(left=0.13, right=0.98, bottom=0.6 / height, top=1.0 - 0.4 / height)
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    names = sorted({name for case in cases for name in case.predicted})
    markers = "sD^v<>"
    for i, case in enumerate(cases):
        y = len(cases) - 1 - i
        neg = case.measured < 0
        ax.errorbar(
            abs(case.measured),
            y,
            xerr=case.uncertainty,
            fmt="o",
            color="black",
            mfc="white" if neg else "black",
            ms=8,
            label="exact" if i == 0 else None,
        )
        for j, name in enumerate(names):
            value = case.predicted.get(name)
            if value is None or value == 0.0:
                continue
            ax.plot(
                abs(value),
                y + 0.12 * (j + 1),
                markers[j % len(markers)],
                color=f"C{j}",
                mfc="white" if value < 0 else f"C{j}",
                ms=7,
                label=name if i == 0 else None,
            )
    ax.set_xscale("log")
    _power_labels(ax.xaxis)
    ax.set_yticks(range(len(cases)), [c.label for c in reversed(cases)])
    ax.set_xlabel(
        "|mean drift rate| per unit initial rate squared, rad/s per (rad/s)²  (hollow: negative)"
    )
    ax.grid(alpha=0.3, which="both", axis="x")
    ax.legend(fontsize=8, loc="best")
    if title:
        ax.set_title(title, fontsize=11)
    return save_png(fig, path)
