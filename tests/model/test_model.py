"""The model's derived quantities against independent computations."""

from __future__ import annotations

import math

import pytest
from scipy.integrate import tplquad

from gyrocompass.model import BaseMotion, Earth, Gyrocompass, Leg, Rotor, SimulationSettings


def test_cylinder_inertias_by_integration() -> None:
    """J0 and Je of a homogeneous cylinder against a numerical volume integral."""
    r, h, m = 0.03, 0.02, 0.46
    rho = m / (math.pi * r * r * h)
    # Cylindrical coordinates (radius s, angle t, height z about the centre); axis along y
    # is the spin axis, so the axial inertia integrates s², a diameter (x) s² sin² t + z².
    bounds = (-h / 2, h / 2, 0.0, 2.0 * math.pi, 0.0, r)
    j0, _ = tplquad(lambda s, t, z: rho * s**3, *bounds)
    je, _ = tplquad(lambda s, t, z: rho * s * ((s * math.sin(t)) ** 2 + z * z), *bounds)
    rotor = Rotor.cylinder(r, h, 2000.0, mass=m)
    # Smooth integrands on a box: quadrature to ~1e-12 relative.
    assert rotor.axial_inertia == pytest.approx(j0, rel=1e-10)
    assert rotor.equatorial_inertia == pytest.approx(je, rel=1e-10)
    by_density = Rotor.cylinder(r, h, 2000.0, density=rho)
    assert by_density.mass == pytest.approx(m, rel=1e-15)


def test_rotor_and_pendulum_quantities() -> None:
    rotor = Rotor.cylinder(0.03, 0.02, 2000.0, mass=0.46)
    assert rotor.angular_momentum == pytest.approx(rotor.axial_inertia * 2000.0, rel=1e-15)
    assert rotor.rim_speed == pytest.approx(60.0, rel=1e-15)
    assert rotor.rim_acceleration == pytest.approx(2000.0**2 * 0.03, rel=1e-15)
    assert Rotor(2e-4, 1.2e-4, 2000.0).rim_speed is None
    inst = Gyrocompass(rotor, 1e-4)
    assert inst.mass == 0.46  # defaults to the rotor's mass
    assert inst.pendulosity == pytest.approx(0.46e-4, rel=1e-15)
    assert Gyrocompass(rotor, 1e-4, pendulum_mass=2.0).pendulosity == pytest.approx(2e-4)
    # An axisymmetric disc of zero thickness is the limit J0 = 2 Je, accepted.
    Rotor(2.0, 1.0, 1.0)


def test_wgs84_rate_is_one_turn_per_sidereal_day() -> None:
    sidereal_day = 86164.0905  # s (IERS)
    # WGS-84 defines 7.292115e-5 rad/s, the mean rate rounded to 7 digits: 1.2e-7 off.
    assert Earth.preset("wgs84").rate == pytest.approx(2.0 * math.pi / sidereal_day, rel=1e-6)


def test_segments_of_a_voyage() -> None:
    """A turn goes the shorter way; durations follow from the rates."""
    base = BaseMotion(
        latitude=0.5,
        speed=10.0,
        course=math.radians(350.0),
        legs=(
            Leg.turn(course=math.radians(10.0), turn_rate=0.01),  # +20 deg, not -340
            Leg.steady(30.0),
            Leg.speed_change(speed=4.0, acceleration=0.5),  # slowing: 12 s
            Leg.turn(course=math.radians(10.0), turn_rate=0.02),  # already there: no segment
        ),
    )
    segs = base.segments(1000.0)
    turn = math.radians(20.0) / 0.01
    assert [s.start for s in segs] == pytest.approx([0.0, turn, turn + 30.0, turn + 42.0])
    assert segs[0].course_rate == pytest.approx(0.01) and segs[0].speed_rate == 0.0
    assert segs[2].speed_rate == pytest.approx(-0.5)
    assert segs[-1].end == 1000.0 and segs[-1].course_rate == 0.0
    # Cut short by the end of the run.
    short = base.segments(50.0)
    assert short[-1].end == 50.0 and len(short) == 2


def test_default_output_step() -> None:
    assert SimulationSettings(duration=1.0).step() == 1e-4
    assert SimulationSettings(duration=3600.0).step() == pytest.approx(0.036)
    assert SimulationSettings(duration=3600.0, output_step=1.0).step() == 1.0
