"""Trajectory plots: a real PNG, honest zoom titles, and the nutation period they quote."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass import (
    InitialState,
    InputError,
    Scenario,
    SimulationSettings,
    Trajectory,
    simulate,
)
from gyrocompass.paper import example
from gyrocompass.plots import (
    angle_scale,
    nutation_period,
    plot_trajectory,
    trajectory_figure,
    zoom_window,
)


def paper_scenario() -> Scenario:
    """The paper's example with the nutation excited, over 0.02 s."""
    return example.paper_scenario(InitialState(alpha_rate=0.01), SimulationSettings(duration=0.02))


def synthetic(step: float, duration: float, *, voyage: bool = False) -> Trajectory:
    """Drawn data only: a nutation-like wobble, no integration."""
    scenario = paper_scenario()
    t = np.arange(0.0, duration + step / 2, step)
    w = 2.0 * math.pi / nutation_period_of(scenario)
    course = np.full_like(t, scenario.base.course)
    if voyage:
        course = course + np.minimum(t, 1.0) * math.radians(90.0)
    return Trajectory(
        t=t,
        alpha=3e-6 * np.sin(w * t) + 1e-5 * t,
        beta=3e-6 * (1.0 - np.cos(w * t)),
        alpha_rate=3e-6 * w * np.cos(w * t),
        beta_rate=3e-6 * w * np.sin(w * t),
        latitude=np.full_like(t, scenario.base.latitude),
        speed=np.full_like(t, scenario.base.speed),
        course=course,
        scenario=scenario,
        solver="taylor",
        tolerance=1e-14,
        steps=0,
        wall_time=0.0,
        setup_time=0.0,
        status="completed",
        message="completed",
        t_reached=float(t[-1]),
    )


def nutation_period_of(s: Scenario) -> float:
    # Written out from the cylinder's dimensions, independently of the model's properties.
    m, r, h = example.MASS, example.RADIUS, example.HEIGHT
    je, j0 = 0.25 * m * (r * r + h * h / 3.0), 0.5 * m * r * r
    return 2.0 * math.pi * je / (j0 * example.SPIN_RPM * example.RPM)


def test_nutation_period_of_the_paper_instrument() -> None:
    tr = synthetic(1e-4, 0.01)
    # Same formula, two routes (model inertias vs. raw dimensions): rounding only.
    assert nutation_period(tr) == pytest.approx(nutation_period_of(tr.scenario), rel=1e-14)


def test_quoted_period_matches_the_simulated_nutation() -> None:
    # The period the zoom panel quotes, 2*pi*Je/H, against the oscillation of the full
    # nonlinear solution: upward crossings of the mean of alpha_rate over 0.05 s (29
    # periods) at 20 us (86 samples a period).  The pendulum and Earth terms shift the
    # frequency by about m g l Je / H^2 = 3e-7 relative; linear interpolation of the
    # crossings adds less than that at this step.  1e-5 leaves room for both.
    tr = simulate(paper_scenario(), duration=0.05, output_step=2e-5, solver="dop853")
    x = tr.alpha_rate - tr.alpha_rate.mean()
    i = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    crossings = tr.t[i] - x[i] * (tr.t[i + 1] - tr.t[i]) / (x[i + 1] - x[i])
    measured = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    assert len(crossings) >= 25
    assert measured == pytest.approx(nutation_period(tr), rel=1e-5)


def test_zoom_resolved_and_not() -> None:
    fine = zoom_window(synthetic(1e-4, 0.05))
    period = nutation_period_of(paper_scenario())
    assert fine.resolved
    assert fine.end == pytest.approx(5 * period, rel=1e-12)
    assert "first 5 nutation periods" in fine.title and "1.72 ms" in fine.title

    coarse = zoom_window(synthetic(3e-3, 1.0))
    assert not coarse.resolved
    assert "NOT resolved" in coarse.title and "3 ms" in coarse.title

    # Just below 8 samples a period is already "not resolved".
    edge = zoom_window(synthetic(period / 7.9, 0.05))
    assert not edge.resolved


def test_figure_panels_and_titles() -> None:
    fig = trajectory_figure(synthetic(3e-3, 1.0))
    titles = [ax.get_title() for ax in fig.axes]
    assert len(titles) == 2
    assert "NOT resolved" in titles[1]
    assert "arcsec" in fig.axes[0].get_ylabel()

    fig = trajectory_figure(synthetic(1e-4, 2.0, voyage=True))
    assert len(fig.axes) == 4  # alpha/beta, zoom, ship course plus its twin for speed
    assert "course" in fig.axes[2].get_title()
    assert "NOT" not in fig.axes[1].get_title()

    failed = replace(synthetic(1e-4, 0.01), status="interrupted", t_reached=0.0123)
    assert "interrupted at t = 0.0123 s" in trajectory_figure(failed).axes[0].get_title()


def test_angle_units_follow_the_size() -> None:
    assert angle_scale(np.array([1e-6])).unit == "arcsec"
    assert angle_scale(np.array([math.radians(3.0 / 60.0)])).unit == "arcmin"
    assert angle_scale(np.array([0.0, -math.radians(5.0)])).unit == "deg"


def test_png_is_written_atomically(tmp_path: Path) -> None:
    path = plot_trajectory(synthetic(1e-4, 0.05), tmp_path / "plot.png")
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 20_000  # two labelled panels of lines, not an empty canvas
    assert [p.name for p in tmp_path.iterdir()] == ["plot.png"]


def test_bad_arguments() -> None:
    tr = synthetic(1e-4, 0.01)
    empty = replace(tr, t=tr.t[:0], alpha=tr.alpha[:0], beta=tr.beta[:0])
    with pytest.raises(InputError, match="at least one sample"):
        trajectory_figure(empty)
    with pytest.raises(InputError, match="zoom_periods must be a positive integer; got 0"):
        trajectory_figure(tr, zoom_periods=0)
