"""Sweep figures draw the values they are given, angles in degrees, gaps left empty."""

from __future__ import annotations

import math

import numpy as np

from gyrocompass.plots.sweep import Spread, Surface, heat_map_figure, spread_figure


def test_heat_map_cells_hold_the_values_with_gaps_masked() -> None:
    z = np.array([[0.01, 0.02, np.nan], [0.03, 0.04, 0.05]])
    surface = Surface(
        "base.course",
        "base.latitude",
        "equilibrium.alpha",
        np.radians([0.0, 90.0, 180.0]),
        np.radians([10.0, 20.0]),
        z,
        ("rad", "rad", "rad"),
    )
    fig = heat_map_figure(surface)
    ax = fig.axes[0]
    cells = ax.collections[0].get_array()
    assert np.ma.is_masked(cells) and int(np.ma.count_masked(cells)) == 1
    np.testing.assert_allclose(cells.compressed(), np.degrees(z[np.isfinite(z)]), rtol=1e-15)
    assert (
        ax.get_xlabel() == "base.course, deg" and "1 of 6 points without a value" in ax.get_title()
    )
    # Cell edges half-way between the grid values: the first cell spans -45..45 deg.
    assert ax.get_xlim() == (-45.0, 225.0)


def test_spread_draws_points_and_one_line_per_quantile() -> None:
    spread = Spread(
        "rotor.spin",
        "modes.nutation_frequency",
        np.array([1.0, 2.0, 3.0, 4.0]),
        np.array([10.0, 20.0, 30.0, 40.0]),
        np.array([1.5, 3.5]),
        (0.05, 0.5, 0.95),
        np.array([[11.0, 31.0], [15.0, 35.0], [19.0, 39.0]]),
        ("rad/s", "Hz"),
    )
    fig = spread_figure([spread, spread])
    axes = [ax for ax in fig.axes if ax.get_visible()]
    assert len(axes) == 2
    lines = axes[0].get_lines()
    assert [tuple(line.get_ydata()) for line in lines] == [(11.0, 31.0), (15.0, 35.0), (19.0, 39.0)]
    assert axes[0].get_ylabel() == "modes.nutation_frequency, Hz"
    assert not math.isnan(axes[0].collections[0].get_offsets()[0][0])
