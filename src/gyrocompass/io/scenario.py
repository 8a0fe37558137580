"""Scenario files: TOML with quantities as strings with units (see docs/scenario-format.md).

Reading is strict: an unknown key at any level, a bare number where a unit is needed, a
wrong dimension, or a value the model rejects is one :class:`ScenarioError` line naming
the key's path.  :func:`scenario_to_toml` writes a scenario back in SI units such that
:func:`parse_scenario` rebuilds an equal :class:`~gyrocompass.model.Scenario`.
"""

from __future__ import annotations

import re
import reprlib
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from gyrocompass.io.errors import CONTROL_CHARACTERS, ScenarioError
from gyrocompass.io.files import MAX_FILE_BYTES as MAX_FILE_BYTES
from gyrocompass.io.files import parse_toml, read_file
from gyrocompass.io.scenario_writer import scenario_to_dict as scenario_to_dict
from gyrocompass.io.scenario_writer import scenario_to_toml as scenario_to_toml
from gyrocompass.io.units import Kind, parse_quantity
from gyrocompass.model import (
    BaseMotion,
    Damping,
    Earth,
    Gyrocompass,
    Harmonic,
    InitialState,
    InputError,
    Leg,
    NeglectedParts,
    Oscillation,
    Rotor,
    Scenario,
    SimulationSettings,
)
from gyrocompass.model.damping import FRICTION_RATE
from gyrocompass.model.sea import (
    COMPONENTS,
    DOFS,
    ParametricRao,
    RecordedMotion,
    Response,
    SeaState,
    Spectrum,
)

_MISSING: Any = object()

# Values quoted in error messages are cut to a readable size.
_REPR = reprlib.Repr()  # (keyword arguments need Python 3.12)
_REPR.maxlevel, _REPR.maxlist, _REPR.maxdict = 3, 6, 6
_REPR.maxstring = _REPR.maxother = 80
# Control characters (terminal escapes among them) have no place in a name.


#: Longest quantity string read, characters ("20000 rpm" has 9; the unit parser's time
#: grows fast with the length).
MAX_QUANTITY_CHARS = 200


def _quantity(value: Any, kind: Kind, key: str) -> float:
    if isinstance(value, str) and len(value) > MAX_QUANTITY_CHARS:
        raise ScenarioError(
            f"expected a quantity of at most {MAX_QUANTITY_CHARS} characters; "
            f"got {len(value):,}: {_shown(value)}",
            key=key,
        )
    return parse_quantity(value, kind, key=key)


def _shown(value: Any) -> str:
    """``repr(value)`` cut to a readable length (long lists and strings end in ``...``)."""
    return _REPR.repr(value)


class _Table:
    """A TOML table being read: remembers which keys were used, so that leftovers are
    reported as unknown."""

    def __init__(self, data: Mapping[str, Any], path: str) -> None:
        self.data = data
        self.path = path
        self.used: set[str] = set()

    def key(self, name: str) -> str:
        return f"{self.path}.{name}" if self.path else name

    def has(self, name: str) -> bool:
        return name in self.data

    def raw(self, name: str, default: Any = _MISSING) -> Any:
        self.used.add(name)
        if name in self.data:
            return self.data[name]
        if default is _MISSING:
            raise ScenarioError("required key is missing", key=self.key(name))
        return default

    def quantity(self, name: str, kind: Kind, default: Any = _MISSING) -> Any:
        value = self.raw(name, _MISSING if default is _MISSING else None)
        if value is None and name not in self.data:
            return default
        return _quantity(value, kind, self.key(name))

    def boolean(self, name: str, default: bool) -> bool:
        value = self.raw(name, default)
        if not isinstance(value, bool):
            raise ScenarioError(f"expected true or false; got {_shown(value)}", key=self.key(name))
        return value

    def string(self, name: str, default: Any = _MISSING) -> Any:
        value = self.raw(name, default)
        if value is not default and not isinstance(value, str):
            raise ScenarioError(f"expected a string; got {_shown(value)}", key=self.key(name))
        return value

    def number(self, name: str, default: Any = _MISSING) -> Any:
        value = self.raw(name, default)
        if value is default:
            return value
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ScenarioError(
                f"expected a plain number (no unit, no quotes), e.g. 1e-14; got {_shown(value)}",
                key=self.key(name),
            )
        return float(value)

    def table(self, name: str, *, required: bool) -> _Table | None:
        value = self.raw(name, _MISSING if required else None)
        if value is None and name not in self.data:
            return None
        if not isinstance(value, Mapping):
            raise ScenarioError(
                f"expected a table [{self.key(name)}]; got {_shown(value)}", key=self.key(name)
            )
        return _Table(value, self.key(name))

    def tables(self, name: str) -> list[_Table]:
        value = self.raw(name, [])
        if not isinstance(value, list) or not all(isinstance(v, Mapping) for v in value):
            raise ScenarioError(
                f"expected an array of tables [[{self.key(name)}]]; got {_shown(value)}",
                key=self.key(name),
            )
        return [_Table(v, f"{self.key(name)}[{i}]") for i, v in enumerate(value)]

    def done(self) -> None:
        unknown = [k for k in self.data if k not in self.used]
        if unknown:
            allowed = ", ".join(sorted(self.used))
            raise ScenarioError(
                f"unknown key {unknown[0]!r}; expected one of: {allowed}",
                key=self.key(unknown[0]),
            )


# The model names some fields differently from the file; a model message starts with
# the model's name, which is mapped back to the file's key here.
_MODEL_NAME = re.compile(r"^([a-z_]+(?:\.[a-z_]+|\[\d+\])+)\s+(.*)$", re.DOTALL)
_RENAMES = {"spin_rate": "spin", "turn_rate": "rate"}


@contextmanager
def _model(path: str, prefix: str | None = None) -> Iterator[None]:
    """Turn a model :class:`InputError` into a :class:`ScenarioError` at the right key.

    ``prefix`` is the model's name for the table (``"leg"``, ``"harmonic"``) when the
    file's path differs (``base.legs[2]``)."""
    try:
        yield
    except ScenarioError:
        raise
    except InputError as exc:
        message = str(exc)
        match = _MODEL_NAME.match(message)
        if match is None:
            raise ScenarioError(message, key=path) from None
        name, rest = match.groups()
        head, _, field_name = name.rpartition(".")
        if prefix is not None and head == prefix:
            head = path
        key = f"{head}.{_RENAMES.get(field_name, field_name)}"
        raise ScenarioError(rest, key=key) from None


def _earth(t: _Table | None) -> Earth:
    if t is None:
        return Earth.preset("wgs84")
    preset = t.string("preset", "wgs84")
    with _model(t.path):
        base = Earth.preset(preset)
    rate = t.quantity("rate", "angular_rate", base.rate)
    radius = t.quantity("radius", "length", base.radius)
    gravity = t.quantity("gravity", "acceleration", base.gravity)
    t.done()
    with _model(t.path):
        return Earth(rate=rate, radius=radius, gravity=gravity)


def _rotor(t: _Table) -> Rotor:
    spin = t.quantity("spin", "angular_rate")
    if t.has("axial_inertia") or t.has("equatorial_inertia"):
        j0 = t.quantity("axial_inertia", "inertia")
        je = t.quantity("equatorial_inertia", "inertia")
        mass = t.quantity("mass", "mass", None)
        radius = t.quantity("radius", "length", None)
        if t.has("height") or t.has("density"):
            extra = "height" if t.has("height") else "density"
            raise ScenarioError(
                "not used when the rotor is given by axial_inertia and equatorial_inertia "
                "(height and density describe a cylinder)",
                key=t.key(extra),
            )
        t.done()
        with _model(t.path):
            return Rotor(j0, je, spin, mass=mass, radius=radius)
    radius = t.quantity("radius", "length")
    height = t.quantity("height", "length")
    mass = t.quantity("mass", "mass", None)
    density = t.quantity("density", "density", None)
    if (mass is None) == (density is None):
        raise ScenarioError(
            "a cylinder needs exactly one of mass or density"
            + ("; got both" if mass is not None else "; got neither")
            + " (or give axial_inertia and equatorial_inertia instead)",
            key=t.path,
        )
    t.done()
    with _model(t.path):
        return Rotor.cylinder(radius, height, spin, mass=mass, density=density)


def _leg(t: _Table) -> Leg:
    kind = t.string("kind")
    # file key -> (Leg field, kind)
    fields: dict[str, tuple[str, Kind]]
    if kind == "steady":
        fields = {"duration": ("duration", "time")}
    elif kind == "turn":
        fields = {"course": ("course", "angle"), "rate": ("turn_rate", "angular_rate")}
    elif kind == "speed":
        fields = {"speed": ("speed", "speed"), "acceleration": ("acceleration", "acceleration")}
    else:
        raise ScenarioError(
            f"expected one of steady, turn, speed; got {_shown(kind)}", key=t.key("kind")
        )
    values = {attr: t.quantity(name, k) for name, (attr, k) in fields.items()}
    t.done()
    with _model(t.path, "leg"):
        return Leg(kind, **values)


def _harmonic(t: _Table) -> Harmonic:
    axis = t.string("axis")
    amplitude = t.quantity("amplitude", "acceleration")
    period = t.quantity("period", "time")
    phase = t.quantity("phase", "angle", 0.0)
    t.done()
    with _model(t.path, "harmonic"):
        return Harmonic(axis, amplitude, period, phase)


def _oscillation(t: _Table) -> Oscillation:
    axis = t.string("axis")
    amplitude = t.quantity("amplitude", "angle")
    period = t.quantity("period", "time")
    phase = t.quantity("phase", "angle", 0.0)
    t.done()
    with _model(t.path, "oscillation"):
        return Oscillation(axis, amplitude, period, phase)


def _vector(t: _Table, name: str, kind: Kind, axes: str, example: str) -> tuple[float, ...]:
    value = t.raw(name, None)
    if value is None:
        return (0.0, 0.0, 0.0)
    key = t.key(name)
    if not isinstance(value, list) or len(value) != 3:
        raise ScenarioError(
            f"expected a list of 3 {axes}, e.g. {example}; got {_shown(value)}", key=key
        )
    return tuple(_quantity(v, kind, f"{key}[{i}]") for i, v in enumerate(value))


def _acceleration(t: _Table) -> tuple[float, float, float]:
    east, north, up = _vector(
        t,
        "acceleration",
        "acceleration",
        "accelerations [east, north, up]",
        "['1 m/s^2', '1 m/s^2', '0 m/s^2']",
    )
    return (east, north, up)


def _lever_arm(t: _Table) -> tuple[float, float, float]:
    x, y, z = _vector(
        t, "lever_arm", "length", "lengths [starboard, forward, up]", "['0 m', '0 m', '8 m']"
    )
    return (x, y, z)


def _file_path(t: _Table, name: str, directory: Path) -> str:
    """A file named by key ``name``, relative to the scenario file's directory."""
    value = t.string(name)
    if not value.strip():
        raise ScenarioError("expected the path of a file; got ''", key=t.key(name))
    return str((directory / value).resolve())


def _integer(t: _Table, name: str, default: int) -> int:
    value = t.raw(name, default)
    # A whole float counts (a sweep's spaced grid writes 3.0 for 3).
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, bool) or not isinstance(value, int):
        raise ScenarioError(f"expected an integer; got {_shown(value)}", key=t.key(name))
    return value


def _sea(t: _Table, directory: Path) -> SeaState:
    from gyrocompass.io.sea_files import read_rao_table

    kind = t.string("spectrum")
    hs = t.quantity("hs", "length")
    tp = t.quantity("tp", "time", None)
    t1 = t.quantity("t1", "time", None)
    gamma = t.number("gamma", 3.3)
    heading = t.quantity("heading", "angle")
    spreading = t.number("spreading", 0.0)
    seed = _integer(t, "seed", 0)
    components = _integer(t, "components", 1 if kind == "regular" else COMPONENTS)
    raos: list[tuple[str, Any]] = []
    if t.has("rao_table"):
        path = _file_path(t, "rao_table", directory)
        table = read_rao_table(path, t.key("rao_table"))
        raos += [(dof, table) for dof in table.values]
    rao = t.table("rao", required=False)
    if rao is not None:
        for dof in DOFS:
            sub = rao.table(dof, required=False)
            if sub is None:
                continue
            if any(d == dof for d, _ in raos):
                raise ScenarioError(
                    f"{dof} is in base.sea.rao_table already; give it once", key=sub.path
                )
            period = sub.quantity("period", "time")
            damping = sub.number("damping")
            gain = sub.number("gain", 1.0)
            sub.done()
            with _model(sub.path, "rao"):
                raos.append((dof, ParametricRao(period, damping, gain)))
        rao.done()
    t.done()
    with _model(t.path, "sea"):
        spectrum = Spectrum(kind, hs, tp, gamma, t1)
        return SeaState(spectrum, heading, Response(tuple(raos)), spreading, seed, components)


def _record(t: _Table, directory: Path) -> RecordedMotion:
    from gyrocompass.io.sea_files import recorded_motion

    path = _file_path(t, "file", directory)
    components = _integer(t, "components", COMPONENTS)
    if not 1 <= components <= 400:
        raise ScenarioError(
            f"expected an integer from 1 to 400; got {components}", key=t.key("components")
        )
    t.done()
    return recorded_motion(path, components, t.key("file"))


def _base(t: _Table, directory: Path = Path()) -> BaseMotion:
    latitude = t.quantity("latitude", "angle")
    speed = t.quantity("speed", "speed", 0.0)
    course = t.quantity("course", "angle", 0.0)
    acceleration = _acceleration(t)
    follow = t.boolean("follow_latitude", False)
    coriolis = t.boolean("coriolis", True)
    legs = tuple(_leg(leg) for leg in t.tables("legs"))
    harmonics = tuple(_harmonic(h) for h in t.tables("harmonics"))
    oscillations = tuple(_oscillation(o) for o in t.tables("oscillations"))
    lever_arm = _lever_arm(t)
    sea_table = t.table("sea", required=False)
    sea = None if sea_table is None else _sea(sea_table, directory)
    record_table = t.table("record", required=False)
    record = None if record_table is None else _record(record_table, directory)
    t.done()
    with _model(t.path):
        return BaseMotion(
            latitude=latitude,
            speed=speed,
            course=course,
            acceleration=acceleration,
            legs=legs,
            harmonics=harmonics,
            follow_latitude=follow,
            coriolis=coriolis,
            oscillations=oscillations,
            lever_arm=lever_arm,
            sea=sea,
            record=record,
        )


def _damping(t: _Table | None) -> Damping:
    if t is None:
        return Damping()
    values = {
        "tilt": t.quantity("tilt", "torque_per_angle", 0.0),
        "azimuth": t.quantity("azimuth", "torque_per_rate", 0.0),
        "outer_viscous": t.quantity("outer_viscous", "torque_per_rate", 0.0),
        "inner_viscous": t.quantity("inner_viscous", "torque_per_rate", 0.0),
        "ballistic": t.quantity("ballistic", "torque_per_angle", 0.0),
        "ballistic_offset": t.number("ballistic_offset", 0.0),
        "ballistic_lag": t.quantity("ballistic_lag", "time", 0.0),
    }
    t.done()
    with _model(t.path):
        return Damping(**values)


def _parts(t: _Table | None) -> NeglectedParts:
    if t is None:
        return NeglectedParts()
    pendulum = t.boolean("pendulum_inertia", False)
    x, y, z = _vector(
        t,
        "inner_gimbal",
        "inertia",
        "moments of inertia [x1, y1, z1]",
        "['1e-5 kg*m^2', '1e-5 kg*m^2', '1e-5 kg*m^2']",
    )
    moments = (x, y, z)
    values = {
        "outer_gimbal": t.quantity("outer_gimbal", "inertia", 0.0),
        "outer_friction": t.quantity("outer_friction", "torque", 0.0),
        "inner_friction": t.quantity("inner_friction", "torque", 0.0),
        "friction_rate": t.quantity("friction_rate", "angular_rate", FRICTION_RATE),
    }
    t.done()
    with _model(t.path):
        return NeglectedParts(pendulum, moments, **values)


def _initial(t: _Table | None) -> InitialState:
    if t is None:
        return InitialState()
    values = {
        "alpha": t.quantity("alpha", "angle", 0.0),
        "beta": t.quantity("beta", "angle", 0.0),
        "alpha_rate": t.quantity("alpha_rate", "angular_rate", 0.0),
        "beta_rate": t.quantity("beta_rate", "angular_rate", 0.0),
    }
    t.done()
    with _model(t.path):
        return InitialState(**values)


#: The keys of ``[simulation]``, which :func:`_simulation` reads.
SIMULATION_KEYS = ("duration", "output_step", "solver", "tolerance")


def _simulation(t: _Table | None) -> SimulationSettings:
    default = SimulationSettings()
    if t is None:
        return default
    duration = t.quantity("duration", "time", default.duration)
    step = t.quantity("output_step", "time", default.output_step)
    solver = t.string("solver", default.solver)
    tolerance = t.number("tolerance", default.tolerance)
    t.done()
    with _model(t.path):
        return SimulationSettings(duration, step, solver, tolerance)


def check_name(name: Any, key: str = "name") -> str:
    """A scenario's or a sweep's ``name``: a non-empty string without control characters
    (it is printed on the terminal and in titles, where escapes would act).

    Raises
    ------
    ScenarioError
        Naming ``key``.
    """
    if not isinstance(name, str) or not name.strip():
        raise ScenarioError(f"expected a non-empty name; got {_shown(name)}", key=key)
    if CONTROL_CHARACTERS.search(name):
        raise ScenarioError(
            f"must not contain control characters (such as terminal escapes); got {_shown(name)}",
            key=key,
        )
    return name


def _scenario(
    data: Mapping[str, Any], default_name: str, simulation: bool = True, directory: Path = Path()
) -> Scenario:
    top = _Table(data, "")
    name = check_name(top.string("name", default_name))
    earth = _earth(top.table("earth", required=False))
    rotor_table = top.table("rotor", required=True)
    assert rotor_table is not None  # required=True
    rotor = _rotor(rotor_table)
    pendulum = top.table("pendulum", required=True)
    assert pendulum is not None
    offset = pendulum.quantity("offset", "length")
    pendulum_mass = pendulum.quantity("mass", "mass", None)
    pendulum.done()
    damping = _damping(top.table("damping", required=False))
    parts = _parts(top.table("parts", required=False))
    with _model("pendulum"):
        instrument = Gyrocompass(rotor, offset, pendulum_mass, damping, parts)
    base_table = top.table("base", required=True)
    assert base_table is not None
    base = _base(base_table, directory)
    initial = _initial(top.table("initial", required=False))
    sim_table = top.table("simulation", required=False)
    settings = _simulation(sim_table if simulation else None)
    if not simulation and sim_table is not None:  # unread, but a misspelt key is an error
        sim_table.used.update(SIMULATION_KEYS)
        sim_table.done()
    top.done()
    with _model(""):
        return Scenario(instrument, base, earth, initial, settings, name)


def _directory(source: str | None) -> Path:
    """Where the files a scenario names are looked for: its own file's directory (the
    working directory for text of no file)."""
    if source is not None and Path(source).is_file():
        return Path(source).parent
    return Path()


def parse_scenario(
    data: str | Mapping[str, Any],
    *,
    source: str | None = None,
    default_name: str = "scenario",
    simulation: bool = True,
) -> Scenario:
    """Build a :class:`~gyrocompass.model.Scenario` from TOML text or an already-parsed table.

    Parameters
    ----------
    data
        TOML text, or a mapping shaped like a parsed file (quantities still strings with
        units).
    source
        Where the text came from, put in front of every error message.
    default_name
        The scenario's name when the file has no ``name`` key.
    simulation
        False to leave the ``[simulation]`` table unread, for analyses that integrate
        nothing (the scenario then has the default settings).

    Returns
    -------
    Scenario
        Validated, in SI units and radians.

    Raises
    ------
    ScenarioError
        Malformed TOML, an unknown or missing key, a bare number or a wrong unit, or a
        value the model rejects; one line naming ``source`` and the key's path.
    """
    try:
        if isinstance(data, str):
            table: Mapping[str, Any] = parse_toml(data)
        elif isinstance(data, Mapping):
            table = data
        else:
            raise ScenarioError(f"expected TOML text or a table; got {type(data).__name__}")
        try:
            return _scenario(table, default_name, simulation, _directory(source))
        except RecursionError:
            raise ScenarioError("a value is nested too deeply to be read") from None
    except ScenarioError as exc:
        raise exc.with_source(source) from None


def load_scenario(path: str | Path, *, simulation: bool = True) -> Scenario:
    """Read a scenario file (TOML); the name defaults to the file's stem.

    ``simulation=False`` leaves the ``[simulation]`` table unread (see
    :func:`parse_scenario`).

    Raises
    ------
    ScenarioError
        The file cannot be read, is larger than :data:`MAX_FILE_BYTES`, or
        :func:`parse_scenario` rejects it.
    """
    p = Path(path)
    text = read_file(path)
    return parse_scenario(text, source=str(path), default_name=p.stem, simulation=simulation)
