"""Figures (matplotlib, Agg canvas, PNG). Plots only draw results; they compute no physics."""

from gyrocompass.plots.trajectory import (
    SAMPLES_PER_PERIOD,
    AngleScale,
    ZoomWindow,
    angle_scale,
    nutation_period,
    plot_trajectory,
    trajectory_figure,
    zoom_window,
)

__all__ = [
    "SAMPLES_PER_PERIOD",
    "AngleScale",
    "ZoomWindow",
    "angle_scale",
    "nutation_period",
    "plot_trajectory",
    "trajectory_figure",
    "zoom_window",
]
