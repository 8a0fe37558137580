"""The paper's example with single inputs changed, shared by the analysis tests."""

from __future__ import annotations

import math
from dataclasses import replace

from gyrocompass import Earth, Scenario
from gyrocompass.paper import example


def scenario(
    *,
    latitude: float = example.LATITUDE_DEG,
    speed: float = example.SPEED_KMH * example.KMH,
    course: float = example.COURSE_DEG,
    acceleration: tuple[float, float, float] = (0.0, 0.0, 0.0),
    coriolis: bool = False,
    offset: float = example.OFFSET,
    je_factor: float = 1.0,
    earth: Earth | None = None,
) -> Scenario:
    """The paper's example with the given changes (angles in degrees, speed in m/s); by
    default without its base acceleration.  ``je_factor`` scales J_e with H kept."""
    sc = example.paper_scenario()
    base = replace(
        sc.base,
        latitude=math.radians(latitude),
        speed=speed,
        course=math.radians(course),
        acceleration=acceleration,
        coriolis=coriolis,
    )
    rotor = sc.instrument.rotor
    if je_factor != 1.0:
        rotor = replace(rotor, equatorial_inertia=je_factor * rotor.equatorial_inertia)
    instrument = replace(sc.instrument, rotor=rotor, offset=offset)
    return replace(sc, instrument=instrument, base=base, earth=earth or sc.earth)
