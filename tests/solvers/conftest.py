"""Scenarios shared by the solver tests (the paper's example itself is in the suite's
top-level conftest)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from gyrocompass.model import Earth, Harmonic, InitialState, Leg, Scenario
from gyrocompass.paper.example import paper_base, paper_instrument


@pytest.fixture
def voyage_scenario() -> Scenario:
    """A short voyage that uses the 7-state system: the paper's instrument and start of
    the voyage, then a turn, a speed change, latitude following the track and a heave
    harmonic, with the Coriolis term on."""
    start = paper_base()
    base = replace(
        start,
        legs=(
            Leg.steady(0.01),
            Leg.turn(course=start.course + 0.002, turn_rate=0.1),
            Leg.speed_change(speed=start.speed + 0.1, acceleration=5.0),
        ),
        harmonics=(Harmonic("heave", 0.5, 0.013, 0.3),),
        follow_latitude=True,
        coriolis=True,
    )
    return Scenario(
        paper_instrument(),
        base,
        Earth.preset("wgs84"),
        InitialState(alpha=1e-3, beta=-2e-4, alpha_rate=0.01),
        name="short voyage",
    )
