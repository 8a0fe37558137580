"""The axes of a sweep file: a grid of listed or spaced values, or a seeded random range.

Each axis varies one key of the base scenario's file table, addressed by its path
(``base.legs[1].rate``, :func:`set_key`); a range's ends carry the unit the sweep file
gave (:class:`GridAxis`, :class:`RandomAxis`).  :mod:`gyrocompass.sweep.spec` reads the
whole sweep file.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from gyrocompass.io import ScenarioError
from gyrocompass.io.units import registry
from gyrocompass.sweep.limits import MAX_AXIS_VALUES
from gyrocompass.sweep.outputs import DType, Value

Distribution = Literal["uniform", "normal", "log-uniform"]
DISTRIBUTIONS: tuple[Distribution, ...] = ("uniform", "normal", "log-uniform")
GRID_KEYS = ("values", "start", "stop", "num", "scale")
RANDOM_KEYS = ("distribution", "low", "high", "mean", "std")
_SEGMENT = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)")

Path_ = tuple[str | int, ...]


def _key_path(key: str, where: str) -> Path_:
    """``"base.legs[1].rate"`` → ``("base", "legs", 1, "rate")``."""
    parts: list[str | int] = []
    for segment in key.split("."):
        match = _SEGMENT.fullmatch(segment)
        if match is None:
            raise ScenarioError(
                f"expected a scenario-file key such as base.latitude or base.legs[1].rate; "
                f"got {key!r}",
                key=where,
            )
        parts.append(match.group(1))
        parts.extend(int(i) for i in re.findall(r"\d+", match.group(2)))
    return tuple(parts)


def set_key(table: dict[str, Any], path: Path_, value: Any, key: str) -> None:
    """Put ``value`` at ``path`` in a scenario table, creating missing tables."""
    node: Any = table
    for depth, part in enumerate(path):
        last = depth == len(path) - 1
        here = ".".join(str(p) for p in path[:depth]) or "the scenario"
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                size = len(node) if isinstance(node, list) else 0
                raise ScenarioError(
                    f"index [{part}] is out of range: {here} of the base scenario has "
                    f"{size} entries",
                    key=key,
                )
        elif not isinstance(node, dict):
            raise ScenarioError(f"{here} is not a table in the base scenario", key=key)
        elif not last and part not in node:
            node[part] = {}
        if last:
            current = node[part] if isinstance(part, int) or part in node else None
            if isinstance(current, dict) or (
                isinstance(current, list) and current and isinstance(current[0], dict)
            ):
                raise ScenarioError(
                    "names a table of the scenario, not a value; address one of its keys",
                    key=key,
                )
            node[part] = value
        else:
            node = node[part]


def _quantity(text: str, where: str) -> tuple[float, str]:
    """A number with a unit → (magnitude, pint's unit name); a unitless string is an error."""
    try:
        q: Any = registry().Quantity(text)
    except Exception as exc:  # pint's parser raises many types
        raise ScenarioError(f"cannot read {text!r} as a quantity ({exc})", key=where) from None
    if not hasattr(q, "units") or q.unitless:
        raise ScenarioError(
            f"expected a number with a unit, e.g. '30 deg', or a plain number; got {text!r}",
            key=where,
        )
    return float(q.magnitude), str(q.units)


def _si(unit: str) -> tuple[float, str]:
    """Factor to SI (pint's base units, radians for angles) and the SI unit's symbol."""
    if not unit:
        return 1.0, ""
    q: Any = registry().Quantity(1.0, unit).to_base_units()
    return float(q.magnitude), f"{q.units:~C}"


def _convert(magnitude: float, unit: str, to: str, where: str) -> float:
    if unit == to:
        return magnitude
    try:
        return float(registry().Quantity(magnitude, unit).to(to).magnitude)
    except Exception:
        raise ScenarioError(f"expected a value in units of {to}; got {unit}", key=where) from None


def _scalar(value: Any, where: str) -> tuple[float, str]:
    """A range's end: a quantity string or a plain number → (magnitude, unit or "")."""
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise ScenarioError(
            f"expected a quantity such as '30 deg' or a plain number; got {value!r}", key=where
        )
    if isinstance(value, str):
        return _quantity(value, where)
    if not math.isfinite(value):
        raise ScenarioError(f"expected a finite number; got {value!r}", key=where)
    return float(value), ""


def _pair(spec: Mapping[str, Any], a: str, b: str, where: str) -> tuple[float, float, str]:
    """Two ends of a range in the unit of the first."""
    for name in (a, b):
        if name not in spec:
            raise ScenarioError("required key is missing", key=f"{where}.{name}")
    x, unit = _scalar(spec[a], f"{where}.{a}")
    y, unit_b = _scalar(spec[b], f"{where}.{b}")
    if bool(unit) != bool(unit_b):
        raise ScenarioError(
            f"{a} and {b} must both carry a unit or both be plain numbers; "
            f"got {spec[a]!r} and {spec[b]!r}",
            key=where,
        )
    return x, _convert(y, unit_b, unit, f"{where}.{b}"), unit


def refuse_unknown(spec: Mapping[str, Any], allowed: Sequence[str], where: str) -> None:
    for name in spec:
        if name not in allowed:
            raise ScenarioError(
                f"unknown key {name!r}; expected one of: {', '.join(allowed)}",
                key=f"{where}.{name}" if where else name,
            )


@dataclass(frozen=True)
class GridAxis:
    """One key stepped over a list of values.

    ``overrides`` are the values put into the scenario table (as the sweep file wrote
    them, or ``"<number> <unit>"`` for a range); ``columns`` the same values in SI for
    the results table, in ``unit``.
    """

    key: str
    path: Path_
    overrides: tuple[Any, ...]
    columns: tuple[Value, ...]
    unit: str
    dtype: DType


@dataclass(frozen=True)
class RandomAxis:
    """One key drawn from a distribution: ``a, b`` are (low, high) or (mean, std) in
    ``file_unit`` (``""`` for a plain number); the column is in ``unit`` (SI)."""

    key: str
    path: Path_
    distribution: Distribution
    a: float
    b: float
    file_unit: str
    unit: str
    factor: float

    def draw(self, rng: np.random.Generator) -> float:
        if self.distribution == "uniform":
            return float(rng.uniform(self.a, self.b))
        if self.distribution == "normal":
            return float(rng.normal(self.a, self.b))
        return float(
            math.copysign(
                math.exp(rng.uniform(math.log(abs(self.a)), math.log(abs(self.b)))), self.a
            )
        )

    def override(self, magnitude: float) -> Any:
        return f"{magnitude!r} {self.file_unit}" if self.file_unit else magnitude

    def ends(self) -> tuple[float, ...]:
        """Values at which the loader checks this axis before the sweep starts."""
        return (self.a,) if self.distribution == "normal" else (self.a, self.b)


def grid_axis(key: str, spec: Any, where: str) -> GridAxis:
    path = _key_path(key, where)
    if isinstance(spec, list):
        spec = {"values": spec}
    if not isinstance(spec, Mapping):
        raise ScenarioError(
            f"expected a list of values or a table {{start, stop, num}}; got {spec!r}", key=where
        )
    refuse_unknown(spec, GRID_KEYS, where)
    if "values" in spec:
        if set(spec) != {"values"}:
            raise ScenarioError("give either values or start, stop and num, not both", key=where)
        return _listed(key, path, spec["values"], where)
    num = spec.get("num")
    if isinstance(num, bool) or not isinstance(num, int) or num < 1:
        raise ScenarioError(
            f"expected a whole number of points, at least 1; got {num!r}", key=f"{where}.num"
        )
    if num > MAX_AXIS_VALUES:  # before the values are made
        raise ScenarioError(
            f"expected at most the {MAX_AXIS_VALUES:,} values a grid axis may have; got {num:,}",
            key=f"{where}.num",
        )
    start, stop, unit = _pair(spec, "start", "stop", where)
    scale = spec.get("scale", "linear")
    if scale == "linear":
        mags = np.linspace(start, stop, num)
    elif scale == "log":
        if start == 0.0 or stop == 0.0 or (start < 0.0) != (stop < 0.0):
            raise ScenarioError(
                f"a log scale needs start and stop of one sign, not zero; got {start!r} and "
                f"{stop!r}",
                key=where,
            )
        mags = np.geomspace(start, stop, num)
    else:
        raise ScenarioError(f"expected 'linear' or 'log'; got {scale!r}", key=f"{where}.scale")
    factor, si_unit = _si(unit)
    values = [float(m) for m in mags]
    return GridAxis(
        key,
        path,
        tuple(f"{m!r} {unit}" if unit else m for m in values),
        tuple(m * factor for m in values),
        si_unit,
        "float64",
    )


def _listed(key: str, path: Path_, values: Any, where: str) -> GridAxis:
    """A grid given value by value: quantities, plain numbers, flags or names."""
    if not isinstance(values, list):
        raise ScenarioError(f"expected a list of values; got {values!r}", key=f"{where}.values")
    if not values:
        raise ScenarioError("expected at least one value; got an empty list", key=where)
    kinds = {type(v) for v in values}
    if kinds <= {int, float}:
        return GridAxis(key, path, tuple(values), tuple(float(v) for v in values), "", "float64")
    if kinds == {bool}:
        return GridAxis(key, path, tuple(values), tuple(values), "", "bool")
    if kinds != {str}:
        raise ScenarioError(
            "expected values of one kind (all quantities, numbers, flags or names); "
            f"got {values!r}",
            key=where,
        )
    looks_numeric = [bool(re.match(r"\s*[-+]?(\d|\.\d)", v)) for v in values]
    if not any(looks_numeric):  # names, such as simulation.solver
        return GridAxis(key, path, tuple(values), tuple(values), "", "string")
    columns: list[Value] = []
    units: set[str] = set()
    for i, text in enumerate(values):
        magnitude, unit = _quantity(text, f"{where}[{i}]")
        factor, si_unit = _si(unit)
        columns.append(magnitude * factor)
        units.add(si_unit)
    if len(units) != 1:
        raise ScenarioError(
            f"expected values of one dimension; got units of {', '.join(sorted(units))}", key=where
        )
    return GridAxis(key, path, tuple(values), tuple(columns), units.pop(), "float64")


def random_axis(key: str, spec: Any, where: str) -> RandomAxis:
    path = _key_path(key, where)
    if not isinstance(spec, Mapping):
        raise ScenarioError(
            "expected a table such as {distribution = 'uniform', low = '1 mm', high = '2 mm'}; "
            f"got {spec!r}",
            key=where,
        )
    refuse_unknown(spec, RANDOM_KEYS, where)
    dist = spec.get("distribution")
    if dist not in DISTRIBUTIONS:
        raise ScenarioError(
            f"expected one of {', '.join(DISTRIBUTIONS)}; got {dist!r}", key=f"{where}.distribution"
        )
    names = ("mean", "std") if dist == "normal" else ("low", "high")
    extra = [k for k in spec if k not in ("distribution", *names)]
    if extra:
        raise ScenarioError(
            f"a {dist} distribution takes {names[0]} and {names[1]}; got {extra[0]!r}",
            key=f"{where}.{extra[0]}",
        )
    a, b, unit = _pair(spec, *names, where)
    if dist == "normal" and not b >= 0.0:
        raise ScenarioError(f"std must not be negative; got {spec['std']!r}", key=f"{where}.std")
    if dist != "normal" and not a < b:
        raise ScenarioError(
            f"low must be below high; got {spec['low']!r} and {spec['high']!r}", key=where
        )
    if dist == "log-uniform" and not a * b > 0.0:
        raise ScenarioError(
            f"a log-uniform range must not contain zero; got {spec['low']!r} to {spec['high']!r}",
            key=where,
        )
    factor, si_unit = _si(unit)
    return RandomAxis(key, path, dist, a, b, unit, si_unit, factor)


def flatten(table: Any, spec_keys: Sequence[str], prefix: str, section: str) -> dict[str, Any]:
    """``[grid] base.latitude = [...]`` parses as nested tables: back to dotted keys."""
    if not isinstance(table, Mapping):
        raise ScenarioError(f"expected a table [{section}]; got {table!r}", key=section)
    out: dict[str, Any] = {}
    for name, value in table.items():
        key = f"{prefix}.{name}" if prefix else name
        nested = isinstance(value, Mapping) and not any(k in value for k in spec_keys)
        if nested and value:
            out.update(flatten(value, spec_keys, key, section))
        else:
            out[key] = value
    return out
