"""Sweep files: a base scenario, a grid and/or a seeded random sample over its keys, and
the outputs to collect (see docs/sweeps.md).

A sweep point is the base scenario's file table with some values replaced, read by the
same loader as a scenario file (:func:`gyrocompass.io.parse_scenario`): a key is
addressed by its path in the scenario file (``rotor.spin``, ``base.latitude``,
``base.legs[1].rate``), and whatever that loader accepts or rejects, a sweep does too.
Values drawn from a range are written back as ``"<number> <unit>"`` in the unit the
sweep file gave, so the loader checks their dimension; the results table holds every
input in SI.

Reading is strict and happens before any work: an unknown key, a range without a unit
where the key needs one, an empty grid or a value the model rejects at an end of its
range is one :class:`~gyrocompass.io.ScenarioError` line naming the sweep file and the
key.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np

from gyrocompass.io import ScenarioError, parse_scenario
from gyrocompass.io.files import parse_toml, read_file
from gyrocompass.io.scenario import check_name
from gyrocompass.io.units import registry
from gyrocompass.model import InputError, Scenario
from gyrocompass.sweep.limits import MAX_AXIS_VALUES, check_size, is_run_setting
from gyrocompass.sweep.outputs import DType, Selection, Value, select

Distribution = Literal["uniform", "normal", "log-uniform"]
DISTRIBUTIONS: tuple[Distribution, ...] = ("uniform", "normal", "log-uniform")
_GRID_KEYS = ("values", "start", "stop", "num", "scale")
_RANDOM_KEYS = ("distribution", "low", "high", "mean", "std")
_TOP_KEYS = ("name", "scenario", "outputs", "grid", "random", "samples", "seed", "chunk")
DEFAULT_CHUNK = 16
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


def _set(table: dict[str, Any], path: Path_, value: Any, key: str) -> None:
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


def _unknown(spec: Mapping[str, Any], allowed: Sequence[str], where: str) -> None:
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


def _grid_axis(key: str, spec: Any, where: str) -> GridAxis:
    path = _key_path(key, where)
    if isinstance(spec, list):
        spec = {"values": spec}
    if not isinstance(spec, Mapping):
        raise ScenarioError(
            f"expected a list of values or a table {{start, stop, num}}; got {spec!r}", key=where
        )
    _unknown(spec, _GRID_KEYS, where)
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


def _random_axis(key: str, spec: Any, where: str) -> RandomAxis:
    path = _key_path(key, where)
    if not isinstance(spec, Mapping):
        raise ScenarioError(
            "expected a table such as {distribution = 'uniform', low = '1 mm', high = '2 mm'}; "
            f"got {spec!r}",
            key=where,
        )
    _unknown(spec, _RANDOM_KEYS, where)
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


def _flatten(table: Any, spec_keys: Sequence[str], prefix: str, section: str) -> dict[str, Any]:
    """``[grid] base.latitude = [...]`` parses as nested tables: back to dotted keys."""
    if not isinstance(table, Mapping):
        raise ScenarioError(f"expected a table [{section}]; got {table!r}", key=section)
    out: dict[str, Any] = {}
    for name, value in table.items():
        key = f"{prefix}.{name}" if prefix else name
        nested = isinstance(value, Mapping) and not any(k in value for k in spec_keys)
        if nested and value:
            out.update(_flatten(value, spec_keys, key, section))
        else:
            out[key] = value
    return out


@dataclass(frozen=True)
class Sweep:
    """A validated sweep: the base scenario table, its axes, the outputs to collect.

    Point ``i`` (``0 <= i < n_points``) is grid point ``i // samples`` (the last grid
    axis varying fastest) with random draw ``i % samples``; the draws of point ``i``
    come from ``numpy.random.default_rng([seed, i])``, so a point is the same whichever
    process computes it and however the sweep is split into chunks.

    Attributes
    ----------
    name
        Name of the sweep (the file's stem by default).
    source
        The sweep file, named in error messages.
    base
        The base scenario as a parsed scenario file (quantities as strings with units).
    grid, random
        The axes.
    samples
        Random draws per grid point (1 without a [random] table).
    seed
        Seed of the random draws.
    outputs
        The outputs to collect.
    chunk
        Scenarios per task (one Parquet part per chunk).
    """

    name: str
    source: str
    base: Mapping[str, Any]
    grid: tuple[GridAxis, ...]
    random: tuple[RandomAxis, ...]
    samples: int
    seed: int
    outputs: Selection
    chunk: int = DEFAULT_CHUNK

    @property
    def shape(self) -> tuple[int, ...]:
        """Points along each grid axis."""
        return tuple(len(axis.overrides) for axis in self.grid)

    @property
    def n_points(self) -> int:
        return math.prod(self.shape) * self.samples

    @property
    def n_chunks(self) -> int:
        return -(-self.n_points // self.chunk)

    def chunk_range(self, chunk: int) -> range:
        return range(chunk * self.chunk, min((chunk + 1) * self.chunk, self.n_points))

    def point(self, index: int) -> tuple[dict[str, Any], dict[str, Value]]:
        """The overrides of point ``index`` (scenario-file key → file value) and its
        inputs in SI (key → value)."""
        g, _ = divmod(index, self.samples)
        overrides: dict[str, Any] = {}
        inputs: dict[str, Value] = {}
        for axis, j in zip(self.grid, np.unravel_index(g, self.shape), strict=True):
            overrides[axis.key] = axis.overrides[int(j)]
            inputs[axis.key] = axis.columns[int(j)]
        if self.random:
            rng = np.random.default_rng([self.seed, index])
            for r in self.random:
                m = r.draw(rng)
                overrides[r.key] = r.override(m)
                inputs[r.key] = m * r.factor
        return overrides, inputs

    def table(self, overrides: Mapping[str, Any]) -> dict[str, Any]:
        """The base scenario's file table with ``overrides`` put in."""
        axes: list[GridAxis | RandomAxis] = [*self.grid, *self.random]
        paths = {a.key: a.path for a in axes}
        table = copy.deepcopy(dict(self.base))
        for key, value in overrides.items():
            _set(table, paths[key], value, key)
        return table

    def scenario(self, index: int) -> Scenario:
        """Point ``index`` as a validated scenario named ``"<sweep>[<index>]"`` (the
        loader's errors as they are)."""
        overrides, _ = self.point(index)
        table = self.table(overrides)
        table["name"] = f"{self.name}[{index}]"
        return parse_scenario(table)

    def fingerprint(self) -> str:
        """A digest of everything that decides the results (a resumed sweep must match)."""
        text = json.dumps(
            {
                "base": self.base,
                "grid": [[a.key, list(a.overrides)] for a in self.grid],
                "random": [[r.key, r.distribution, r.a, r.b, r.file_unit] for r in self.random],
                "samples": self.samples,
                "seed": self.seed,
                "outputs": self.outputs.names(),
                "chunk": self.chunk,
            },
            sort_keys=True,
            default=str,
        )
        return hashlib.sha256(text.encode()).hexdigest()

    def inputs(self) -> list[tuple[str, str, DType, str]]:
        """``(column, SI unit, type, "grid" or "random")`` of every input."""
        grid = [(a.key, a.unit, a.dtype, "grid") for a in self.grid]
        return [*grid, *((r.key, r.unit, "float64", "random") for r in self.random)]


def _integer(data: Mapping[str, Any], key: str, default: int | None, least: int) -> int:
    value = data.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise ScenarioError(f"expected a whole number of at least {least}; got {value!r}", key=key)
    return value


def _base_table(data: Mapping[str, Any], folder: Path | None) -> tuple[dict[str, Any], str]:
    """The base scenario's table and the name of where it came from."""
    ref = data.get("scenario")
    if isinstance(ref, Mapping):
        return dict(ref), "scenario"
    if not isinstance(ref, str):
        raise ScenarioError(
            f"expected the path of a scenario file, or an inline [scenario] table; got {ref!r}"
            if ref is not None
            else "required key is missing",
            key="scenario",
        )
    path = Path(ref) if folder is None or Path(ref).is_absolute() else folder / ref
    try:
        table = parse_toml(read_file(path))
    except ScenarioError as exc:
        raise exc.with_source(str(path)) from None
    table.setdefault("name", path.stem)
    return table, str(path)


Check = Callable[[Scenario], None]


def _check_base(sweep: Sweep, source: str, checks: Sequence[Check]) -> None:
    """The outputs' checks of the base scenario as it is: a run setting out of reach
    that no axis of the sweep varies is the base file's (its key named there)."""
    varied = {a.key for a in sweep.grid} | {r.key for r in sweep.random}
    scenario = parse_scenario(sweep.table({}))
    for check in checks:
        try:
            check(scenario)
        except ScenarioError as exc:
            if not is_run_setting(exc.key) or exc.key in varied:
                continue
            if source == "scenario":  # inline: a key of the sweep file
                raise ScenarioError(exc.detail, key=f"scenario.{exc.key}") from None
            raise ScenarioError(exc.detail, key=exc.key, source=source) from None


def _check(sweep: Sweep, axis: str, section: str, value: Any, checks: Sequence[Check]) -> None:
    """The base with one value put in, read by the scenario loader and checked by the
    outputs' checks (a run out of reach because of its settings)."""
    key = f"{section}.{axis}"
    varied = {a.key for a in sweep.grid} | {r.key for r in sweep.random}
    try:
        scenario = parse_scenario(sweep.table({axis: value}))
        for check in checks:
            try:
                check(scenario)
            except ScenarioError as exc:
                # A physical value out of reach is the error of the points that have
                # it (their rows say why); a run setting makes every point unbounded,
                # unless another axis sets it at every point.
                if is_run_setting(exc.key) and (exc.key == axis or exc.key not in varied):
                    raise
    except InputError as exc:
        if isinstance(exc, ScenarioError):
            detail = exc.detail if exc.key in (axis, None) else f"{exc.key}: {exc.detail}"
        else:
            detail = str(exc)
        shown = str(value)
        detail = detail if shown in detail else f"{detail} (at the value {value!r})"
        raise ScenarioError(detail, key=key) from None


def parse_sweep(
    data: str | Mapping[str, Any],
    *,
    source: str | None = None,
    folder: str | Path | None = None,
    default_name: str = "sweep",
    chunk: int | None = None,
) -> Sweep:
    """Read a sweep from TOML text or a parsed table, checking it before any work.

    Parameters
    ----------
    data
        TOML text or a mapping shaped like a parsed sweep file.
    source
        Where it came from, put in front of every error message.
    folder
        Directory a relative ``scenario = "..."`` path is taken from (default: the
        current directory).
    default_name
        The sweep's name when the file has no ``name``.
    chunk
        Scenarios per task, overriding the file's ``chunk``.

    Returns
    -------
    Sweep

    Raises
    ------
    ScenarioError
        One line naming ``source`` and the key: an unknown key, an empty grid, a range
        whose ends lack the unit the key needs, a value the scenario loader rejects at
        an end of a range, an unknown output.
    """
    try:
        table: Mapping[str, Any] = parse_toml(data) if isinstance(data, str) else data
        try:
            return _sweep(table, Path(folder) if folder is not None else None, default_name, chunk)
        except RecursionError:
            raise ScenarioError("a value is nested too deeply to be read") from None
    except ScenarioError as exc:
        raise exc.with_source(exc.source or source) from None
    except InputError as exc:
        raise ScenarioError(str(exc), source=source) from None


def _sweep(
    data: Mapping[str, Any], folder: Path | None, default_name: str, chunk: int | None
) -> Sweep:
    _unknown(data, _TOP_KEYS, "")
    name = check_name(data.get("name", default_name))
    base, base_source = _base_table(data, folder)
    parse_scenario(base, source=base_source)  # the base itself must be valid
    grid_spec = _flatten(data.get("grid", {}), _GRID_KEYS, "", "grid")
    random_spec = _flatten(data.get("random", {}), _RANDOM_KEYS, "", "random")
    if not grid_spec and not random_spec:
        raise ScenarioError(
            "expected a [grid] or a [random] table with at least one key to vary", key="grid"
        )
    both = set(grid_spec) & set(random_spec)
    if both:
        raise ScenarioError("a key is either on the grid or drawn, not both", key=both.pop())
    grid = tuple(_grid_axis(k, v, f"grid.{k}") for k, v in grid_spec.items())
    random = tuple(_random_axis(k, v, f"random.{k}") for k, v in random_spec.items())
    if random:
        samples = _integer(data, "samples", None, 1)
    elif "samples" in data:
        raise ScenarioError("samples needs a [random] table of keys to draw", key="samples")
    else:
        samples = 1
    seed = _integer(data, "seed", 0, 0)
    outputs = data.get("outputs")
    if not isinstance(outputs, list):
        raise ScenarioError(f"expected a list of output names; got {outputs!r}", key="outputs")
    sweep = Sweep(
        name=name,
        source="",
        base=base,
        grid=grid,
        random=random,
        samples=samples,
        seed=seed,
        outputs=select(outputs),
        chunk=chunk if chunk is not None else _integer(data, "chunk", DEFAULT_CHUNK, 1),
    )
    check_size(sweep.shape, sweep.samples, sweep.chunk)
    checks = [out.check for out, _ in sweep.outputs.items if out.check is not None]
    _check_base(sweep, base_source, checks)
    for g in grid:
        for value in dict.fromkeys(g.overrides):  # each distinct value once
            _check(sweep, g.key, "grid", value, checks)
    for r in random:
        for end in r.ends():
            _check(sweep, r.key, "random", r.override(end), checks)
    return sweep


def load_sweep(path: str | Path, *, chunk: int | None = None) -> Sweep:
    """Read a sweep file; a relative ``scenario`` path is taken from the file's folder.

    Raises
    ------
    ScenarioError
        The file cannot be read, or :func:`parse_sweep` rejects it.
    """
    p = Path(path)
    text = read_file(path, "sweep")
    sweep = parse_sweep(text, source=str(path), folder=p.parent, default_name=p.stem, chunk=chunk)
    return replace(sweep, source=str(path))
