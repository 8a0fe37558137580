"""The intercardinal rolling error: the periodic motion of the full equations (harmonic
balance) against the classical second-order formula and against simulations."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.analysis.marine.rolling import (
    SAMPLES,
    PeriodicMotionError,
    RollingMotion,
    measured_rolling_error,
    periodic_motion,
    rolling_error,
    rolling_error_table,
    rolling_scenario,
)
from gyrocompass.analysis.steady.modes import modes
from gyrocompass.io import load_scenario
from gyrocompass.model import BaseMotion, Damping, Earth, Gyrocompass, InputError, Rotor, Scenario

EXAMPLES = Path(__file__).parents[3] / "examples"
SEVENTY = math.radians(70.0)


def certify_at(latitude: float = SEVENTY, **instrument: object) -> Scenario:
    sc = load_scenario(EXAMPLES / "certify.toml")
    inst = replace(sc.instrument, **instrument)  # type: ignore[arg-type]
    return replace(sc, instrument=inst, base=replace(sc.base, latitude=latitude))


def fast_settling() -> Scenario:
    """A rotor spun at 100 rad/s (nutation 100 rad/s, 160 times a 10-s roll: inside the
    averaged model's rule) with four times the Schuler pendulosity at 45 deg (slow
    period 44 min) and damping in tilt at a damping ratio 0.3, so that the swing the
    rolling starts decays by e^-8 in 3 h.  Damping in tilt makes the nutation grow at
    c_t/2H (a circulatory torque); a little viscous damping at the inner gimbal keeps it
    stable, so that the exact solution settles too."""
    earth = Earth.preset("wgs84")
    phi = math.radians(45.0)
    h = 1e-2
    ml = 4.0 * h / (earth.radius * earth.rate * math.cos(phi))
    inst = Gyrocompass(Rotor(1e-4, 1e-4, 100.0, mass=1.0), ml)
    bare = Scenario(inst, BaseMotion(latitude=phi), earth, name="fast")
    tilt = 2.0 * h * 0.3 * modes(bare).slow_angular_frequency
    inst = replace(inst, damping=Damping(tilt=tilt, inner_viscous=2e-6))
    return replace(bare, instrument=inst)


def roll(amplitude_deg: float, period: float = 6.0, height: float = 2.0) -> RollingMotion:
    return RollingMotion(period, math.radians(amplitude_deg), 0.0, 0.0, height)


@pytest.mark.parametrize("course_deg", [0.0, 30.0, 45.0, 90.0, 135.0])
def test_periodic_motion_against_the_classical_formula(course_deg: float) -> None:
    # examples/certify.toml at 70 deg, rolling 0.5 deg: the classical formula keeps the
    # second order in the tilt, so its relative error is O(A^2) = 8e-5 plus
    # O(m l g/(H nu)) = 3e-2 times terms that average out for roll alone; measured
    # 1.7e-4..3.6e-4 of the error.  On cardinal headings the error (2.4e-3 rad) comes
    # only from the latitude error's turn of the axis off the ship's axes, and the
    # measured difference, 3.5e-6 rad, is the formula's O(A^2) of the turned terms:
    # 1e-3 relative or 1e-5 rad bounds both.
    r = rolling_error(certify_at(), roll(0.5), math.radians(course_deg))
    assert r.error == pytest.approx(r.classical_error, rel=1e-3, abs=1e-5)
    assert r.iterations < 10


def test_single_rotor_error_vanishes_on_cardinal_headings_and_peaks_between() -> None:
    # Undamped (no latitude error), the settle point is the meridian: the rectified
    # torque goes as sin 2K, nil on cardinal headings (to rounding, 1e-12 rad), equal
    # and opposite on 45 and 135 deg (to 1e-3: the error itself turns the axis, O(error)).
    bare = certify_at(damping=Damping())
    courses = [math.radians(k) for k in (0.0, 45.0, 90.0, 135.0)]
    table = rolling_error_table(bare, [6.0], courses, roll=math.radians(0.5), height=2.0)
    err = table.array("error")[0]
    assert np.all(np.abs(err[[0, 2]]) < 1e-12)
    assert err[1] > 0.01
    assert err[3] == pytest.approx(-err[1], rel=1e-3)
    # At a fixed height the lever arm's share, 2 h nu^2, falls as 1/T^2.
    slower = rolling_error(bare, roll(0.5, period=12.0), courses[1])
    assert 0.0 < slower.error < err[1]


def test_fixed_acceleration_makes_the_error_independent_of_the_period() -> None:
    # The standards state the rolling test by its horizontal acceleration: h nu^2 is then
    # fixed, and so is the second-order error; the periodic motion keeps it to 1e-6.
    table = rolling_error_table(
        certify_at(),
        [6.0, 9.0, 15.0],
        [math.radians(45.0)],
        roll=math.radians(1.0),
        acceleration=0.044,
    )
    err = table.array("error")[:, 0]
    np.testing.assert_allclose(err, err[0], rtol=1e-6)
    heights = [row[0].motion.height for row in table.errors]
    assert heights[2] / heights[0] == pytest.approx((15.0 / 6.0) ** 2)


def test_harmonic_balance_is_converged_in_its_samples() -> None:
    # The periodic motion's harmonics fall as powers of the tilt: 32 and 64 samples give
    # the same mean to 1e-11 rad at the clause's 5 deg roll and pitch.
    motion = RollingMotion.with_acceleration(6.0, math.radians(5.0), math.radians(5.0), 0.0, 0.22)
    k = math.radians(45.0)
    a = rolling_error(certify_at(), motion, k)
    b = rolling_error(certify_at(), motion, k, samples=64)
    assert a.mean == pytest.approx(b.mean, abs=1e-11)
    assert a.swing == pytest.approx(b.swing, abs=1e-9)


def test_the_averaged_model_settles_at_the_predicted_error() -> None:
    # Settled at alpha* on a level deck, then rolling 0.5 deg at 10 s on heading 45 deg
    # for 3 h; mean over the last 42 min (252 roll periods).  Measured against the
    # periodic motion: 3.12534 against 3.12499 deg (1.1e-4 relative), against the
    # classical formula's 3.12589 deg (-1.8e-4): the averaged model's O((nu/omega_n)^2)
    # = 4e-5 and the e^-8 of the swing left.  Bounds about three times those.
    sc = fast_settling()
    motion = roll(0.5, period=10.0, height=3.0)
    k = math.radians(45.0)
    predicted = rolling_error(sc, motion, k)
    measured = measured_rolling_error(sc, motion, k, duration=3 * 3600.0, window=2520.0)
    assert measured.model.startswith("averaged")
    assert measured.error == pytest.approx(predicted.error, rel=3e-4)
    assert measured.error == pytest.approx(predicted.classical_error, rel=5e-4)
    assert math.degrees(predicted.error) > 3.0


@pytest.mark.slow
def test_the_exact_model_settles_at_the_predicted_error() -> None:
    # The same on the exact solution (3.12526 deg measured, 8.5e-5 relative from the
    # periodic motion): the nutation is resolved, so this checks the periodic motion
    # and the averaged model at once.
    sc = fast_settling()
    motion = roll(0.5, period=10.0, height=3.0)
    k = math.radians(45.0)
    predicted = rolling_error(sc, motion, k)
    measured = measured_rolling_error(
        sc, motion, k, duration=3 * 3600.0, window=2520.0, model="exact"
    )
    assert measured.error == pytest.approx(predicted.error, rel=3e-4)


def test_bad_motion_is_one_line() -> None:
    with pytest.raises(InputError, match=r"period must be a positive number of s; got -6"):
        RollingMotion(-6.0, 0.1, 0.0, 0.0, 1.0)
    with pytest.raises(InputError, match="needs a roll or a pitch amplitude"):
        RollingMotion(6.0, 0.0, 0.0, 0.0, 1.0)
    with pytest.raises(InputError, match="whole roll period"):
        measured_rolling_error(certify_at(), roll(0.5), 0.0, duration=100.0, window=1.0)


def test_no_periodic_motion_is_a_failed_search_not_bad_input() -> None:
    # A start that is not a number: Newton's first step is not finite, and the search
    # stops at once.  The scenario is valid, so the command line exits with 1, not 2.
    rolling = rolling_scenario(certify_at(), roll(5.0), math.radians(45.0))
    start = np.full((4, SAMPLES), np.nan)
    with pytest.raises(PeriodicMotionError, match="no periodic motion found at the 6-s") as err:
        periodic_motion(rolling, 6.0, start=start)
    assert not isinstance(err.value, InputError)
