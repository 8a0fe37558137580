"""Every rejected input names the field, the rule broken and the value received."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import pytest

from gyrocompass.model import (
    BaseMotion,
    Earth,
    Gyrocompass,
    Harmonic,
    InitialState,
    InputError,
    Leg,
    Rotor,
    SimulationSettings,
)


def _rotor(**kw: Any) -> Rotor:
    args = {"axial_inertia": 2e-4, "equatorial_inertia": 1.2e-4, "spin_rate": 2000.0}
    args.update(kw)
    return Rotor(**args)


def _base(**kw: Any) -> BaseMotion:
    args: dict[str, Any] = {"latitude": 0.5}
    args.update(kw)
    return BaseMotion(**args)


# (constructor, field named, words of the rule, the rejected value as printed)
CASES: list[tuple[Callable[[], Any], str, str, str]] = [
    # Rotor
    (lambda: _rotor(axial_inertia=-1.0), "rotor.axial_inertia", "must be positive", "-1 kg m^2"),
    (lambda: _rotor(equatorial_inertia=0.0), "rotor.equatorial_inertia", "must be positive", "0"),
    (
        lambda: _rotor(axial_inertia=3e-4),
        "axial_inertia <= 2*equatorial_inertia",
        "triangle inequality",
        "J0 = 0.0003",
    ),
    (lambda: _rotor(spin_rate=0.0), "rotor.spin_rate", "must be non-zero", "got 0"),
    (lambda: _rotor(spin_rate=math.inf), "rotor.spin_rate", "finite number", "inf"),
    (lambda: _rotor(mass=-0.1), "rotor.mass", "must be positive", "-0.1 kg"),
    (lambda: _rotor(radius=0.0), "rotor.radius", "must be positive", "0 m"),
    (
        lambda: Rotor.cylinder(-0.03, 0.02, 2000.0, mass=0.46),
        "rotor.radius",
        "must be positive",
        "-0.03 m",
    ),
    (
        lambda: Rotor.cylinder(0.03, 0.0, 2000.0, mass=0.46),
        "rotor.height",
        "must be positive",
        "0 m",
    ),
    (
        lambda: Rotor.cylinder(0.03, 0.02, 2000.0),
        "exactly one of mass or density",
        "exactly one",
        "mass=None, density=None",
    ),
    (
        lambda: Rotor.cylinder(0.03, 0.02, 2000.0, mass=1.0, density=7800.0),
        "exactly one of mass or density",
        "exactly one",
        "mass=1.0, density=7800.0",
    ),
    (
        lambda: Rotor.cylinder(0.03, 0.02, 2000.0, density=-7800.0),
        "rotor.density",
        "must be positive",
        "-7800 kg/m^3",
    ),
    (lambda: _rotor(spin_rate="fast"), "rotor.spin_rate", "finite number", "'fast'"),
    # Gyrocompass
    (
        lambda: Gyrocompass(_rotor(mass=0.46), -1e-4),
        "pendulum.offset",
        "must not be negative",
        "-0.0001 m",
    ),
    (lambda: Gyrocompass(_rotor(mass=0.46), math.nan), "pendulum.offset", "finite number", "nan"),
    (lambda: Gyrocompass(_rotor(), 1e-4), "pendulum.mass", "is required", "got none"),
    (
        lambda: Gyrocompass(_rotor(), 1e-4, pendulum_mass=0.0),
        "pendulum.mass",
        "must be positive",
        "0 kg",
    ),
    # Earth
    (
        lambda: Earth(rate=math.nan, radius=6.4e6, gravity=9.8),
        "earth.rate",
        "must be a finite number",
        "nan",
    ),
    (
        lambda: Earth(rate=7e-5, radius=-1.0, gravity=9.8),
        "earth.radius",
        "must be positive",
        "-1 m",
    ),
    (
        lambda: Earth(rate=7e-5, radius=6.4e6, gravity=math.inf),
        "earth.gravity",
        "finite number",
        "inf",
    ),
    (lambda: Earth.preset("mars"), "earth.preset", "must be one of paper, wgs84", "'mars'"),
    # Harmonic
    (
        lambda: Harmonic("roll", 0.1, 5.0),
        "harmonic.axis",
        "must be one of surge, sway, heave",
        "'roll'",
    ),
    (lambda: Harmonic("heave", math.nan, 5.0), "harmonic.amplitude", "finite number", "nan"),
    (lambda: Harmonic("heave", 0.1, 0.0), "harmonic.period", "must be positive", "0 s"),
    (lambda: Harmonic("heave", 0.1, 5.0, math.inf), "harmonic.phase", "finite number", "inf"),
    # Leg
    (lambda: Leg.steady(-5.0), "leg.duration", "must be positive", "-5 s"),
    (lambda: Leg("steady"), "leg.duration", "is required", "got none"),
    (lambda: Leg.turn(math.nan, 0.01), "leg.course", "finite number", "nan"),
    (lambda: Leg.turn(1.0, 0.0), "leg.turn_rate", "must be positive", "0 rad/s"),
    (lambda: Leg("turn", course=1.0), "leg.turn_rate", "is required", "got none"),
    (lambda: Leg.speed_change(-1.0, 0.1), "leg.speed", "must not be negative", "-1 m/s"),
    (lambda: Leg.speed_change(5.0, 0.0), "leg.acceleration", "must be positive", "0 m/s^2"),
    (
        lambda: Leg("drift", duration=1.0),
        "leg.kind",
        "must be one of steady, turn, speed",
        "'drift'",
    ),
    # BaseMotion
    (
        lambda: _base(latitude=math.radians(89.5)),
        "base.latitude",
        "|latitude| < 89 deg",
        "89.5 deg",
    ),
    (
        lambda: _base(latitude=-math.radians(89.0)),
        "base.latitude",
        "|latitude| < 89 deg",
        "-89 deg",
    ),
    (lambda: _base(latitude=math.nan), "base.latitude", "finite number", "nan"),
    (lambda: _base(speed=-3.0), "base.speed", "must not be negative", "-3 m/s"),
    (lambda: _base(course=math.inf), "base.course", "finite number", "inf"),
    (lambda: _base(acceleration=(1.0, 2.0)), "base.acceleration", "3 components", "got 2"),
    (
        lambda: _base(acceleration=(1.0, math.nan, 0.0)),
        "base.acceleration[1]",
        "finite number",
        "nan",
    ),
    # InitialState
    (lambda: InitialState(beta=math.radians(80.0)), "initial.beta", "|beta| < 80 deg", "80 deg"),
    (lambda: InitialState(alpha_rate=math.inf), "initial.alpha_rate", "finite number", "inf"),
    (lambda: InitialState(alpha=None), "initial.alpha", "finite number", "None"),  # type: ignore[arg-type]
    # SimulationSettings
    (lambda: SimulationSettings(duration=0.0), "simulation.duration", "must be positive", "0 s"),
    (
        lambda: SimulationSettings(duration=1.0, output_step=-0.1),
        "simulation.output_step",
        "must be positive",
        "-0.1 s",
    ),
    (
        lambda: SimulationSettings(duration=1.0, output_step=2.0),
        "simulation.output_step",
        "must not exceed simulation.duration",
        "2 s > 1 s",
    ),
    (
        lambda: SimulationSettings(solver="euler"),
        "simulation.solver",
        "must be one of taylor, dop853, radau",
        "'euler'",
    ),
    (
        lambda: SimulationSettings(tolerance=1e-18),
        "simulation.tolerance",
        "must lie in [1e-16, 1e-3]",
        "1e-18",
    ),
    (
        lambda: SimulationSettings(tolerance=0.01),
        "simulation.tolerance",
        "must lie in [1e-16, 1e-3]",
        "0.01",
    ),
    (
        lambda: SimulationSettings(tolerance=-1e-10),
        "simulation.tolerance",
        "must be positive",
        "-1e-10",
    ),
]


@pytest.mark.parametrize(("build", "field", "rule", "value"), CASES, ids=[c[1] for c in CASES])
def test_error_names_field_rule_and_value(
    build: Callable[[], Any], field: str, rule: str, value: str
) -> None:
    with pytest.raises(InputError) as info:
        build()
    message = str(info.value)
    assert field in message
    assert rule in message
    assert value in message
    # The value is the one received, after "got".
    assert message.index("got") < message.rindex(value.split()[-1])


def test_input_error_is_a_value_error() -> None:
    """Callers that catch ValueError also catch bad physical inputs."""
    assert issubclass(InputError, ValueError)


def test_valid_inputs_are_kept_as_floats() -> None:
    r = _rotor(axial_inertia=2, equatorial_inertia=1, spin_rate=-3)
    assert isinstance(r.axial_inertia, float) and r.spin_rate == -3.0
    s = InitialState(alpha=1, beta=0)
    assert s.as_tuple() == (1.0, 0.0, 0.0, 0.0) and isinstance(s.alpha, float)
    b = _base(acceleration=[1, 2, 3], legs=[Leg.steady(1.0)])
    assert b.acceleration == (1.0, 2.0, 3.0) and isinstance(b.legs, tuple)
    # A turn rate or acceleration is a magnitude: its sign is the leg's direction.
    assert Leg.turn(1.0, -0.02).turn_rate == 0.02
    assert Leg.speed_change(5.0, -0.1).acceleration == 0.1


def test_frozen() -> None:
    s = SimulationSettings()
    with pytest.raises(AttributeError):
        s.duration = 2.0  # type: ignore[misc]


def test_speed_near_the_earths_surface_speed_warns() -> None:
    """Legal but doubtful: at v ≥ ωR cos φ the north-seeking rate ω0y can vanish."""
    from gyrocompass.model import Scenario

    earth = Earth.preset("wgs84")
    surface = earth.rate * earth.radius * math.cos(1.2)
    inst = Gyrocompass(_rotor(mass=0.46), 1e-4)
    with pytest.warns(UserWarning, match=r"base.speed reaches .* not below the Earth's surface"):
        Scenario(inst, _base(latitude=1.2, speed=surface * 1.01), earth)
    with pytest.warns(UserWarning, match="base.speed reaches"):
        Scenario(inst, _base(latitude=1.2, legs=(Leg.speed_change(surface, 1.0),)), earth)
