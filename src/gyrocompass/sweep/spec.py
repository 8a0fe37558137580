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
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from gyrocompass.io import ScenarioError, parse_scenario
from gyrocompass.io.files import parse_toml, read_file
from gyrocompass.io.scenario import check_name
from gyrocompass.model import InputError, Scenario
from gyrocompass.sweep.axes import DISTRIBUTIONS as DISTRIBUTIONS
from gyrocompass.sweep.axes import (
    GRID_KEYS,
    RANDOM_KEYS,
    GridAxis,
    RandomAxis,
    flatten,
    grid_axis,
    random_axis,
    refuse_unknown,
    set_key,
)
from gyrocompass.sweep.axes import Distribution as Distribution
from gyrocompass.sweep.limits import check_size, is_run_setting
from gyrocompass.sweep.outputs import DType, Selection, Value, select

_TOP_KEYS = ("name", "scenario", "outputs", "grid", "random", "samples", "seed", "chunk")
DEFAULT_CHUNK = 16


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
            set_key(table, paths[key], value, key)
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
    refuse_unknown(data, _TOP_KEYS, "")
    name = check_name(data.get("name", default_name))
    base, base_source = _base_table(data, folder)
    parse_scenario(base, source=base_source)  # the base itself must be valid
    grid_spec = flatten(data.get("grid", {}), GRID_KEYS, "", "grid")
    random_spec = flatten(data.get("random", {}), RANDOM_KEYS, "", "random")
    if not grid_spec and not random_spec:
        raise ScenarioError(
            "expected a [grid] or a [random] table with at least one key to vary", key="grid"
        )
    both = set(grid_spec) & set(random_spec)
    if both:
        raise ScenarioError("a key is either on the grid or drawn, not both", key=both.pop())
    grid = tuple(grid_axis(k, v, f"grid.{k}") for k, v in grid_spec.items())
    random = tuple(random_axis(k, v, f"random.{k}") for k, v in random_spec.items())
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
