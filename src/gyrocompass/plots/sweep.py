"""Response surfaces of a sweep: a heat map over two grid axes, a scatter with quantiles.

The caller arranges the values (:class:`Surface`, :class:`Spread`); these functions only
draw them.  Angles in radians are shown in degrees, the one change of unit made here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator
from numpy.typing import NDArray

from gyrocompass.plots.trajectory import save_png


@dataclass(frozen=True)
class Surface:
    """An output over two grid axes: ``z[i, j]`` at ``x[j]``, ``y[i]``, NaN where there is
    no value; ``units`` of x, y and z (SI)."""

    x_name: str
    y_name: str
    z_name: str
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    z: NDArray[np.float64]
    units: tuple[str, str, str]


@dataclass(frozen=True)
class Spread:
    """An output against one input: the points ``(x, y)``, and the output's quantiles
    ``quantiles[k, j]`` at ``levels[k]`` for the bin (or grid value) centred on
    ``centres[j]``; ``units`` of x and y (SI)."""

    x_name: str
    y_name: str
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    centres: NDArray[np.float64]
    levels: tuple[float, ...]
    quantiles: NDArray[np.float64]
    units: tuple[str, str]


def _shown(values: NDArray[np.float64], unit: str) -> tuple[NDArray[np.float64], str]:
    if unit == "rad":
        return np.degrees(values), "deg"
    return values, unit


def _label(name: str, unit: str) -> str:
    return f"{name}, {unit}" if unit else name


def _edges(centres: NDArray[np.float64]) -> NDArray[np.float64]:
    """Cell edges half-way between the centres (one cell of width 1 for a single value)."""
    if len(centres) == 1:
        return np.array([centres[0] - 0.5, centres[0] + 0.5])
    mid = (centres[1:] + centres[:-1]) / 2.0
    return np.concatenate([[2 * centres[0] - mid[0]], mid, [2 * centres[-1] - mid[-1]]])


def heat_map_figure(surface: Surface, *, title: str = "") -> Figure:
    """A heat map of ``surface.z`` over the two axes, cells centred on the grid values."""
    s = surface
    x, xu = _shown(s.x, s.units[0])
    y, yu = _shown(s.y, s.units[1])
    z, zu = _shown(s.z, s.units[2])
    fig = Figure(figsize=(7.5, 5.5), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    finite = np.isfinite(z)
    mesh = ax.pcolormesh(_edges(x), _edges(y), np.ma.masked_invalid(z), shading="flat")
    fig.colorbar(mesh, ax=ax, label=_label(s.z_name, zu))
    if not finite.all():
        ax.set_facecolor("0.85")  # missing or failed points show as grey cells
    ax.set_xlabel(_label(s.x_name, xu))
    ax.set_ylabel(_label(s.y_name, yu))
    missing = int((~finite).sum())
    note = f" ({missing} of {z.size} points without a value, grey)" if missing else ""
    ax.set_title((title + "\n" if title else "") + s.z_name + note, fontsize=10)
    return fig


def spread_figure(spreads: list[Spread], *, title: str = "") -> Figure:
    """One panel per input: the points and the output's quantiles against that input."""
    if not spreads:
        raise ValueError("spread_figure needs at least one Spread")
    n = len(spreads)
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig = Figure(figsize=(4.6 * cols, 3.8 * rows), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, cols, squeeze=False).ravel()
    for ax, sp in zip(axes, spreads, strict=False):
        x, xu = _shown(sp.x, sp.units[0])
        y, yu = _shown(sp.y, sp.units[1])
        c, _ = _shown(sp.centres, sp.units[0])
        q, _ = _shown(sp.quantiles, sp.units[1])
        ax.scatter(x, y, s=6, alpha=0.35, color="tab:blue", lw=0, label="scenarios")
        for k, level in enumerate(sp.levels):
            median = math.isclose(level, 0.5)
            ax.plot(
                c,
                q[k],
                color="black" if median else "tab:red",
                lw=1.6 if median else 1.0,
                ls="-" if median else "--",
                marker="o",
                ms=3,
                label=f"{100 * level:g} % quantile",
            )
        ax.set_xlabel(_label(sp.x_name, xu))
        ax.set_ylabel(_label(sp.y_name, yu))
        ax.xaxis.set_major_locator(MaxNLocator(5))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    for ax in axes[n:]:
        ax.set_visible(False)
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def plot_heat_map(surface: Surface, path: str | Path, *, title: str = "") -> Path:
    """:func:`heat_map_figure` saved as a PNG (atomically); returns the path."""
    return save_png(heat_map_figure(surface, title=title), path)


def plot_spread(spreads: list[Spread], path: str | Path, *, title: str = "") -> Path:
    """:func:`spread_figure` saved as a PNG (atomically); returns the path."""
    return save_png(spread_figure(spreads, title=title), path)
