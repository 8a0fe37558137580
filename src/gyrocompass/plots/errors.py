"""The speed error table as a figure (exact steady deviation beside the classical formula),
and the rolling error against course."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from gyrocompass._files import atomic_write_bytes
from gyrocompass.analysis.marine.rolling import RollingErrorTable
from gyrocompass.analysis.marine.speed_error import SpeedErrorTable
from gyrocompass.plots._display import shown
from gyrocompass.plots.certification import png_bytes

KNOT = 1852.0 / 3600.0


def speed_error_figure(table: SpeedErrorTable, course_index: int = 0) -> Figure:
    """Deviation against speed for each latitude at one course: exact (solid), classical
    (dashed), and their difference below."""
    fig = Figure(figsize=(7.0, 5.5))
    FigureCanvasAgg(fig)
    top, bottom = fig.subplots(2, 1, sharex=True)
    kn = table.speeds / KNOT
    # The difference is zero to rounding where the two agree: against the deviations.
    _, difference = shown(table.exact[:, :, course_index], table.difference[:, :, course_index])
    for i, phi in enumerate(table.latitudes):
        colour = f"C{i % 10}"
        label = f"{math.degrees(phi):g} deg"
        top.plot(
            kn, np.degrees(table.exact[i, :, course_index]), "-o", color=colour, ms=3, label=label
        )
        top.plot(kn, np.degrees(table.classical[i, :, course_index]), "--", color=colour)
        bottom.plot(kn, np.degrees(difference[i]) * 60.0, "-o", color=colour, ms=3)
    course = math.degrees(table.courses[course_index])
    damped = bool(np.any(table.latitude_error[:, :, course_index] != 0.0))
    what = "speed and latitude error" if damped else "speed error"
    top.set_title(
        f"steady deviation ({what}) at course {course:g} deg\n"
        "solid: exact settle point; dashed: classical tan form"
        + (" + latitude error" if damped else ""),
        fontsize=10,
    )
    top.set_ylabel("deviation (deg)")
    bottom.set_ylabel("exact - classical (arcmin)")
    bottom.set_xlabel("speed (kn)")
    top.legend(title="latitude", fontsize=8)
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def plot_speed_errors(table: SpeedErrorTable, path: str | Path, course_index: int = 0) -> Path:
    """Write :func:`speed_error_figure` as a PNG, atomically."""
    return atomic_write_bytes(path, png_bytes(speed_error_figure(table, course_index)))


def rolling_error_figure(table: RollingErrorTable) -> Figure:
    """Rolling error against course, one line per roll period (solid: the periodic
    motion, dashed: the classical formula), and the swing about it below."""
    fig = Figure(figsize=(7.0, 5.5))
    FigureCanvasAgg(fig)
    top, bottom = fig.subplots(2, 1, sharex=True)
    courses = np.degrees(np.asarray(table.courses))
    error, classical = table.array("error"), table.array("classical_error")
    swing = table.array("swing")
    for i, period in enumerate(table.periods):
        colour = f"C{i % 10}"
        top.plot(courses, np.degrees(error[i]), "-o", color=colour, ms=3, label=f"{period:g} s")
        top.plot(courses, np.degrees(classical[i]), "--", color=colour)
        bottom.plot(courses, np.degrees(swing[i]), "-o", color=colour, ms=3)
    m = table.errors[0][0].motion
    top.set_title(
        f"rolling error: roll {math.degrees(m.roll):g} deg, pitch {math.degrees(m.pitch):g} deg "
        "(solid periodic motion, dashed classical)",
        fontsize=10,
    )
    top.set_ylabel("mean deviation (deg)")
    bottom.set_ylabel("swing (deg)")
    bottom.set_xlabel("course (deg)")
    top.legend(title="period", fontsize=8)
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def plot_rolling_errors(table: RollingErrorTable, path: str | Path) -> Path:
    """Write :func:`rolling_error_figure` as a PNG, atomically."""
    return atomic_write_bytes(path, png_bytes(rolling_error_figure(table)))
