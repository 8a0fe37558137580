"""A sweep's size and each point's run are refused before any work, as ``simulate``
refuses a single run: one line naming the sweep file and the key."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from gyrocompass.io import ScenarioError, load_scenario
from gyrocompass.sweep import evaluate_point, parse_sweep
from gyrocompass.sweep.limits import MAX_POINTS, check_run
from sweep_files import PAPER


def refused(text: str) -> str:
    with pytest.raises(ScenarioError) as info:
        parse_sweep(text, source="s.toml")
    message = str(info.value)
    assert "\n" not in message
    return message


def sweep(grid: str, outputs: str = '["simulate"]', extra: str = "") -> str:
    return f"scenario = {PAPER!r}\noutputs = {outputs}\n{extra}\n[grid]\n{grid}\n"


def test_a_sweep_of_a_million_million_points_is_refused_naming_the_grid() -> None:
    # Four axes of 1000 values: 1e12 points, refused before a single value is checked.
    axes = "\n".join(
        f'"{key}" = {{ start = "1 {unit}", stop = "2 {unit}", num = 1000 }}'
        for key, unit in (
            ("base.latitude", "deg"),
            ("base.course", "deg"),
            ("base.speed", "m/s"),
            ("pendulum.offset", "mm"),
        )
    )
    assert refused(sweep(axes, '["modes"]')) == (
        "s.toml: grid: the sweep has 1,000,000,000,000 points (1000 x 1000 x 1000 x 1000 "
        f"grid values x 1 samples), more than the {MAX_POINTS:,} a sweep may have; use fewer "
        "values or samples"
    )
    # One axis of 1e12 values is refused before its values are made (no MemoryError).
    one = '"base.latitude" = { start = "1 deg", stop = "2 deg", num = 1000000000000 }'
    assert refused(sweep(one, '["modes"]')) == (
        "s.toml: grid.base.latitude.num: expected at most the 1,000,000 values a grid axis "
        "may have; got 1,000,000,000,000"
    )


def test_more_chunks_than_part_files_can_be_numbered_is_refused_naming_chunk() -> None:
    axis = (
        '"base.latitude" = { start = "1 deg", stop = "2 deg", num = 1000 }\n'
        '"base.course" = { start = "1 deg", stop = "2 deg", num = 2000 }'
    )
    assert refused(sweep(axis, '["modes"]', "chunk = 1")).startswith(
        "s.toml: chunk: the sweep's 2,000,000 points make 2,000,000 chunks of 1, more than "
        "the 1,000,000"
    )


@pytest.mark.parametrize(
    ("grid", "start"),
    [
        (
            '"simulation.duration" = ["1 s", "1e12 s"]',
            "s.toml: grid.simulation.duration: the run is estimated at 2.9e+15",
        ),
        (
            '"simulation.output_step" = ["1e-12 s"]',
            "s.toml: grid.simulation.output_step: 1e-12 s over 1 s gives 1,000,000,000,001 "
            "samples, more than the 10,000,000 a run may have",
        ),
    ],
)
def test_a_point_whose_run_is_out_of_reach_is_refused_before_any_work(
    grid: str, start: str
) -> None:
    assert refused(sweep(grid)).startswith(start)


def test_the_base_scenario_s_own_settings_are_checked_naming_its_file(tmp_path: Path) -> None:
    base = tmp_path / "long.toml"
    text = Path(PAPER).read_text(encoding="utf-8")
    base.write_text(text.replace('duration = "1 s"', 'duration = "1e12 s"'), encoding="utf-8")
    grid = '"base.course" = ["0 deg", "90 deg"]'
    message = refused(sweep(grid).replace(repr(PAPER), repr(str(base))))
    # The key at fault is the base file's: no axis of the sweep sets it.
    assert message.startswith(f"{base}: simulation.duration: the run is estimated at 2.9e+15")
    # An axis that sets it replaces the base's value: the sweep is within reach, and
    # the other axes' values are not blamed for the base's duration.
    axis = '"simulation.duration" = ["1 s", "2 s"]\n"base.course" = ["0 deg"]'
    parse_sweep(sweep(axis).replace(repr(PAPER), repr(str(base))), source="s.toml")


def test_settling_runs_are_checked_with_their_own_reading_step() -> None:
    # simulated_settling reads every 60 s whatever the output step: a 1e12 s run gives
    # 1.7e10 readings, more than a run may have; simulate's own limit names the duration.
    grid = '"simulation.duration" = ["1e12 s"]'
    assert refused(sweep(grid, '["settling"]')).startswith(
        "s.toml: grid.simulation.duration: 60 s over 1e+12 s gives 16,666,666,668 samples"
    )


def test_a_combination_out_of_reach_is_that_point_s_error_not_a_run_without_end() -> None:
    # Each value alone is within reach; together (10^6 s at 20 times the spin) the
    # estimate is 5.8e10 Taylor steps (5 a nutation period of 2 pi/73000 s): the point's
    # row says why, and nothing is integrated.
    grid = '"simulation.duration" = ["1 s", "1e6 s"]\n"rotor.spin" = ["20000 rpm", "4e5 rpm"]'
    sw = parse_sweep(sweep(grid), source="s.toml")
    row = evaluate_point(sw, 3)
    assert row["simulate.alpha"] is None
    assert str(row["error"]).startswith(
        "simulate: simulation.duration: the run is estimated at 5.81e+10 integrator steps"
    )
    assert row["simulate.steps"] is None


def test_check_run_passes_a_run_within_reach() -> None:
    scenario = load_scenario(PAPER)
    check_run(scenario)  # the paper's 1 s run: about 2900 steps, 9 ms at the reference speed
    long = replace(scenario, simulation=replace(scenario.simulation, duration=1e9))
    with pytest.raises(ScenarioError, match=r"^simulation.duration: the run is estimated"):
        check_run(long)
