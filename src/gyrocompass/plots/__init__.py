"""Figures (matplotlib, Agg canvas, PNG). Plots only draw results; they compute no physics.

The names are imported on first use, so that a command that draws one kind of figure
loads that module alone (a trajectory's figure loads no analysis, the stability chart's
does).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from gyrocompass._lazy import lazy_exports

if TYPE_CHECKING:
    from gyrocompass.plots.comparison import plot_approximations, plot_drifts
    from gyrocompass.plots.data import Curve, DriftCase
    from gyrocompass.plots.stability import (
        BoundaryCurve,
        plot_stability_chart,
        stability_figure,
    )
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

_LAZY = {
    "Curve": "gyrocompass.plots.data",
    "DriftCase": "gyrocompass.plots.data",
    "plot_approximations": "gyrocompass.plots.comparison",
    "plot_drifts": "gyrocompass.plots.comparison",
    "BoundaryCurve": "gyrocompass.plots.stability",
    "plot_stability_chart": "gyrocompass.plots.stability",
    "stability_figure": "gyrocompass.plots.stability",
    "SAMPLES_PER_PERIOD": "gyrocompass.plots.trajectory",
    "AngleScale": "gyrocompass.plots.trajectory",
    "ZoomWindow": "gyrocompass.plots.trajectory",
    "angle_scale": "gyrocompass.plots.trajectory",
    "nutation_period": "gyrocompass.plots.trajectory",
    "plot_trajectory": "gyrocompass.plots.trajectory",
    "save_png": "gyrocompass.plots.trajectory",
    "trajectory_figure": "gyrocompass.plots.trajectory",
    "zoom_window": "gyrocompass.plots.trajectory",
}


__getattr__, __dir__ = lazy_exports(__name__, _LAZY)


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
