"""Figures of a simulated trajectory: α and β over time, a zoom on the nutation, the ship.

Plotting draws the samples of a :class:`~gyrocompass.solvers.Trajectory` and computes
no physics.  The one instrument number it uses is the nutation period
:math:`T_n = 2\\pi J_e/|H|` of the fast gyroscope (paper eq. 17: the roots
:math:`\\pm iH/J_e`), to choose the zoom window and to tell whether the output step
resolves the nutation.

Figures are built on :class:`matplotlib.figure.Figure` with the Agg canvas, never
through pyplot, so importing this module changes no global matplotlib state.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from numpy.typing import NDArray

from gyrocompass._files import atomic_write_bytes
from gyrocompass.model import InputError
from gyrocompass.plots._display import shown
from gyrocompass.solvers import Trajectory

# Fewer samples than this per nutation period draw a polygon, not the oscillation.
SAMPLES_PER_PERIOD = 8

_ANGLE_UNITS = (  # (name, radians per unit, threshold in that unit to prefer it)
    ("deg", math.pi / 180.0, 2.0),
    ("arcmin", math.pi / (180.0 * 60.0), 2.0),
    ("arcsec", math.pi / (180.0 * 3600.0), 0.0),
)


@dataclass(frozen=True)
class AngleScale:
    """A display unit for small angles: ``value_in_unit = radians / per_unit``."""

    unit: str
    per_unit: float


def angle_scale(*arrays: NDArray[np.float64]) -> AngleScale:
    """The coarsest of deg, arcmin, arcsec in which the largest ``|angle|`` is at least 2."""
    values = [np.abs(a[np.isfinite(a)]) for a in arrays if len(a)]
    peak = max((float(v.max()) for v in values if len(v)), default=0.0)
    for unit, per_unit, threshold in _ANGLE_UNITS:
        if peak / per_unit >= threshold:
            return AngleScale(unit, per_unit)
    return AngleScale("arcsec", _ANGLE_UNITS[-1][1])


def _time_scale(t_end: float) -> tuple[str, float]:
    if t_end >= 3 * 3600.0:
        return "h", 3600.0
    if t_end >= 600.0:
        return "min", 60.0
    return "s", 1.0


def nutation_period(trajectory: Trajectory) -> float:
    """:math:`T_n = 2\\pi J_e/|H|`, s (paper eq. 17 for a spun-up rotor)."""
    inst = trajectory.scenario.instrument
    return 2.0 * math.pi * inst.equatorial_inertia / abs(inst.angular_momentum)


@dataclass(frozen=True)
class ZoomWindow:
    """The zoom panel's window and whether the samples resolve the nutation in it."""

    start: float
    end: float
    period: float
    step: float
    resolved: bool
    title: str


def zoom_window(trajectory: Trajectory, periods: int = 5) -> ZoomWindow:
    """The first ``periods`` nutation periods, and a title that says if they are resolved.

    Resolved means at least :data:`SAMPLES_PER_PERIOD` samples per period.  When they
    are not, the window widens to the first 40 samples, so that the panel shows what
    there is, and the title says the nutation is not resolved.
    """
    t = trajectory.t
    period = nutation_period(trajectory)
    step = float(np.median(np.diff(t))) if len(t) > 1 else math.inf
    resolved = step <= period / SAMPLES_PER_PERIOD
    start = float(t[0]) if len(t) else 0.0
    t_ms = f"{period * 1e3:.3g} ms"
    if resolved:
        end = start + periods * period
        title = f"Zoom: first {periods} nutation periods (T = 2π Je/H = {t_ms})"
    else:
        end = float(t[min(len(t) - 1, 40)]) if len(t) else start
        step_text = f"{step * 1e3:.3g} ms" if math.isfinite(step) else "a single sample"
        title = (
            f"Zoom: nutation NOT resolved (T = {t_ms}, output step {step_text}); "
            "set a smaller output_step to see it"
        )
    return ZoomWindow(start, end, period, step, resolved, title)


def _plot_angles(
    ax: Axes, t: NDArray[np.float64], tr: Trajectory, sl: slice, markers: bool
) -> None:
    # Zero to rounding against the whole run's angles, the zoom's included.
    alpha, beta = (a[sl] for a in shown(tr.alpha, tr.beta))
    scale = angle_scale(alpha, beta)
    style: dict[str, Any] = {"marker": ".", "markersize": 4} if markers else {}
    ax.plot(
        t[sl], alpha / scale.per_unit, lw=1.0, label="α (azimuth from meridian, + west)", **style
    )
    ax.plot(t[sl], beta / scale.per_unit, lw=1.0, label="β (elevation above horizon)", **style)
    ax.set_ylabel(f"angle, {scale.unit}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)


def trajectory_figure(trajectory: Trajectory, *, zoom_periods: int = 5) -> Figure:
    """The figure :func:`plot_trajectory` saves: α and β over the run, a zoom on the first
    nutation periods, and (when the ship turns or changes speed) its course and speed.

    Raises
    ------
    InputError
        The trajectory has no samples, or ``zoom_periods`` is not a positive integer.
    """
    tr = trajectory
    if len(tr.t) == 0:
        raise InputError("trajectory must have at least one sample to plot; got none")
    if isinstance(zoom_periods, bool) or not isinstance(zoom_periods, int) or zoom_periods < 1:
        raise InputError(f"zoom_periods must be a positive integer; got {zoom_periods!r}")
    voyage = bool(np.ptp(tr.course) > 0.0 or np.ptp(tr.speed) > 0.0)
    rows = 3 if voyage else 2
    fig = Figure(figsize=(10.0, 3.2 * rows), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, 1)

    t_unit, t_per = _time_scale(float(tr.t[-1]))
    t = tr.t / t_per
    ax = axes[0]
    _plot_angles(ax, t, tr, slice(None), markers=len(tr.t) < 50)
    ax.set_xlabel(f"time, {t_unit}")
    status = "" if tr.completed else f"  [{tr.status} at t = {tr.t_reached:.6g} s]"
    ax.set_title(
        f"{tr.scenario.name}: spin-axis deviation from the meridian α and tilt β "
        f"({tr.solver}, tol {tr.tolerance:g}){status}",
        fontsize=10,
    )

    zoom = zoom_window(tr, zoom_periods)
    inside = np.flatnonzero((tr.t >= zoom.start) & (tr.t <= zoom.end))
    sl = slice(int(inside[0]), int(inside[-1]) + 1) if len(inside) else slice(0, 1)
    ax = axes[1]
    _plot_angles(ax, tr.t * 1e3, tr, sl, markers=not zoom.resolved)
    ax.set_xlabel("time, ms")
    ax.set_title(zoom.title, fontsize=10, color="black" if zoom.resolved else "darkred")

    if voyage:
        ax = axes[2]
        ax.plot(t, np.degrees(tr.course), color="tab:green", lw=1.2, label="course K")
        ax.set_ylabel("course, deg", color="tab:green")
        ax.set_xlabel(f"time, {t_unit}")
        ax.grid(True, alpha=0.3)
        twin = ax.twinx()
        twin.plot(t, tr.speed / (1852.0 / 3600.0), color="tab:purple", lw=1.2, label="speed v")
        twin.set_ylabel("speed, kn", color="tab:purple")
        ax.set_title("The ship: course and speed over the ground", fontsize=10)
    return fig


def save_png(fig: Figure, path: str | Path, *, dpi: int = 110) -> Path:
    """Render ``fig`` as PNG and write it to ``path`` atomically; returns the path."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi)
    return atomic_write_bytes(path, buffer.getvalue())


def plot_trajectory(trajectory: Trajectory, path: str | Path, *, zoom_periods: int = 5) -> Path:
    """Draw ``trajectory`` (see :func:`trajectory_figure`) and save it as a PNG at ``path``.

    The file is written atomically (temporary file in the same directory, then
    :func:`os.replace`).  Returns the path written.
    """
    fig = trajectory_figure(trajectory, zoom_periods=zoom_periods)
    target = save_png(fig, path)
    return target
