"""Scenario files written back: a scenario as a TOML file in SI units, or as JSON-ready inputs.

:func:`scenario_to_toml` writes a scenario such that
:func:`gyrocompass.io.scenario.parse_scenario` rebuilds an equal
:class:`~gyrocompass.model.Scenario`; :func:`scenario_to_dict` gives the same inputs as
a tree of SI numbers whose keys carry their units.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from gyrocompass.io.units import Kind, format_quantity
from gyrocompass.model import BaseMotion, Leg, Scenario
from gyrocompass.model.sea import ParametricRao, RaoTable


@dataclass(frozen=True)
class _Q:
    """An SI value with its kind (for the file: a unit string; for JSON: a key suffix);
    ``None`` when the input is not set."""

    kind: Kind
    value: float | None


_SUFFIX: dict[str, str] = {
    "angle": "rad",
    "angular_rate": "rad_s",
    "length": "m",
    "speed": "m_s",
    "acceleration": "m_s2",
    "time": "s",
    "mass": "kg",
    "density": "kg_m3",
    "inertia": "kg_m2",
    "torque": "N_m",
    "torque_per_angle": "N_m_rad",
    "torque_per_rate": "N_m_s_rad",
}


def _leg_inputs(leg: Leg) -> dict[str, Any]:
    if leg.kind == "steady":
        return {"kind": "steady", "duration": _Q("time", leg.duration)}
    if leg.kind == "turn":
        return {
            "kind": "turn",
            "course": _Q("angle", leg.course),
            "rate": _Q("angular_rate", leg.turn_rate),
        }
    return {
        "kind": "speed",
        "speed": _Q("speed", leg.speed),
        "acceleration": _Q("acceleration", leg.acceleration),
    }


def _sea_inputs(base: BaseMotion) -> dict[str, Any]:
    sea = base.sea
    if sea is None:
        return {}
    sp = sea.spectrum
    raos = dict(sea.response.raos)
    tables = {r.source for r in raos.values() if isinstance(r, RaoTable)}
    out: dict[str, Any] = {
        "spectrum": sp.kind,
        "hs": _Q("length", sp.hs),
        "tp": _Q("time", sp.tp),
        "t1": _Q("time", sp.t1),
        "heading": _Q("angle", sea.heading),
        "spreading": sea.spreading,
        "seed": sea.seed,
        "components": sea.components,
    }
    if sp.kind == "jonswap":
        out["gamma"] = sp.gamma
    if tables:
        out["rao_table"] = tables.pop()
    parametric = {
        dof: {"period": _Q("time", r.period), "damping": r.damping, "gain": r.gain}
        for dof, r in raos.items()
        if isinstance(r, ParametricRao)
    }
    if parametric:
        out["rao"] = parametric
    return out


def _record_inputs(base: BaseMotion) -> dict[str, Any]:
    rec = base.record
    if rec is None:
        return {}
    return {"file": rec.source, "components": rec.components}


def _inputs(s: Scenario) -> dict[str, Any]:
    """The scenario's inputs under the file's keys, values tagged with their kind."""
    rotor, base, sim = s.instrument.rotor, s.base, s.simulation
    return {
        "name": s.name,
        "earth": {
            "rate": _Q("angular_rate", s.earth.rate),
            "radius": _Q("length", s.earth.radius),
            "gravity": _Q("acceleration", s.earth.gravity),
        },
        "rotor": {
            "axial_inertia": _Q("inertia", rotor.axial_inertia),
            "equatorial_inertia": _Q("inertia", rotor.equatorial_inertia),
            "spin": _Q("angular_rate", rotor.spin_rate),
            "mass": _Q("mass", rotor.mass),
            "radius": _Q("length", rotor.radius),
        },
        "pendulum": {
            "offset": _Q("length", s.instrument.offset),
            "mass": _Q("mass", s.instrument.mass),
        },
        "damping": {
            "tilt": _Q("torque_per_angle", s.instrument.damping.tilt),
            "azimuth": _Q("torque_per_rate", s.instrument.damping.azimuth),
            "outer_viscous": _Q("torque_per_rate", s.instrument.damping.outer_viscous),
            "inner_viscous": _Q("torque_per_rate", s.instrument.damping.inner_viscous),
            "ballistic": _Q("torque_per_angle", s.instrument.damping.ballistic),
            "ballistic_offset": s.instrument.damping.ballistic_offset,
            "ballistic_lag": _Q("time", s.instrument.damping.ballistic_lag),
        },
        "parts": {
            "pendulum_inertia": s.instrument.parts.pendulum_inertia,
            "inner_gimbal": [_Q("inertia", j) for j in s.instrument.parts.inner_gimbal],
            "outer_gimbal": _Q("inertia", s.instrument.parts.outer_gimbal),
            "outer_friction": _Q("torque", s.instrument.parts.outer_friction),
            "inner_friction": _Q("torque", s.instrument.parts.inner_friction),
            "friction_rate": _Q("angular_rate", s.instrument.parts.friction_rate),
        },
        "base": {
            "latitude": _Q("angle", base.latitude),
            "speed": _Q("speed", base.speed),
            "course": _Q("angle", base.course),
            "acceleration": [_Q("acceleration", a) for a in base.acceleration],
            "follow_latitude": base.follow_latitude,
            "coriolis": base.coriolis,
            "legs": [_leg_inputs(leg) for leg in base.legs],
            "harmonics": [
                {
                    "axis": h.axis,
                    "amplitude": _Q("acceleration", h.amplitude),
                    "period": _Q("time", h.period),
                    "phase": _Q("angle", h.phase),
                }
                for h in base.harmonics
                if not h.source
            ],
            "oscillations": [
                {
                    "axis": o.axis,
                    "amplitude": _Q("angle", o.amplitude),
                    "period": _Q("time", o.period),
                    "phase": _Q("angle", o.phase),
                }
                for o in base.oscillations
                if not o.source
            ],
            "lever_arm": [_Q("length", x) for x in base.lever_arm],
            "sea": _sea_inputs(base),
            "record": _record_inputs(base),
        },
        "initial": {
            "alpha": _Q("angle", s.initial.alpha),
            "beta": _Q("angle", s.initial.beta),
            "alpha_rate": _Q("angular_rate", s.initial.alpha_rate),
            "beta_rate": _Q("angular_rate", s.initial.beta_rate),
        },
        "simulation": {
            "duration": _Q("time", sim.duration),
            "output_step": _Q("time", sim.output_step),
            "solver": sim.solver,
            "tolerance": sim.tolerance,
        },
    }


def _to_si(tree: Mapping[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in tree.items():
        if isinstance(value, _Q):
            out[f"{key}_{_SUFFIX[value.kind]}"] = value.value
        elif isinstance(value, list) and value and all(isinstance(v, _Q) for v in value):
            out[f"{key}_{_SUFFIX[value[0].kind]}"] = [v.value for v in value]
        elif isinstance(value, list):
            out[key] = [_to_si(v) for v in value]
        elif isinstance(value, Mapping):
            out[key] = _to_si(value)
        else:
            out[key] = value
    return out


def scenario_to_dict(scenario: Scenario) -> dict[str, Any]:
    """The scenario's inputs as plain JSON-ready values in SI units and radians.

    Keys follow the file format with the unit appended (``base.speed`` becomes
    ``base["speed_m_s"]``, ``rotor.spin`` becomes ``rotor["spin_rad_s"]``); a value that
    is not set (a rotor without a radius, the automatic output step) is ``None``.  The
    rotor is always given by its inertias, the Earth by its three constants.
    """
    return _to_si(_inputs(scenario))


def _toml_value(value: Any) -> str:
    if isinstance(value, _Q):
        assert value.value is not None  # unset values are skipped by the caller
        return json.dumps(format_quantity(value.value, value.kind))
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)  # a JSON string is a valid TOML basic string
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {value!r} to TOML")


def _toml_table(header: str, table: Mapping[str, Any]) -> list[str]:
    lines = [header]
    for key, value in table.items():
        if isinstance(value, _Q) and value.value is None:
            continue  # not set: the reader's default gives the same scenario
        if isinstance(value, list) and (not value or isinstance(value[0], dict)):
            continue  # legs and harmonics are written as arrays of tables
        if isinstance(value, Mapping):
            continue  # the sea and the record are tables of their own
        lines.append(f"{key} = {_toml_value(value)}")
    return lines


def scenario_to_toml(scenario: Scenario) -> str:
    """The scenario as a scenario file in SI units, read back exactly by :func:`parse_scenario`.

    Every float is written with :func:`repr` and an SI unit, so the round trip
    ``parse_scenario(scenario_to_toml(s)) == s`` holds to the last bit.
    """
    tree = _inputs(scenario)
    lines = [f"name = {_toml_value(tree['name'])}", ""]
    for section in ("earth", "rotor", "pendulum", "damping", "parts", "base"):
        lines += [*_toml_table(f"[{section}]", tree[section]), ""]
    for array in ("legs", "harmonics", "oscillations"):
        for item in tree["base"][array]:
            lines += [*_toml_table(f"[[base.{array}]]", item), ""]
    sea = tree["base"]["sea"]
    if sea:
        lines += [*_toml_table("[base.sea]", sea), ""]
        for dof, rao in sea.get("rao", {}).items():
            lines += [*_toml_table(f"[base.sea.rao.{dof}]", rao), ""]
    if tree["base"]["record"]:
        lines += [*_toml_table("[base.record]", tree["base"]["record"]), ""]
    for section in ("initial", "simulation"):
        lines += [*_toml_table(f"[{section}]", tree[section]), ""]
    return "\n".join(lines)
