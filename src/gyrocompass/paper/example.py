"""The inputs of the paper's numerical example, and what they are taken to mean.

Levchuk & Tsidylo (2012), the example after eq. (18): a homogeneous steel cylinder,
r = 3 cm, h = 2 cm, m = 0.46 kg, spun at 20 000 rpm; pendulum offset l = 0.1 mm;
α0 = β0 = 0, course K = 30°, latitude φ = 60°, speed v = 100 km/h; ω = 7.3·10⁻⁵ rad/s,
R = 6300 km; "a base acceleration of 1 m/s²".

Decisions where the paper is silent:

* The base acceleration: the printed A1 and A3 (4.6·10⁻⁵ N·m = m·l·a0x = m·l·a0y) imply
  a0x = a0y = 1 m/s² and a0z = 0.
* g = 9.81 m/s² (the paper's "mg = 4.5 N" for m = 0.46 kg).
* No Coriolis or transport acceleration: the paper's a0 is the whole base acceleration.
"""

from __future__ import annotations

import math

from gyrocompass.model import (
    BaseMotion,
    Earth,
    Gyrocompass,
    InitialState,
    Rotor,
    Scenario,
    SimulationSettings,
)

RPM = 2.0 * math.pi / 60.0
KMH = 1.0 / 3.6

RADIUS = 0.03  # m
HEIGHT = 0.02  # m
MASS = 0.46  # kg, as printed
SPIN_RPM = 20000.0
OFFSET = 1e-4  # m
LATITUDE_DEG = 60.0
COURSE_DEG = 30.0
SPEED_KMH = 100.0
ACCELERATION = (1.0, 1.0, 0.0)  # m/s^2, east, north, up (see the module notes)
STEEL_DENSITY = 7850.0  # kg/m^3, structural steel (EN 10025), to check the printed mass


def paper_instrument() -> Gyrocompass:
    rotor = Rotor.cylinder(RADIUS, HEIGHT, SPIN_RPM * RPM, mass=MASS)
    return Gyrocompass(rotor, OFFSET)


def paper_base() -> BaseMotion:
    return BaseMotion(
        latitude=math.radians(LATITUDE_DEG),
        speed=SPEED_KMH * KMH,
        course=math.radians(COURSE_DEG),
        acceleration=ACCELERATION,
        coriolis=False,
    )


def paper_scenario(
    initial: InitialState | None = None, simulation: SimulationSettings | None = None
) -> Scenario:
    """The paper's example as a :class:`~gyrocompass.model.Scenario`.

    ``initial`` defaults to α0 = β0 = 0 with zero rates (the paper's α0 = β0 = 0; its
    initial rates are left symbolic).
    """
    return Scenario(
        instrument=paper_instrument(),
        base=paper_base(),
        earth=Earth.preset("paper"),
        initial=initial or InitialState(),
        simulation=simulation or SimulationSettings(duration=1.0),
        name="paper",
    )
