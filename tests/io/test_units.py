"""Quantities with units: conversions against hand-written SI factors, and the refusals."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gyrocompass.io import KINDS, ScenarioError, format_quantity, parse_quantity
from gyrocompass.model import InputError

KNOT = 1852.0 / 3600.0  # international nautical mile per hour, m/s (exact definition)

CONVERSIONS = [
    ("100 km/h", "speed", 100.0 * 1000.0 / 3600.0),
    ("20 kn", "speed", 20.0 * KNOT),
    ("20000 rpm", "angular_rate", 20000.0 * 2.0 * math.pi / 60.0),
    ("3 deg/s", "angular_rate", 3.0 * math.pi / 180.0),
    ("15 deg/h", "angular_rate", 15.0 * math.pi / 180.0 / 3600.0),
    ("3 rad/s", "angular_rate", 3.0),
    ("1 turn/s", "angular_rate", 2.0 * math.pi),
    ("60 deg", "angle", math.pi / 3.0),
    ("-3 deg", "angle", -3.0 * math.pi / 180.0),
    ("5 arcmin", "angle", 5.0 * math.pi / (180.0 * 60.0)),
    ("0.1 mm", "length", 1e-4),
    ("6300 km", "length", 6.3e6),
    ("1 m/s^2", "acceleration", 1.0),
    ("1 m/s**2", "acceleration", 1.0),
    ("10 min", "time", 600.0),
    ("2 h", "time", 7200.0),
    ("460 g", "mass", 0.46),
    ("7800 kg/m^3", "density", 7800.0),
    ("2.07e-4 kg m^2", "inertia", 2.07e-4),
    ("2.07e-4 kg*m^2", "inertia", 2.07e-4),
]


@pytest.mark.parametrize(("text", "kind", "si"), CONVERSIONS)
def test_conversion_to_si(text: str, kind: str, si: float) -> None:
    # pint multiplies by its own conversion factors, which may differ from the hand-written
    # product in the last bits: a few ulps, far below any physical significance.
    assert math.isclose(parse_quantity(text, kind), si, rel_tol=1e-15, abs_tol=0.0)


REFUSALS = [
    (100, "speed", "bare number 100"),
    (0.5, "angle", "bare number 0.5"),
    ("100", "speed", "no unit"),
    ("km/h", "speed", "a number followed by a unit"),
    ("100 kg", "speed", "expected a speed (length/time), got '100 kg'"),
    ("60 m", "angle", "expected an angle (deg or rad), got '60 m'"),
    ("3 rad/s", "angle", "expected an angle"),
    ("0.5 percent", "angle", "expected an angle"),
    ("333 Hz", "angular_rate", "Hz is ambiguous"),
    ("3 /s", "angular_rate", "expected an angular rate"),
    ("10 m/s/", "speed", "cannot read '10 m/s/'"),
    ("1 foo", "length", "cannot read '1 foo'"),
    ("nan m", "length", "a number followed by a unit"),
    ("1e999 m", "length", "finite"),
    (True, "length", "got True"),
    (["1 m"], "length", "got a list"),
    ({"value": 1}, "length", "got a table"),
]


@pytest.mark.parametrize(("value", "kind", "fragment"), REFUSALS)
def test_refusals_name_the_key_and_the_value(value: object, kind: str, fragment: str) -> None:
    with pytest.raises(ScenarioError) as info:
        parse_quantity(value, kind, key="a.b")
    message = str(info.value)
    assert isinstance(info.value, InputError)
    assert message.startswith("a.b: ")
    assert fragment in message
    assert "\n" not in message


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_format_then_parse_is_exact(kind: str) -> None:
    # Written with repr() in the SI unit, a float must come back bit for bit: the
    # conversion factor is exactly 1, so no rounding is allowed at all.
    rng = np.random.default_rng(20120101)
    values = [0.0, 1.0, -2.5, 0.1, 1.0 / 3.0, 2.07e-4, 6371008.7714, 1e-300, -7.3e-5]
    values += list(rng.normal(size=20) * 10.0 ** rng.integers(-12, 12, size=20))
    for x in values:
        text = format_quantity(float(x), kind)
        assert parse_quantity(text, kind) == float(x), text
