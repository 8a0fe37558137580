"""Scenario files: the examples read to the right SI values, round trips are exact, and
every error is one line naming the file and the key's path."""

from __future__ import annotations

import copy
import json
import math
import re
import tomllib
from pathlib import Path
from typing import Any

import pytest

from gyrocompass.io import (
    ScenarioError,
    load_scenario,
    parse_scenario,
    scenario_to_dict,
    scenario_to_toml,
)
from gyrocompass.model import Earth, InputError, Leg, Scenario

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "examples" / "paper.toml"
VOYAGE = ROOT / "examples" / "voyage.toml"
DOCS = ROOT / "docs" / "scenario-format.md"
KNOT = 1852.0 / 3600.0
RPM = 2.0 * math.pi / 60.0


def close(a: float, b: float) -> bool:
    # Unit conversions multiply by pint's factors: agreement to a few ulps is expected.
    return math.isclose(a, b, rel_tol=1e-15, abs_tol=1e-300)


def paper_table() -> dict[str, Any]:
    return tomllib.loads(PAPER.read_text(encoding="utf-8"))


def test_paper_example_reads_to_si() -> None:
    s = load_scenario(PAPER)
    m, r, h = 0.46, 0.03, 0.02
    rotor = s.instrument.rotor
    assert s.name == "paper"
    assert close(rotor.axial_inertia, 0.5 * m * r * r)
    assert close(rotor.equatorial_inertia, 0.25 * m * (r * r + h * h / 3.0))
    assert close(rotor.spin_rate, 20000.0 * RPM)
    assert close(s.instrument.offset, 1e-4)
    assert s.instrument.mass == m
    assert s.earth == Earth.preset("paper")
    assert close(s.base.latitude, math.pi / 3.0)
    assert close(s.base.course, math.pi / 6.0)
    assert close(s.base.speed, 100.0 / 3.6)
    assert s.base.acceleration == (1.0, 1.0, 0.0)
    assert s.base.coriolis is False
    assert s.base.follow_latitude is False
    assert s.initial.as_tuple() == (0.0, 0.0, 0.01, 0.0)
    assert s.simulation.duration == 1.0
    assert s.simulation.solver == "taylor"
    assert s.simulation.tolerance == 1e-14


def test_voyage_example_reads_legs_and_harmonics() -> None:
    s = load_scenario(VOYAGE)
    rho, r, h = 7850.0, 0.03, 0.02
    assert close(s.instrument.rotor.mass or 0.0, rho * math.pi * r * r * h)
    assert s.earth == Earth.preset("wgs84")
    assert s.base.follow_latitude and s.base.coriolis
    assert [leg.kind for leg in s.base.legs] == ["steady", "turn", "steady", "speed"]
    turn, speed = s.base.legs[1], s.base.legs[3]
    assert s.base.legs[0] == Leg.steady(120.0)
    assert close(turn.course or 0.0, math.radians(120.0))
    assert close(turn.turn_rate or 0.0, math.radians(3.0))
    assert close(speed.speed or 0.0, 20.0 * KNOT)
    assert speed.acceleration == 0.05
    (heave,) = s.base.harmonics
    assert (heave.axis, heave.amplitude, heave.period, heave.phase) == ("heave", 0.5, 8.0, 0.0)
    assert s.simulation.duration == 300.0


def inertia_scenario() -> Scenario:
    text = """
    name = "bare rotor"
    [earth]
    preset = "paper"
    gravity = "9.7 m/s^2"
    [rotor]
    axial_inertia = "2e-4 kg m^2"
    equatorial_inertia = "1.2e-4 kg m^2"
    spin = "-1500 rad/s"
    [pendulum]
    offset = "0.2 mm"
    mass = "0.5 kg"
    [base]
    latitude = "-35 deg"
    lever_arm = ["0.5 m", "-2 m", "8 m"]
    [[base.legs]]
    kind = "turn"
    course = "-90 deg"
    rate = "2 deg/s"
    [[base.harmonics]]
    axis = "sway"
    amplitude = "0.2 m/s^2"
    period = "6 s"
    phase = "30 deg"
    [[base.oscillations]]
    axis = "roll"
    amplitude = "5 deg"
    period = "9 s"
    [[base.oscillations]]
    axis = "yaw"
    amplitude = "1 deg"
    period = "20 s"
    phase = "90 deg"
    [initial]
    beta = "1 arcmin"
    [simulation]
    duration = "2 s"
    output_step = "1 ms"
    solver = "dop853"
    tolerance = 1e-12
    """
    return parse_scenario(text)


def test_inertia_form_and_overrides() -> None:
    s = inertia_scenario()
    assert s.instrument.rotor.mass is None and s.instrument.rotor.radius is None
    assert s.instrument.mass == 0.5
    assert s.instrument.rotor.spin_rate == -1500.0
    paper = Earth.preset("paper")
    assert (s.earth.rate, s.earth.radius, s.earth.gravity) == (paper.rate, paper.radius, 9.7)
    assert close(s.initial.beta, math.radians(1.0 / 60.0))
    assert s.simulation.output_step == 1e-3
    assert s.name == "bare rotor"
    assert s.base.lever_arm == (0.5, -2.0, 8.0)
    roll, yaw = s.base.oscillations
    assert (roll.axis, yaw.axis, yaw.period) == ("roll", "yaw", 20.0)
    assert close(roll.amplitude, math.radians(5.0)) and close(yaw.phase, math.pi / 2)


@pytest.mark.parametrize(
    "make", [lambda: load_scenario(PAPER), lambda: load_scenario(VOYAGE), inertia_scenario]
)
def test_round_trip_through_toml_is_exact(make: Any) -> None:
    s = make()
    text = scenario_to_toml(s)
    again = parse_scenario(text)
    assert again == s  # frozen dataclasses: every float equal to the last bit
    assert scenario_to_toml(again) == text


def test_scenario_to_dict_is_si_and_json_ready() -> None:
    s = load_scenario(PAPER)
    d = scenario_to_dict(s)
    assert json.loads(json.dumps(d, allow_nan=False)) == d
    assert d["rotor"]["spin_rad_s"] == s.instrument.rotor.spin_rate
    assert d["rotor"]["axial_inertia_kg_m2"] == s.instrument.rotor.axial_inertia
    assert d["pendulum"]["offset_m"] == 1e-4
    assert d["base"]["speed_m_s"] == s.base.speed
    assert d["base"]["acceleration_m_s2"] == [1.0, 1.0, 0.0]
    assert d["earth"] == {"rate_rad_s": 7.3e-5, "radius_m": 6.3e6, "gravity_m_s2": 9.81}
    assert d["simulation"]["output_step_s"] is None
    v = scenario_to_dict(load_scenario(VOYAGE))
    assert v["base"]["legs"][1] == {
        "kind": "turn",
        "course_rad": pytest.approx(math.radians(120.0), rel=1e-15),
        "rate_rad_s": pytest.approx(math.radians(3.0), rel=1e-15),
    }
    assert v["base"]["harmonics"][0]["period_s"] == 8.0


def test_name_defaults_to_file_stem(tmp_path: Path) -> None:
    table = paper_table()
    del table["name"]
    path = tmp_path / "north_atlantic.toml"
    path.write_text(PAPER.read_text(encoding="utf-8").replace('name = "paper"\n', ""))
    assert load_scenario(path).name == "north_atlantic"
    assert parse_scenario(table).name == "scenario"


def test_speed_above_surface_speed_warns() -> None:
    table = paper_table()
    table["base"]["speed"] = "300 m/s"  # surface speed at 60 deg: 7.3e-5 * 6.3e6 / 2 = 230 m/s
    with pytest.warns(UserWarning, match="surface rotation speed"):
        parse_scenario(table)


def _set(table: dict[str, Any], path: str, value: Any) -> None:
    *heads, last = path.split(".")
    for head in heads:
        name, _, index = head.partition("[")
        table = table.setdefault(name, {})
        if index:
            table = table[int(index[:-1])]
    if value is _DELETE:
        del table[last]
    else:
        table[last] = value


_DELETE = object()
_LEGS = [
    {"kind": "steady", "duration": "1 min"},
    {"kind": "turn", "course": "90 deg", "rate": "3 deg/s"},
]
_HARMONIC = [{"axis": "heave", "amplitude": "0.5 m/s^2", "period": "8 s"}]
_ROLL = [{"axis": "roll", "amplitude": "5 deg", "period": "8 s"}]

# (changes to the paper's table, key path named, fragment of the message)
ERRORS: list[tuple[dict[str, Any], str, str]] = [
    ({"colour": "red"}, "colour", "unknown key 'colour'"),
    ({"rotor.colour": "red"}, "rotor.colour", "unknown key"),
    ({"base.legs": _LEGS, "base.legs[1].colour": "red"}, "base.legs[1].colour", "unknown key"),
    ({"base.legs": _LEGS, "base.legs[0].rate": "1 deg/s"}, "base.legs[0].rate", "unknown key"),
    (
        {"base.harmonics": _HARMONIC, "base.harmonics[0].frequency": "1 Hz"},
        "base.harmonics[0].frequency",
        "unknown key",
    ),
    ({"base.speed": 100}, "base.speed", "bare number 100"),
    ({"base.speed": "100"}, "base.speed", "no unit"),
    ({"base.speed": "100 kg"}, "base.speed", "expected a speed (length/time), got '100 kg'"),
    ({"base.speed": "10 m/s/"}, "base.speed", "cannot read"),
    ({"base.latitude": "60 m"}, "base.latitude", "expected an angle"),
    ({"rotor.spin": "333 Hz"}, "rotor.spin", "Hz is ambiguous"),
    ({"base.latitude": "89.5 deg"}, "base.latitude", "< 89 deg"),
    ({"base.speed": "-1 m/s"}, "base.speed", "must not be negative"),
    ({"rotor.spin": "0 rpm"}, "rotor.spin", "must be non-zero"),
    ({"rotor.mass": "-1 kg"}, "rotor.mass", "must be positive"),
    (
        {"base.legs": _LEGS, "base.legs[1].rate": "0 deg/s"},
        "base.legs[1].rate",
        "must be positive; got 0 rad/s",
    ),
    (
        {"base.legs": _LEGS, "base.legs[0].duration": "0 s"},
        "base.legs[0].duration",
        "must be positive",
    ),
    (
        {"base.legs": _LEGS, "base.legs[0].kind": "zigzag"},
        "base.legs[0].kind",
        "steady, turn, speed",
    ),
    ({"base.legs": _LEGS, "base.legs[1].course": _DELETE}, "base.legs[1].course", "missing"),
    ({"base.legs": "north"}, "base.legs", "array of tables"),
    (
        {"base.harmonics": _HARMONIC, "base.harmonics[0].axis": "roll"},
        "base.harmonics[0].axis",
        "surge, sway, heave",
    ),
    (
        {"base.harmonics": _HARMONIC, "base.harmonics[0].period": "0 s"},
        "base.harmonics[0].period",
        "must be positive",
    ),
    (
        {"base.oscillations": _ROLL, "base.oscillations[0].axis": "heave"},
        "base.oscillations[0].axis",
        "roll, pitch, yaw",
    ),
    (
        {"base.oscillations": _ROLL, "base.oscillations[0].amplitude": "95 deg"},
        "base.oscillations[0].amplitude",
        "< 90 deg",
    ),
    (
        {"base.oscillations": _ROLL, "base.oscillations[0].amplitude": 0.1},
        "base.oscillations[0].amplitude",
        "unit",
    ),
    ({"base.lever_arm": ["1 m", "2 m"]}, "base.lever_arm", "list of 3 lengths"),
    ({"initial.beta": "85 deg"}, "initial.beta", "< 80 deg"),
    ({"simulation.output_step": "2 s"}, "simulation.output_step", "must not exceed"),
    ({"simulation.solver": "euler"}, "simulation.solver", "taylor, dop853, radau"),
    ({"simulation.tolerance": "1e-14"}, "simulation.tolerance", "plain number"),
    ({"simulation.tolerance": 1.0}, "simulation.tolerance", "[1e-16, 1e-3]"),
    ({"earth.preset": "mars"}, "earth.preset", "paper, wgs84"),
    ({"earth.rate": "1 m"}, "earth.rate", "angular rate"),
    ({"base.latitude": _DELETE}, "base.latitude", "required key is missing"),
    ({"rotor": _DELETE}, "rotor", "required key is missing"),
    ({"base": 5}, "base", "expected a table"),
    ({"rotor.density": "7800 kg/m^3"}, "rotor", "exactly one of mass or density; got both"),
    ({"rotor.mass": _DELETE}, "rotor", "got neither"),
    (
        {"rotor.axial_inertia": "2e-4 kg m^2", "rotor.equatorial_inertia": "1e-4 kg m^2"},
        "rotor.height",
        "not used",
    ),
    (
        {
            "rotor": {
                "axial_inertia": "3e-4 kg m^2",
                "equatorial_inertia": "1e-4 kg m^2",
                "spin": "1 rpm",
                "mass": "1 kg",
            }
        },
        "rotor",
        "triangle inequality",
    ),
    (
        {
            "rotor": {
                "axial_inertia": "2e-4 kg m^2",
                "equatorial_inertia": "1e-4 kg m^2",
                "spin": "1 rpm",
            }
        },
        "pendulum.mass",
        "is required",
    ),
    ({"pendulum.mass": "-0.1 kg"}, "pendulum.mass", "must not be negative"),
    ({"base.acceleration": ["1 m/s^2", "1 m/s^2"]}, "base.acceleration", "list of 3"),
    (
        {"base.acceleration": ["1 m/s^2", "1 m/s", "0 m/s^2"]},
        "base.acceleration[1]",
        "expected an acceleration",
    ),
    ({"base.follow_latitude": "yes"}, "base.follow_latitude", "true or false"),
    (
        {"damping.ballistic": "2e-5 N*m/rad", "damping.ballistic_lag": "-1 s"},
        "damping.ballistic_lag",
        "must not be negative; got -1 s",
    ),
    ({"damping.ballistic": "2e-5 N*m/rad"}, "damping.ballistic_lag", "must be positive when"),
    ({"damping.ballistic": "1 s"}, "damping.ballistic", "expected a torque per radian"),
    ({"damping.ballistic_offset": "0.05"}, "damping.ballistic_offset", "a plain number"),
    ({"damping.ballistic_lag": "10 m"}, "damping.ballistic_lag", "expected a duration"),
    ({"name": ""}, "name", "non-empty"),
    ({"name": 3}, "name", "expected a string"),
]


@pytest.mark.parametrize(
    ("changes", "key", "fragment"), ERRORS, ids=[e[1] + ":" + e[2][:20] for e in ERRORS]
)
def test_each_error_is_one_line_naming_the_key(
    changes: dict[str, Any], key: str, fragment: str
) -> None:
    table = copy.deepcopy(paper_table())
    for path, value in changes.items():
        _set(table, path, value if value is _DELETE else copy.deepcopy(value))
    with pytest.raises(ScenarioError) as info:
        parse_scenario(table, source="x.toml")
    exc = info.value
    message = str(exc)
    assert isinstance(exc, InputError)
    assert exc.key == key
    assert message.startswith(f"x.toml: {key}: "), message
    assert fragment in message, message
    assert "\n" not in message


def test_malformed_toml_names_file_and_line(tmp_path: Path) -> None:
    path = tmp_path / "broken.toml"
    path.write_text(PAPER.read_text(encoding="utf-8").replace("[base]", "[base"), encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    message = str(info.value)
    assert message.startswith(f"{path}: malformed TOML: ")
    assert re.search(r"line \d+", message)
    assert "\n" not in message


def test_unreadable_files(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="cannot read the file"):
        load_scenario(tmp_path / "missing.toml")
    binary = tmp_path / "binary.toml"
    binary.write_bytes(b"name = '\xff\xfe'\n")
    with pytest.raises(ScenarioError, match="cannot read the file"):
        load_scenario(binary)


def test_docs_example_is_the_paper_file() -> None:
    # The format document shows the paper's example in full: it must parse, and to the
    # same scenario as examples/paper.toml, so the two cannot drift apart.
    blocks = re.findall(r"```toml\n(.*?)```", DOCS.read_text(encoding="utf-8"), re.DOTALL)
    assert blocks, "docs/scenario-format.md has no TOML example"
    assert parse_scenario(blocks[0]) == load_scenario(PAPER)


def test_docs_mention_every_key() -> None:
    # Every key of a fully populated scenario is documented.
    text = DOCS.read_text(encoding="utf-8")
    keys = set(re.findall(r"^\s*([a-z_]+)\s*=", scenario_to_toml(inertia_scenario()), re.M))
    keys |= {"preset", "height", "density", "duration", "acceleration", "speed", "kind"}
    missing = sorted(k for k in keys if f"`{k}`" not in text)
    assert not missing, f"undocumented keys: {missing}"


def test_liquid_ballistic_keys_read_to_si_and_round_trip() -> None:
    table = copy.deepcopy(paper_table())
    _set(table, "damping.ballistic", "0.02 mN*m/rad")
    _set(table, "damping.ballistic_offset", 0.05)
    _set(table, "damping.ballistic_lag", "15 min")
    sc = parse_scenario(table)
    dmp = sc.instrument.damping
    assert (dmp.ballistic, dmp.ballistic_offset, dmp.ballistic_lag) == pytest.approx(
        (2e-5, 0.05, 900.0), rel=1e-12
    )
    assert parse_scenario(scenario_to_toml(sc)) == sc
    assert scenario_to_dict(sc)["damping"]["ballistic_lag_s"] == pytest.approx(900.0)


def test_inner_gimbal_is_read_like_every_vector() -> None:
    # [parts].inner_gimbal goes through the loader's one reader of 3-vectors: units
    # converted, and a wrong length is one line that names the key.
    base = PAPER.read_text()
    good = parse_scenario(base + '\n[parts]\ninner_gimbal = ["1 g*cm^2", "2 g*cm^2", "0 kg*m^2"]\n')
    assert good.instrument.parts.inner_gimbal == pytest.approx((1e-7, 2e-7, 0.0))
    with pytest.raises(ScenarioError, match=r"parts.inner_gimbal.*expected a list of 3 moments"):
        parse_scenario(base + '\n[parts]\ninner_gimbal = ["1 g*cm^2"]\n')


def test_an_unread_simulation_table_still_refuses_an_unknown_key(tmp_path: Path) -> None:
    """An analysis that integrates nothing leaves ``[simulation]`` unread (its values are
    not checked), but a misspelt key there is still the file's error, for every command."""
    text = PAPER.read_text(encoding="utf-8") + '\ncolour = "red"\n'
    path = tmp_path / "s.toml"
    path.write_text(text, encoding="utf-8")
    for simulation in (True, False):
        with pytest.raises(ScenarioError, match=r"simulation\.colour: unknown key 'colour'"):
            load_scenario(path, simulation=simulation)
    # Its values stay unread: a duration no run could have is no error then.
    bad = text.replace('colour = "red"', 'duration = "-1 s"').replace('duration = "1 s"\n', "")
    path.write_text(bad, encoding="utf-8")
    assert load_scenario(path, simulation=False).simulation.duration > 0
