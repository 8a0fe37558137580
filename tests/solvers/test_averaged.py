"""The nutation-averaged model against the exact solution's nutation mean, and the rule
that picks between them."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from gyrocompass import Earth, Harmonic, InitialState, InputError, Leg, Scenario, simulate
from gyrocompass.analysis.marine.averaged_accuracy import compare_averaged
from gyrocompass.equations import System
from gyrocompass.model import Oscillation
from gyrocompass.paper.example import KMH, paper_scenario
from gyrocompass.solvers import MODELS, choose_model, guiding_centre

# Tolerances.  The neglected terms are O(eps^2) of the slow rates, eps = (slow rate) /
# (nutation frequency) <= 1e-4 here: below 1e-18 rad/s, nothing in a test's minutes.  What
# is left is the two integrations' error (tolerance 1e-14 relative to states of order 1,
# over ~10^5 exact steps per minute) and the nutation mean's quadrature, measured at
# 3e-15 .. 5e-11 rad (docs/voyages.md).  Each bound sits above that and far below what
# each part of the model carries, so dropping it fails the test: the first-order
# correction moves the steady example by ~3e-10 rad in a minute, the guiding centre's
# jump where a turn begins is ~1e-8 rad, the start's offset from the initial nutation
# 3e-6 rad with alpha_rate = 0.01 rad/s.
STEADY_TOL = 1e-12
MANOEUVRE_TOL = 1e-10


def with_base(s: Scenario, **kw: object) -> Scenario:
    return replace(s, base=replace(s.base, **kw))  # type: ignore[arg-type]


def test_steady_example_over_a_minute() -> None:
    c = compare_averaged(paper_scenario(), 60.0, windows=6)
    assert c.averaged.model == "averaged" and c.exact.model == "exact"
    assert len(c.t) == 6 and c.t[-1] == pytest.approx(60.0, abs=2e-3)
    # the spin axis moved by 2e-3 rad in that minute, the two agree to 1e-12 rad
    assert np.max(np.abs(c.exact_alpha)) > 1e-3
    assert c.max_abs_dalpha < STEADY_TOL
    assert c.max_abs_dbeta < STEADY_TOL


def _precession_rates(s: Scenario) -> np.ndarray:
    """The zeroth order u_a = -B0^-1 f(q, 0) at the start, from the exact equations with
    math (central differences are exact: f is quadratic in the rates)."""
    system = System(False)
    y, p = system.initial_state(s), system.parameters(s)

    def f(ad: float, bd: float) -> np.ndarray:
        return np.array(system.rhs(math, 0.0, [y[0], y[1], ad, bd, *y[4:]], p)[2:4])

    h = 1e-3
    b0 = np.column_stack([(f(h, 0) - f(-h, 0)) / (2 * h), (f(0, h) - f(0, -h)) / (2 * h)])
    return -np.linalg.solve(b0, f(0.0, 0.0))


def test_the_first_order_correction_is_needed() -> None:
    # u differs from the gyroscopic balance u_a by J_e/H times the precession's
    # acceleration and the quadratic inertia terms; over the minute that the model
    # matches the exact mean to STEADY_TOL, the difference adds up to far more.
    s = paper_scenario()
    tr = simulate(s, duration=60.0, model="averaged", times=[0.0, 60.0])
    u = np.array([tr.alpha_rate[0], tr.beta_rate[0]])
    assert 60.0 * np.max(np.abs(u - _precession_rates(s))) > 30 * STEADY_TOL
    assert np.max(np.abs(u - _precession_rates(s))) < 1e-6 * np.max(np.abs(u))


@pytest.mark.parametrize(
    ("legs", "duration"),
    [
        ((Leg.steady(10.0), Leg.turn(math.radians(210.0), math.radians(3.0))), 90.0),
        ((Leg.steady(10.0), Leg.turn(math.radians(120.0), math.radians(20.0))), 30.0),
        ((Leg.steady(10.0), Leg.speed_change(20.0 * KMH, 0.5)), 60.0),
    ],
    ids=["turn-3deg/s", "turn-20deg/s", "speed-change"],
)
def test_manoeuvres(legs: tuple[Leg, ...], duration: float) -> None:
    s = with_base(paper_scenario(), legs=legs)
    c = compare_averaged(s, duration, windows=8)
    assert c.max_abs_dalpha < MANOEUVRE_TOL
    assert c.max_abs_dbeta < MANOEUVRE_TOL


def test_a_turn_moves_the_guiding_centre() -> None:
    # Where the turn begins the base acceleration jumps (v dK/dt = 0.97 m/s^2 here): the
    # guiding centre jumps by B^-1 (u+ - u-), of order 1e-8 rad; the model must carry it.
    s = with_base(paper_scenario(), legs=(Leg.steady(5.0), Leg.turn(1.0, math.radians(2.0))))
    c = compare_averaged(s, 20.0, windows=4)
    assert c.max_abs_dalpha < MANOEUVRE_TOL and c.max_abs_dbeta < MANOEUVRE_TOL
    # the same run without the jump is off by far more than the tolerance
    plain = with_base(s, legs=())
    before = simulate(plain, duration=5.0, model="averaged", times=[5.0])
    after = simulate(s, duration=5.0 + 1e-6, model="averaged", times=[5.0 + 1e-6])
    jump = math.hypot(after.alpha[-1] - before.alpha[-1], after.beta[-1] - before.beta[-1])
    assert jump > 100 * MANOEUVRE_TOL


@pytest.mark.parametrize(
    "harmonics",
    [
        (Harmonic("heave", 1.0, 6.0),),
        (Harmonic("heave", 1.0, 15.0, 0.5),),
        (Harmonic("surge", 1.0, 8.0), Harmonic("sway", 1.0, 10.0, 0.4)),
    ],
    ids=["heave-6s", "heave-15s", "surge-sway"],
)
def test_harmonics_at_ship_periods(harmonics: tuple[Harmonic, ...]) -> None:
    c = compare_averaged(with_base(paper_scenario(), harmonics=harmonics), 30.0, windows=6)
    assert c.max_abs_dalpha < MANOEUVRE_TOL
    assert c.max_abs_dbeta < MANOEUVRE_TOL


def test_the_start_is_the_guiding_centre_of_the_initial_nutation() -> None:
    # alpha_rate = 0.01 rad/s: a nutation of amplitude ~0.01 J_e/H = 2.7e-6 rad around a
    # centre offset by as much from the initial angles.
    s = replace(paper_scenario(), initial=InitialState(alpha_rate=0.01))
    alpha_c, beta_c = guiding_centre(s)
    assert math.hypot(alpha_c, beta_c) > 1e-6
    c = compare_averaged(s, 10.0, windows=4)
    assert c.max_abs_dalpha < MANOEUVRE_TOL and c.max_abs_dbeta < MANOEUVRE_TOL


@pytest.mark.slow
def test_a_voyage_over_ten_minutes() -> None:
    deg = math.radians
    legs = (
        Leg.steady(60.0),
        Leg.turn(deg(120.0), deg(1.0)),
        Leg.speed_change(50.0 * KMH, 0.1),
        Leg.steady(60.0),
        Leg.turn(deg(300.0), deg(3.0)),
    )
    s = with_base(paper_scenario(), legs=legs, harmonics=(Harmonic("heave", 0.5, 9.0),))
    c = compare_averaged(s, 600.0, windows=20)
    assert c.max_abs_dalpha < MANOEUVRE_TOL
    assert c.max_abs_dbeta < MANOEUVRE_TOL


def test_auto_takes_the_averaged_model_for_a_long_run_only() -> None:
    s = paper_scenario()
    short = simulate(s, duration=0.01, model="auto")
    assert short.model == "exact" and "resolves the nutation" in short.model_reason
    long = simulate(s, duration=3600.0, model="auto")
    assert long.model == "averaged" and long.model_reason.startswith("auto chose the averaged")
    assert simulate(s, duration=0.01).model == "exact"  # the default


def test_auto_keeps_the_exact_model_for_fast_excitation() -> None:
    # a 0.1 s vibration is 63 rad/s, 1.7 % of the nutation frequency: above the rule's 1 %
    s = with_base(paper_scenario(), harmonics=(Harmonic("heave", 0.1, 0.1),))
    choice = choose_model(replace(s, simulation=replace(s.simulation, duration=3600.0)))
    assert not choice.valid and choice.model == "exact"
    assert choice.rate_ratio == pytest.approx(2 * math.pi / 0.1 / 3648.3, rel=1e-3)
    assert "not below 0.01 of the nutation frequency" in choice.reason
    forced = choose_model(s, "averaged")
    assert forced.model == "averaged" and not forced.valid


def test_bad_model_is_one_clear_error() -> None:
    with pytest.raises(InputError, match=r"^model must be one of auto, exact, averaged; got 'x'$"):
        simulate(paper_scenario(), model="x")
    with pytest.raises(InputError, match="solver must be taylor; got 'dop853'"):
        simulate(paper_scenario(), model="averaged", solver="dop853")
    assert MODELS == ("auto", "exact", "averaged")


def test_times_are_checked_before_any_work() -> None:
    with pytest.raises(InputError, match="times must increase strictly"):
        simulate(paper_scenario(), times=[0.0, 2.0])
    with pytest.raises(InputError, match="times must increase strictly"):
        simulate(paper_scenario(), model="averaged", times=[0.5, 0.1])


@pytest.mark.parametrize("lab", [False, True], ids=["at-sea", "laboratory-table"])
def test_rolling_and_pitching_deck(lab: bool) -> None:
    # The deck's roll and pitch turn the frame of alpha and beta: a forced response of
    # 0.04 rad.  The model's neglected terms are O(eps^2) of it, eps = 2 pi / (T omega_n)
    # = 2.5e-4 for the faster (7 s) oscillation: 2.4e-9 rad; the bound allows 4 times
    # that.  Without the first-order correction the error would be O(eps), 1e-5 rad.
    roll = Oscillation("roll", math.radians(5.0), 10.0)
    pitch = Oscillation("pitch", math.radians(2.0), 7.0, 0.3)
    s = with_base(paper_scenario(), oscillations=(roll, pitch))
    if lab:  # a rolling table without Earth rate: the equilibrium (no north) is undefined
        s = replace(with_base(s, speed=0.0), earth=Earth(0.0, 6.3e6, 9.81))
    c = compare_averaged(s, 30.0, windows=6)
    response = max(np.max(np.abs(c.exact_alpha)), np.max(np.abs(c.exact_beta)))
    assert response > 0.01
    eps = 2 * math.pi / 7.0 / c.averaged.scenario.instrument.angular_momentum
    eps *= c.averaged.scenario.instrument.equatorial_inertia
    bound = 4 * eps**2 * response
    assert c.max_abs_dalpha < bound
    assert c.max_abs_dbeta < bound


def test_a_damped_instrument_keeps_its_damping() -> None:
    # The averaged model reduces the same System.rhs as the exact one, damping torques
    # included.  The small certification instrument (10 rad/s nutation) is damped in tilt:
    # over 600 s the damping moves the exact motion by ~1.6e-4 rad, while the averaged
    # model stays within the nutation's amplitude (~6e-6 rad, as without damping) of the
    # exact damped motion.
    from pathlib import Path

    from gyrocompass.io import load_scenario
    from gyrocompass.model import Damping

    damped = load_scenario(Path(__file__).parents[2] / "examples" / "certify-small.toml")
    assert damped.instrument.damping.active
    plain = replace(damped, instrument=replace(damped.instrument, damping=Damping()))
    exact = simulate(damped, duration=600.0, output_step=1.0)
    averaged = simulate(damped, duration=600.0, output_step=1.0, model="averaged")
    undamped = simulate(plain, duration=600.0, output_step=1.0)
    error = max(
        np.max(np.abs(exact.alpha - averaged.alpha)), np.max(np.abs(exact.beta - averaged.beta))
    )
    effect = np.max(np.abs(exact.alpha - undamped.alpha))
    assert averaged.model == "averaged"
    assert error < 1e-5
    assert effect > 10 * error
