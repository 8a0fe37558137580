"""Quantities with units, read with pint and returned as SI floats.

pint lives here (and in the command line) only; everything below ``io`` sees plain SI
floats and radians.
"""

from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass
from functools import cache, lru_cache
from pathlib import Path
from typing import Any, Literal

import pint
import platformdirs

from gyrocompass.io.errors import ScenarioError

Kind = Literal[
    "angle",
    "angular_rate",
    "length",
    "speed",
    "acceleration",
    "time",
    "mass",
    "density",
    "inertia",
    "torque",
    "torque_per_angle",
    "torque_per_rate",
]


@dataclass(frozen=True)
class QuantityKind:
    """What a key holds: its dimension, SI unit, wording in errors and an example."""

    description: str
    si_unit: str
    example: str
    angular: bool = False  # must carry an angle unit (pint treats radians as dimensionless)


#: The kinds of quantity a scenario key or an option holds, by name: what each must
#: be, its SI unit and an example.
KINDS: dict[str, QuantityKind] = {
    "angle": QuantityKind("an angle (deg or rad)", "rad", "30 deg", angular=True),
    "angular_rate": QuantityKind(
        "an angular rate (rpm, rad/s, deg/s, deg/h)", "rad/s", "20000 rpm", angular=True
    ),
    "length": QuantityKind("a length", "m", "3 cm"),
    "speed": QuantityKind("a speed (length/time)", "m/s", "100 km/h"),
    "acceleration": QuantityKind("an acceleration (length/time^2)", "m/s^2", "1 m/s^2"),
    "time": QuantityKind("a duration (time)", "s", "10 min"),
    "mass": QuantityKind("a mass", "kg", "0.46 kg"),
    "density": QuantityKind("a density (mass/length^3)", "kg/m^3", "7800 kg/m^3"),
    "inertia": QuantityKind("a moment of inertia (mass*length^2)", "kg*m^2", "2.07e-4 kg m^2"),
    "torque": QuantityKind("a torque (force*length)", "N*m", "1e-6 N*m"),
    "torque_per_angle": QuantityKind(
        "a torque per radian (force*length/angle)", "N*m/rad", "4e-4 N*m/rad"
    ),
    "torque_per_rate": QuantityKind(
        "a torque per angular rate (force*length*time/angle)", "N*m*s/rad", "0.01 N*m*s/rad"
    ),
}

# A quantity is a number first, then its unit: "km/h" alone is not accepted.
_LEADING_NUMBER = re.compile(r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(\s|$|[a-zA-Z°%(])")


def pint_cache_folder() -> Path:
    """Where pint keeps its parsed definitions for this installation of pint.

    pint's own default (``cache_folder=":auto:"``, one folder per user) keys a parsed
    file by its content but stores the absolute paths of the files it includes: a
    second installation of the same pint (another virtual environment) finds those
    paths missing, and every process parsed the definitions twice.  One folder per
    pint installation avoids that."""
    where = str(Path(pint.__file__).resolve().parent)
    key = hashlib.sha256(where.encode()).hexdigest()[:16]
    return platformdirs.user_cache_path("gyrocompass", appauthor=False) / "pint" / key


@cache
def registry() -> pint.UnitRegistry:
    """The unit registry, built once per process.

    Parsing pint's definitions takes most of a second; pint keeps the parsed result in
    :func:`pint_cache_folder` and reloads it in a tenth of that.  Where that cache cannot
    be read or written the registry is parsed every time.
    """
    try:
        return pint.UnitRegistry(cache_folder=pint_cache_folder())
    except OSError:
        return pint.UnitRegistry()


def _describe(value: Any) -> str:
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return "a list"
    return repr(value)


def parse_quantity(value: Any, kind: Kind, *, key: str | None = None) -> float:
    """Read ``value`` (a string such as ``"100 km/h"``) as a quantity of ``kind``, in SI.

    Parameters
    ----------
    value
        The text: a number followed by a unit that pint knows.
    kind
        One of :data:`KINDS`; angles come back in rad, angular rates in rad/s.
    key
        The key path to name in an error.

    Returns
    -------
    float
        The magnitude in the SI unit of ``kind``.

    Raises
    ------
    ScenarioError
        A bare number (no unit), an unreadable string, or a unit of the wrong dimension.
        Frequencies in Hz are refused for angular rates: pint would read 1 Hz as 1 rad/s,
        not 2π rad/s.
    """
    spec = KINDS[kind]
    expected = f"expected {spec.description}"
    if isinstance(value, bool) or not isinstance(value, str):
        if isinstance(value, int | float) and not isinstance(value, bool):
            raise ScenarioError(
                f"{expected} with a unit, e.g. '{spec.example}'; got the bare number {value!r}",
                key=key,
            )
        raise ScenarioError(
            f"{expected} as a string with a unit, e.g. '{spec.example}'; got {_describe(value)}",
            key=key,
        )
    try:
        return _text_quantity(value, kind)
    except ScenarioError as exc:
        raise ScenarioError(exc.detail, key=key) from None


# Readings of quantity strings, kept per process: a sweep reads the same base scenario
# for every point, and pint's parser costs about half a millisecond a string.
@lru_cache(maxsize=4096)
def _text_quantity(value: str, kind: Kind) -> float:
    """:func:`parse_quantity` of a string (errors without their key)."""
    spec = KINDS[kind]
    expected = f"expected {spec.description}"
    if not _LEADING_NUMBER.match(value):
        raise ScenarioError(
            f"{expected}: a number followed by a unit, e.g. '{spec.example}'; got {value!r}"
        )
    ureg = registry()
    try:
        q: Any = ureg.Quantity(value)
    except Exception as exc:  # pint's parser raises many types (tokenize, assertion, ...)
        reason = str(exc) or type(exc).__name__
        raise ScenarioError(f"{expected}; cannot read {value!r} ({reason})") from None
    if not isinstance(q, pint.Quantity) or q.unitless:
        raise ScenarioError(
            f"{expected} with a unit, e.g. '{spec.example}'; got {value!r} (no unit)"
        )
    if spec.angular and dict(q.to_root_units().unit_items()).get("radian") != 1:
        hint = (
            " (Hz is ambiguous for a rotation: write rpm or turn/s)"
            if "hertz" in str(q.units)
            else ""
        )
        raise ScenarioError(f"{expected}, got {value!r}{hint}")
    try:
        magnitude = float(q.to(spec.si_unit).magnitude)
    except pint.DimensionalityError:
        raise ScenarioError(f"{expected}, got {value!r}") from None
    if not math.isfinite(magnitude):
        raise ScenarioError(f"{expected} that is a finite number; got {value!r}")
    return magnitude


def format_quantity(value: float, kind: Kind) -> str:
    """``value`` (SI) as a string :func:`parse_quantity` reads back to the same float."""
    return f"{value!r} {KINDS[kind].si_unit}"
