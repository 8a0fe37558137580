"""The heading error in a seaway: the run's statistics, the sine-wave equivalent, the
seeds' Monte Carlo (on the small instrument: a slow nutation keeps the exact runs short)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from gyrocompass.analysis.marine.seaway import (
    WINDOW,
    equivalent_rolling_motion,
    running_mean,
    seaway_errors,
    seaway_run,
)
from gyrocompass.model import InputError
from gyrocompass.model.sea import ParametricRao, Response, SeaState, Spectrum
from small_instruments import at_rest, damped

RESPONSE = Response((("roll", ParametricRao(12.0, 0.1)), ("pitch", ParametricRao(6.0, 0.3))))


def _in_sea(sea: SeaState, course: float = math.radians(45.0)):  # type: ignore[no-untyped-def]
    scenario = at_rest(damped(), speed=5.0, course=course)
    base = replace(scenario.base, sea=sea, lever_arm=(0.0, 0.0, 10.0))
    return replace(scenario, base=base)


def test_sine_equivalent_of_a_regular_wave_is_its_motion() -> None:
    sea = SeaState(Spectrum("regular", 2.0, tp=9.0), math.radians(135.0), RESPONSE, components=1)
    scenario = _in_sea(sea)
    roll, pitch = scenario.base.oscillations
    motion = equivalent_rolling_motion(scenario)
    # One component: the same variance is the same amplitude, the mean period its period,
    # the cross-spectrum's phase the pitch's lead (to rounding).
    assert motion.roll == pytest.approx(abs(roll.amplitude), rel=1e-12)
    assert motion.pitch == pytest.approx(abs(pitch.amplitude), rel=1e-12)
    assert motion.period == pytest.approx(roll.period, rel=1e-12)
    lead = math.remainder(pitch.phase - roll.phase, 2 * math.pi)
    assert math.remainder(motion.pitch_phase - lead, 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    assert motion.height == 10.0


def test_running_mean() -> None:
    t = np.arange(0.0, 10.0, 1.0)
    rm = running_mean(t, t.copy(), 3.0)
    assert np.all(np.isnan(rm[:2]))
    np.testing.assert_allclose(rm[2:], t[2:] - 1.0, rtol=0, atol=1e-12)  # exact sums


def test_seaway_run_and_its_statistics() -> None:
    sea = SeaState(Spectrum("jonswap", 3.0, tp=9.0), math.radians(135.0), RESPONSE, components=6)
    run = seaway_run(_in_sea(sea), duration=WINDOW + 300.0, run_in=120.0)
    after = run.t >= 120.0
    assert run.trajectory.completed
    # The nutation of the small instrument (10 rad/s) is too slow for the averaged
    # model's rule against the waves' 0.7 rad/s: auto runs the exact model.
    assert run.trajectory.model == "exact"
    assert run.mean == pytest.approx(float(np.mean(run.heading_error[after])), rel=1e-12)
    assert run.std == pytest.approx(float(np.std(run.heading_error[after])), rel=1e-12)
    ok = np.isfinite(run.running_mean) & (run.t >= 120.0 + WINDOW)
    assert abs(run.worst_window_mean) == pytest.approx(np.max(np.abs(run.running_mean[ok])))
    # The deck angles are the sea's: 6 components each of roll and pitch.
    assert np.std(run.roll) > 0.0 and len(run.t) == len(run.roll)
    # The sea moves the compass off its settle point.
    assert run.std > 0.0


def test_seaway_errors_over_seeds_and_courses() -> None:
    sea = SeaState(Spectrum("jonswap", 3.0, tp=9.0), math.radians(135.0), RESPONSE, components=4)
    cells = seaway_errors(_in_sea(sea), [0.0, math.radians(45.0)], [1, 2], duration=WINDOW)
    assert [c.seeds for c in cells] == [(1, 2), (1, 2)]
    for c in cells:
        # Different seeds, different seas: different means (and a spread between them).
        assert c.mean[0] != c.mean[1] and c.seed_spread > 0.0
        assert math.isfinite(c.sine_error)
        assert c.to_dict()["models"] == ["exact"]


def test_refusals() -> None:
    scenario = at_rest(damped())
    with pytest.raises(InputError, match="needs a sea state"):
        seaway_errors(scenario, [0.0], [0])
    sea = SeaState(Spectrum("jonswap", 3.0, tp=9.0), 0.0, RESPONSE, components=2)
    with pytest.raises(InputError, match="at least its run-in"):
        seaway_run(_in_sea(sea), duration=WINDOW, run_in=60.0)


def test_settling_in_a_seaway_beside_a_quiet_sea() -> None:
    from gyrocompass.analysis.marine.seaway import seaway_settling
    from gyrocompass.model import InitialState

    sea = SeaState(Spectrum("jonswap", 2.0, tp=9.0), math.radians(135.0), RESPONSE, components=3)
    scenario = _in_sea(sea)
    scenario = replace(scenario, initial=InitialState(alpha=math.radians(5.0)))
    st = seaway_settling(scenario, duration=6 * 3600.0)
    # The small damped instrument settles in about 4.4 h from a few degrees on a quiet
    # sea (small_instruments.damped; measured 4.1 h); in the seaway it settles too
    # (measured 4.6 h), off the quiet settle point by far more than the band (the
    # rectified error of this light rotor, H = 0.01 N m s, measured -38 deg).
    assert st.quiet.settled and 2 * 3600.0 < st.quiet.time < 6 * 3600.0
    assert st.seaway.settled
    assert abs(sum(st.seaway.readings) / 3) > 10 * st.seaway.band
    assert st.models == ("exact", "exact")
