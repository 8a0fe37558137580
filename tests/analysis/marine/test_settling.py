"""Settle point, latitude error and decay of the damping designs, against the classical
formulas; the settling of simulated run-ups."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from gyrocompass.analysis.marine.settling import (
    SETTLE_BAND,
    classical_latitude_error,
    settle_point,
    settling_time,
)
from gyrocompass.model import Damping, InitialState, InputError
from gyrocompass.solvers import simulate
from small_instruments import EARTH, at_rest, damped, tuned


@pytest.mark.parametrize("latitude", [20.0, 45.0, 70.0])
def test_latitude_error_of_damping_in_tilt(latitude: float) -> None:
    # Classically alpha* = -(c_t/mlg) tan(phi).  The exact balance is
    # H w_h sin(alpha*) = -c_t sin(beta*) with mlg + H w_h in the denominator of beta*;
    # what is left (cos(beta*) factors, beta* ~ 1e-3 rad) is O(1e-6) relative.
    sc = at_rest(damped(0.02), math.radians(latitude))
    sp = settle_point(sc)
    inst = sc.instrument
    mlg = inst.pendulosity * EARTH.gravity
    w_h = EARTH.rate * math.cos(sc.base.latitude)
    classical = -0.02 * math.tan(sc.base.latitude)
    assert sp.classical_latitude_error == pytest.approx(classical, rel=1e-12)
    expected = math.asin(classical * mlg / (mlg + inst.angular_momentum * w_h))
    assert sp.latitude_error == pytest.approx(expected, rel=1e-5)
    assert sp.latitude_error != pytest.approx(classical, rel=1e-4)  # the correction shows


def test_decay_rate_of_damping_in_tilt_is_ct_over_2h() -> None:
    # The 2x2 precession system has trace -c_t/H, so sigma = c_t/(2H) to leading order
    # in the damping ratio (zeta ~ 0.13 here: corrections of order zeta^2, within 3 %).
    inst = damped()
    sp = settle_point(at_rest(inst))
    assert sp.decay_rate == pytest.approx(inst.damping.tilt / (2 * inst.angular_momentum), rel=3e-2)
    assert 0.0 < sp.swing_ratio < 1.0


def test_no_damping_no_decay_and_no_latitude_error() -> None:
    sp = settle_point(at_rest(tuned()))
    assert abs(sp.decay_rate) < 1e-12
    assert abs(sp.latitude_error) < 1e-12
    assert sp.predicted_settle_time(math.radians(5.0)) == math.inf


@pytest.mark.parametrize(
    "damping",
    [Damping(azimuth=0.05), Damping(outer_viscous=0.05), Damping(inner_viscous=0.05)],
    ids=["azimuth", "outer", "inner"],
)
def test_rate_damping_decays_without_latitude_error(damping: Damping) -> None:
    sp = settle_point(at_rest(replace(tuned(), damping=damping)))
    assert sp.decay_rate > 1e-6
    assert abs(sp.latitude_error) < 1e-12


def test_latitude_error_needs_a_pendulum() -> None:
    with pytest.raises(InputError, match=r"pendulum\.offset > 0"):
        classical_latitude_error(at_rest(replace(tuned(), offset=0.0)))


def test_settling_time_of_a_decaying_swing() -> None:
    # x = A exp(-s t) cos(w t): three readings 30 min apart fit in 0.7 deg once the
    # envelope's spread over them is below it; the first such t3 is found to one step.
    t = np.arange(0.0, 12 * 3600.0 + 1.0, 60.0)
    a, s, w = math.radians(5.0), 2e-4, 2 * math.pi / 5064.0
    x = a * np.exp(-s * t) * np.cos(w * t)
    res = settling_time(t, x)
    assert res.settled
    i = int(res.time / 60.0)
    window = [x[i - 60], x[i - 30], x[i]]
    assert max(window) - min(window) <= SETTLE_BAND
    earlier = [x[i - 61], x[i - 31], x[i - 1]]
    assert max(earlier) - min(earlier) > SETTLE_BAND
    assert not settling_time(t, a * np.cos(w * t)).settled


def test_settling_time_needs_whole_intervals() -> None:
    with pytest.raises(InputError, match="whole number"):
        settling_time(np.arange(0.0, 7200.0, 70.0), np.zeros(103))


def test_damped_instrument_settles_and_undamped_does_not() -> None:
    # 6 h run-ups from a 5 deg heading error at 45 deg: the damped instrument's envelope
    # (sigma = 1.9e-4 1/s) falls below the band within ~4.5 h; the undamped one swings
    # +-5 deg for ever.
    results = {}
    for name, inst in (("damped", damped()), ("undamped", tuned())):
        sc = replace(at_rest(inst), initial=InitialState(alpha=math.radians(5.0)))
        run = simulate(sc, duration=6 * 3600.0, output_step=60.0)
        assert run.completed
        results[name] = settling_time(run.t, run.alpha)
        if name == "damped":
            sp = settle_point(sc)
            final = run.alpha[-1]
            assert abs(final - sp.alpha) < math.radians(0.35)
    assert results["damped"].settled and results["damped"].time < 6 * 3600.0
    assert not results["undamped"].settled
