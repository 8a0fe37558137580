"""Sweep files: axes, points, seeded draws, and one clear line for every bad file."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.io import ScenarioError, load_scenario
from gyrocompass.sweep import load_sweep, parse_sweep
from sweep_files import PAPER


def sweep_text(body: str, outputs: str = '["modes"]') -> str:
    return f"scenario = {PAPER!r}\noutputs = {outputs}\n{body}"


def test_grid_points_are_the_base_scenario_with_the_values_put_in(grid_file: Path) -> None:
    sw = load_sweep(grid_file)
    assert sw.shape == (3, 4) and sw.n_points == 12 and sw.n_chunks == 6
    base = load_scenario(PAPER)
    # Point 7 = latitude index 1 (40 deg), course index 3 (4.5 rad): last axis fastest.
    overrides, inputs = sw.point(7)
    assert overrides == {"base.latitude": "40.0 degree", "base.course": "4.5 rad"}
    assert inputs["base.latitude"] == pytest.approx(math.radians(40.0), rel=1e-15)
    assert inputs["base.course"] == 4.5
    expected = replace(
        base,
        base=replace(base.base, latitude=math.radians(40.0), course=4.5),
        name="grid[7]",
    )
    got = sw.scenario(7)
    # pint's degree conversion and math.radians may differ in the last bit.
    assert got.base.latitude == pytest.approx(expected.base.latitude, rel=1e-15)
    assert replace(got, base=replace(got.base, latitude=expected.base.latitude)) == expected


def test_nested_tables_log_scale_and_units_in_si() -> None:
    text = sweep_text(
        """
[grid]
rotor.spin = { start = "10000 rpm", stop = "40000 rpm", num = 3, scale = "log" }
"simulation.tolerance" = [1e-12, 1e-14]
"base.coriolis" = [true, false]
"""
    )
    sw = parse_sweep(text)
    spin, tol, coriolis = sw.grid
    assert spin.key == "rotor.spin" and spin.unit == "rad/s"
    # geomspace: the middle value is the geometric mean, 20000 rpm.
    assert spin.columns[1] == pytest.approx(20000 * 2 * math.pi / 60, rel=1e-14)
    assert (tol.dtype, tol.unit, coriolis.dtype) == ("float64", "", "bool")
    sc = sw.scenario(sw.n_points - 1)
    assert sc.instrument.rotor.spin_rate == pytest.approx(40000 * 2 * math.pi / 60, rel=1e-14)
    assert sc.simulation.tolerance == 1e-14 and sc.base.coriolis is False


def test_draws_are_seeded_per_point_and_follow_their_distributions() -> None:
    text = sweep_text(
        """
samples = 4000
seed = 7
[random]
"pendulum.offset" = { distribution = "uniform", low = "0.05 mm", high = "0.2 mm" }
"base.speed" = { distribution = "normal", mean = "10 kn", std = "1 kn" }
"rotor.spin" = { distribution = "log-uniform", low = "10000 rpm", high = "40000 rpm" }
"""
    )
    sw = parse_sweep(text)
    draws = np.array([list(sw.point(i)[1].values()) for i in range(sw.n_points)])
    offset, speed, spin = draws.T
    n = len(draws)
    assert offset.min() >= 0.05e-3 and offset.max() <= 0.2e-3
    # Means within 4 standard errors (uniform: sd = width/sqrt(12)).
    assert abs(offset.mean() - 0.125e-3) < 4 * 0.15e-3 / math.sqrt(12 * n)
    knot = 1852.0 / 3600.0
    assert abs(speed.mean() - 10 * knot) < 4 * knot / math.sqrt(n)
    assert abs(speed.std() - knot) < 4 * knot / math.sqrt(2 * n)
    # log-uniform: log(spin) is uniform between the logs of the ends.
    log_lo, log_hi = math.log(10000 * math.pi / 30), math.log(40000 * math.pi / 30)
    assert abs(np.log(spin).mean() - (log_lo + log_hi) / 2) < 4 * (log_hi - log_lo) / math.sqrt(
        12 * n
    )
    # A point's draw depends on the seed and its index only: not on the chunking.
    again = parse_sweep(text.replace("samples = 4000", "samples = 4000\nchunk = 3"))
    assert again.point(1234) == sw.point(1234)
    other = parse_sweep(text.replace("seed = 7", "seed = 8"))
    assert other.point(1234) != sw.point(1234)
    assert other.fingerprint() != sw.fingerprint()


def test_inline_scenario_and_a_grid_with_draws_at_each_point() -> None:
    text = """
outputs = ["equilibrium.alpha"]
samples = 3
[scenario]
rotor = { radius = "3 cm", height = "2 cm", mass = "0.46 kg", spin = "20000 rpm" }
pendulum = { offset = "0.1 mm" }
base = { latitude = "60 deg", speed = "10 kn" }
[grid]
"base.latitude" = ["0 deg", "30 deg"]
[random]
"initial.alpha" = { distribution = "normal", mean = "0 deg", std = "1 deg" }
"""
    sw = parse_sweep(text)
    assert sw.n_points == 2 * 3
    overrides, inputs = sw.point(4)  # grid point 1, draw 1
    assert overrides["base.latitude"] == "30 deg"
    assert sw.scenario(4).initial.alpha == pytest.approx(inputs["initial.alpha"], rel=1e-15)


BAD = [
    # (body, outputs, expected fragments of the one line)
    (
        '[grid]\n"rotor.spinn" = ["1 rpm"]',
        None,
        ["grid.rotor.spinn", "unknown key 'spinn'"],
    ),
    (
        '[grid]\n"base.latitude" = { start = 0, stop = 80, num = 3 }',
        None,
        ["grid.base.latitude", "with a unit", "bare number 0.0"],
    ),
    (
        'samples = 2\n[random]\n"base.speed" = { distribution = "uniform", low = 1, high = 2 }',
        None,
        ["random.base.speed", "with a unit", "bare number 1.0"],
    ),
    ('[grid]\n"base.latitude" = []', None, ["grid.base.latitude", "at least one value"]),
    (
        '[grid]\n"base.latitude" = { start = "0 deg", stop = "1 deg", num = 0 }',
        None,
        ["grid.base.latitude.num", "at least 1; got 0"],
    ),
    ("[grid]", None, ["grid", "at least one key"]),
    ('[grid]\n"base.latitude" = ["100 deg"]', None, ["grid.base.latitude", "100"]),
    (
        '[grid]\n"base.speed" = { start = "1 km/h", stop = "2 kg", num = 2 }',
        None,
        ["grid.base.speed.stop", "units of"],
    ),
    (
        '[grid]\n"base.latitude" = ["1 deg"]',
        '["modes.nutation"]',
        ["unknown output 'modes.nutation'"],
    ),
    ('samples = 3\n[grid]\n"base.latitude" = ["1 deg"]', None, ["samples", "[random]"]),
    ('[grid]\n"base.legs[2].rate" = ["1 deg/s"]', None, ["base.legs[2].rate", "out of range"]),
    ('[grid]\n"base" = ["1 deg"]', None, ["grid.base", "names a table"]),
    (
        '[random]\n"base.speed" = { distribution = "gauss", mean = "1 kn", std = "1 kn" }',
        None,
        ["random.base.speed.distribution", "uniform, normal, log-uniform", "'gauss'"],
    ),
    ('frobnicate = 1\n[grid]\n"base.latitude" = ["1 deg"]', None, ["unknown key 'frobnicate'"]),
]


@pytest.mark.parametrize(("body", "outputs", "fragments"), BAD)
def test_a_bad_sweep_file_is_one_line_naming_the_file_and_key(
    tmp_path: Path, body: str, outputs: str | None, fragments: list[str]
) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(sweep_text(body, outputs or '["modes"]'), encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        load_sweep(path)
    message = str(info.value)
    assert "\n" not in message and message.startswith(str(path) + ": ")
    for fragment in fragments:
        assert fragment in message


def _refers_to(tmp_path: Path, scenario: Path) -> Path:
    sweep = tmp_path / f"refers-to-{scenario.stem}.toml"
    body = '[grid]\n"base.latitude" = ["1 deg"]\n'
    sweep.write_text(f'scenario = "{scenario}"\noutputs = ["modes"]\n{body}', encoding="utf-8")
    return sweep


def test_sweep_files_are_read_as_carefully_as_scenario_files(tmp_path: Path) -> None:
    # The scenario loader's guards hold for a sweep file and for the scenario it names:
    # only regular files (/dev/zero is refused, not read) and TOML nested too deeply
    # for the parser, each one line naming the file at fault.
    deep = tmp_path / "deep.toml"
    deep.write_text("x = " + "[" * 5000 + "]" * 5000 + "\n", encoding="utf-8")
    zero = Path("/dev/zero")
    nested = "malformed TOML: arrays or tables nested too deeply"
    cases = [
        (deep, f"{deep}: {nested}"),
        (zero, f"{zero}: cannot read the file: not a regular file (a character device)"),
        (_refers_to(tmp_path, deep), f"{deep}: {nested}"),
        (_refers_to(tmp_path, zero), f"{zero}: cannot read the file: not a regular file"),
    ]
    for path, start in cases:
        with pytest.raises(ScenarioError) as info:
            load_sweep(path)
        assert str(info.value).startswith(start) and "\n" not in str(info.value)
