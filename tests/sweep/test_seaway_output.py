"""The sweep output ``seaway``: the heading error's statistics over the second half of
the run, beside the sine-wave equivalent, and its refusals before any work."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from gyrocompass.model import InputError, SimulationSettings
from gyrocompass.model.sea import ParametricRao, Response, SeaState, Spectrum
from gyrocompass.sweep import OUTPUTS
from small_instruments import at_rest, damped


def _scenario(duration: float):  # type: ignore[no-untyped-def]
    sea = SeaState(
        Spectrum("jonswap", 3.0, tp=9.0),
        math.radians(135.0),
        Response((("roll", ParametricRao(12.0, 0.1)), ("pitch", ParametricRao(6.0, 0.3)))),
        seed=2,
        components=4,
    )
    scenario = at_rest(damped(), speed=5.0, course=math.radians(45.0))
    return replace(
        scenario,
        base=replace(scenario.base, sea=sea, lever_arm=(0.0, 0.0, 2.0)),
        simulation=SimulationSettings(duration=duration),
    )


def test_seaway_output_columns() -> None:
    out = OUTPUTS["seaway"]
    values = out.compute(_scenario(1200.0))
    assert set(values) == {c.name for c in out.columns}
    assert values["model"] == "exact"  # the small instrument's nutation is too slow
    for name in ("mean", "std", "worst_10min_mean", "sine_equivalent", "settle_point"):
        assert math.isfinite(values[name]), name  # type: ignore[arg-type]
    assert values["std"] > 0.0  # type: ignore[operator]


def test_seaway_output_refusals() -> None:
    check = OUTPUTS["seaway"].check
    assert check is not None
    with pytest.raises(InputError, match=r"simulation\.duration"):
        check(_scenario(900.0))
    quiet = _scenario(1200.0)
    with pytest.raises(InputError, match=r"base\.sea"):
        check(replace(quiet, base=replace(quiet.base, sea=None)))
