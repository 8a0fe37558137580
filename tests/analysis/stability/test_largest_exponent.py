"""The largest Floquet exponent of a scenario's own base motion.

Oracles: an independent Floquet computation (SciPy's DOP853 with a complex-step
Jacobian of the generated accelerations, ``tests/floquet_oracle.py``), the first-order
averaging growth of the principal nutation tongue, the eigenvalues of the quiet base
(``modes``), and the conservative system's multipliers on the unit circle.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from floquet_oracle import floquet as oracle
from gyrocompass import InputError, Scenario
from gyrocompass.analysis import modes
from gyrocompass.analysis.stability import base_period, largest_floquet_exponent
from gyrocompass.io import load_scenario
from gyrocompass.model import BaseMotion, Damping, Harmonic, Leg, Oscillation
from gyrocompass.paper import example
from small_instruments import at_rest, damped

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def _shaken(scenario: Scenario, *terms: Harmonic | Oscillation) -> Scenario:
    harmonics = tuple(t for t in terms if isinstance(t, Harmonic))
    oscillations = tuple(t for t in terms if isinstance(t, Oscillation))
    base = replace(scenario.base, harmonics=harmonics, oscillations=oscillations)
    return replace(scenario, base=base)


def test_principal_nutation_tongue_against_an_independent_floquet_computation() -> None:
    # Heave at 2 wn, 5 m/s^2 on the paper's example.  The oracle integrates its own
    # variational system with DOP853 (rtol 1e-13) over the half nutation period: its
    # exponent differs from heyoka's by 1.3e-12 1/s, far inside the error bound stated
    # (1.2e-10 1/s: the 1e-13 floor of the margin on rho over T = 0.86 ms).
    sc = example.paper_scenario()
    wn = modes(sc).nutation_angular_frequency
    res = largest_floquet_exponent(_shaken(sc, Harmonic("heave", 5.0, math.pi / wn)))
    assert (res.method, res.verdict, res.stable) == ("direct", "unstable", False)
    assert res.period == pytest.approx(math.pi / wn, rel=1e-15)
    assert res.error < 2e-10
    assert abs(res.exponent - oracle(sc, "heave", 2.0 * wn, 5.0).exponent) < res.error
    # First-order averaging: growth m l A/(4 J_e wn), to a few per cent (the nutation's
    # alpha-beta coupling is not exactly circular; test_stability.py).
    inst = sc.instrument
    predicted = inst.pendulosity * 5.0 / (4.0 * inst.equatorial_inertia * wn)
    assert res.exponent == pytest.approx(predicted, rel=0.05)


@pytest.mark.slow  # compiling the variational system of two harmonics: about a minute
def test_several_excitations_are_analysed_over_their_common_period() -> None:
    # A second heave of zero amplitude at 1.5 times the period: the base repeats after
    # 3 T, over which the monodromy is the cube of one period's, so the exponent is the
    # same (to the two analyses' error bounds).
    sc = example.paper_scenario()
    wn = modes(sc).nutation_angular_frequency
    t = math.pi / wn
    one = largest_floquet_exponent(_shaken(sc, Harmonic("heave", 5.0, t)))
    two = largest_floquet_exponent(
        _shaken(sc, Harmonic("heave", 5.0, t), Harmonic("heave", 0.0, 1.5 * t))
    )
    assert two.period == pytest.approx(3.0 * t, rel=1e-15)
    assert abs(two.exponent - one.exponent) < one.error + two.error


def test_base_period() -> None:
    def period(*periods: float) -> float:
        terms = tuple(Harmonic("heave", 1.0, p) for p in periods)
        return base_period(BaseMotion(latitude=0.5, harmonics=terms))

    assert period(8.0) == 8.0
    assert period(6.0, 10.5) == pytest.approx(42.0, rel=1e-15)  # 7 and 4 periods
    assert period(10.0, 10.1) == pytest.approx(1010.0, rel=1e-15)  # 101 and 100
    assert period(10.0, 0.01) == 10.0  # a fast harmonic: 1000 in one slow period
    with pytest.raises(InputError, match=r"no common period of at most 100 times"):
        period(1.0, math.sqrt(2.0))
    with pytest.raises(InputError, match="no periodic excitation"):
        base_period(BaseMotion(latitude=0.5))


def test_a_damped_instrument_whose_nutation_grows_is_unstable() -> None:
    # Damping in tilt (an azimuth torque proportional to the tilt) damps the slow mode
    # and, the state matrix's trace being zero without viscous damping, makes the
    # nutation grow as fast; a little viscous damping at the outer gimbal leaves it
    # growing at 8.66e-5 1/s.  With a zero-amplitude heave the exponents are those of
    # the quiet base's eigenvalues (modes, from an exact Jacobian and numpy's eigvals):
    # they agree to 2e-16 1/s, where 1e-12 allows for eigvals' rounding (about 1e-15 of
    # the state matrix's norm, 10 1/s, times the eigenvalues' condition).  The margin of
    # the verdict no longer counts det M != 1, which here measures the damping.
    inst = damped()
    inst = replace(inst, damping=Damping(tilt=inst.damping.tilt, outer_viscous=2e-7))
    sc = at_rest(inst)
    growth = modes(sc).nutation_growth
    assert growth > 5e-5
    res = largest_floquet_exponent(_shaken(sc, Harmonic("heave", 0.0, 8.0)))
    assert res.verdict == "unstable" and res.error < 1e-12
    assert abs(res.exponent - growth) < 1e-12


def test_a_slow_roll_is_analysed_by_the_scaled_inertia_and_is_stable() -> None:
    # A 10 s roll of 5 deg on the paper's rotor: the nutation is 5800 times faster, so
    # auto scales J_e by k = 11.6 (>= 4) and extrapolates; the row is the slow analysis's.
    # The instrument is conservative and stable there, so every multiplier lies on the
    # unit circle: the exponent is zero to its stated error.
    sc = example.paper_scenario()
    roll = Oscillation("roll", math.radians(5.0), 10.0)
    res = largest_floquet_exponent(_shaken(sc, roll), slow_method="scaled")
    assert (res.method, res.verdict, res.period) == ("slow", "stable", 10.0)
    assert abs(res.exponent) <= res.error < 1e-10
    # A damped instrument (examples/certify.toml) under a weak roll: the exponent is the
    # quiet base's slowest decay (modes' eigenvalues, -1.86e-4 1/s), moved at second
    # order in the roll (measured 2.8e-14 1/s at 0.5 deg, against a stated error of
    # 3.9e-11 1/s).
    damped_sc = load_scenario(EXAMPLES / "certify.toml")
    weak = Oscillation("roll", math.radians(0.5), 10.0)
    res = largest_floquet_exponent(_shaken(damped_sc, weak), slow_method="scaled")
    assert (res.method, res.verdict) == ("slow", "stable")
    assert abs(res.exponent - modes(damped_sc).slow_growth) < res.error < 1e-10


@pytest.mark.parametrize(
    ("change", "fragment"),
    [
        ({}, "no periodic excitation"),
        (
            {"harmonics": (Harmonic("heave", 1.0, 8.0),), "legs": (Leg.turn(1.0, 0.1),)},
            "stability needs a periodic base",
        ),
    ],
)
def test_a_base_without_periodic_motion_is_one_line(change: dict, fragment: str) -> None:
    sc = example.paper_scenario()
    with pytest.raises(InputError, match=fragment):
        largest_floquet_exponent(replace(sc, base=replace(sc.base, **change)))
    with pytest.raises(InputError, match="method must be one of auto, direct, slow"):
        largest_floquet_exponent(sc, method="fast")
