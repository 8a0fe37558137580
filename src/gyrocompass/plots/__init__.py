"""Figures (matplotlib, Agg canvas, PNG). Plots only draw results; they compute no physics."""

from gyrocompass.plots.comparison import Curve, DriftCase, plot_approximations, plot_drifts
from gyrocompass.plots.stability import BoundaryCurve, plot_stability_chart, stability_figure
from gyrocompass.plots.trajectory import (
    SAMPLES_PER_PERIOD,
    AngleScale,
    ZoomWindow,
    angle_scale,
    nutation_period,
    plot_trajectory,
    save_png,
    trajectory_figure,
    zoom_window,
)

__all__ = [
    "SAMPLES_PER_PERIOD",
    "AngleScale",
    "BoundaryCurve",
    "Curve",
    "DriftCase",
    "ZoomWindow",
    "angle_scale",
    "nutation_period",
    "plot_approximations",
    "plot_drifts",
    "plot_stability_chart",
    "plot_trajectory",
    "save_png",
    "stability_figure",
    "trajectory_figure",
    "zoom_window",
]
