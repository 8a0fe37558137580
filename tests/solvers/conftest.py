"""Scenarios shared by the solver tests."""

from __future__ import annotations

import math

import pytest

from gyrocompass.model import (
    BaseMotion,
    Earth,
    Gyrocompass,
    Harmonic,
    InitialState,
    Leg,
    Rotor,
    Scenario,
)

RPM = 2.0 * math.pi / 60.0


def paper_instrument() -> Gyrocompass:
    """The paper's rotor: steel cylinder r = 3 cm, h = 2 cm, 0.46 kg, 20000 rpm; l = 0.1 mm."""
    return Gyrocompass(Rotor.cylinder(0.03, 0.02, 20000.0 * RPM, mass=0.46), 1e-4)


def paper_base() -> BaseMotion:
    """φ = 60°, K = 30°, v = 100 km/h, a = (1, 1, 0) m/s², no Coriolis term (as the paper)."""
    return BaseMotion(
        latitude=math.radians(60.0),
        speed=100.0 / 3.6,
        course=math.radians(30.0),
        acceleration=(1.0, 1.0, 0.0),
        coriolis=False,
    )


@pytest.fixture
def paper_scenario() -> Scenario:
    """The paper's example with the nutation excited by an initial rate α̇ = 0.01 rad/s."""
    return Scenario(
        paper_instrument(),
        paper_base(),
        Earth.preset("paper"),
        InitialState(alpha_rate=0.01),
        name="paper, nutation excited",
    )


@pytest.fixture
def voyage_scenario() -> Scenario:
    """A short voyage that uses the 7-state system: a turn, a speed change, latitude
    following the track and a heave harmonic, with the Coriolis term on."""
    base = BaseMotion(
        latitude=math.radians(60.0),
        speed=100.0 / 3.6,
        course=math.radians(30.0),
        acceleration=(1.0, 1.0, 0.0),
        legs=(
            Leg.steady(0.01),
            Leg.turn(course=math.radians(30.0) + 0.002, turn_rate=0.1),
            Leg.speed_change(speed=100.0 / 3.6 + 0.1, acceleration=5.0),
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
