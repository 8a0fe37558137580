"""The averaged model's rule sees a growing nutation: the growth rate ``choose_model``
linearises at the start against the modes of the analysis, and the model it picks."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.analysis.steady.modes import modes
from gyrocompass.io import load_scenario
from gyrocompass.model import InitialState, Scenario
from gyrocompass.solvers import choose_model, start_nutation_growth
from gyrocompass.solvers.averaged import MAX_NUTATION_GROWTH

EXAMPLES = Path(__file__).parents[2] / "examples"


def _example(name: str, **damping: float) -> Scenario:
    s = load_scenario(EXAMPLES / name)
    d = replace(s.instrument.damping, **damping)
    return replace(s, instrument=replace(s.instrument, damping=d))


def _tilt_only() -> Scenario:
    """examples/certify.toml without its nutation damper."""
    return _example("certify.toml", inner_viscous=0.0)


def _run(s: Scenario, duration: float) -> Scenario:
    return replace(s, simulation=replace(s.simulation, duration=duration, output_step=duration))


SCENARIOS = {
    "tilt-only": _tilt_only,
    "tilt-only-small": lambda: _example("certify-small.toml", inner_viscous=0.0),
    "nutation-damper": lambda: _example("certify.toml"),
    "nutation-damper-small": lambda: _example("certify-small.toml"),
    "outer-viscous": lambda: _example("certify-small.toml", inner_viscous=0.0, outer_viscous=2e-6),
    "liquid-ballistic": lambda: _example(
        "certify-small.toml", tilt=0.0, inner_viscous=0.0, ballistic=3.7e-6, ballistic_lag=60.0
    ),
    "undamped": lambda: _example("certify.toml", tilt=0.0, inner_viscous=0.0),
    "at-sea": lambda: replace(
        _tilt_only(), base=replace(_tilt_only().base, speed=10.0, course=math.radians(30.0))
    ),
}


@pytest.mark.parametrize("name", list(SCENARIOS))
def test_growth_at_the_start_is_the_modes_nutation_growth(name: str) -> None:
    # Started at the settle point, the rule's linearisation (complex step on System.rhs)
    # and modes' (dual numbers on the same generated equations) are the Jacobian of one
    # function at one point, each exact to rounding.  The nutation pair's real part is a
    # small difference against |lambda| = omega_n (3648 rad/s on the paper's rotor):
    # eigvals' backward error eps*|A| (~1e-8 of the largest entry omega_n^2) shifts it by
    # about eps*omega_n ~ 1e-12 1/s; measured agreement is ~1e-14 1/s.  1e-10 1/s is
    # 1e-6 of the tilt-damped growths (1.9e-4 1/s) and 3e-4 of the liquid ballistic's
    # (its lag damps the nutation at 3.1e-7 1/s).
    s = SCENARIOS[name]()
    mo = modes(s)
    eq = equilibrium(s)
    at_rest = replace(s, initial=InitialState(alpha=eq.alpha, beta=eq.beta))
    growth = start_nutation_growth(at_rest)
    assert growth == pytest.approx(mo.nutation_growth, abs=1e-10)
    if name != "undamped":
        assert abs(mo.nutation_growth) > 3e-7
    # From the scenario's own start (alpha = beta = 0, 0.7 deg off the settle point) the
    # damping's sin/cos factors differ by O(0.7 deg^2) = 1.5e-4 relative at most.
    assert start_nutation_growth(s) == pytest.approx(mo.nutation_growth, rel=2e-4, abs=1e-10)


def test_tilt_damping_alone_makes_the_nutation_grow_as_the_slow_mode_decays() -> None:
    # Zero trace of the state matrix without viscous damping (Kelvin-Tait-Chetaev: the
    # circulatory torque destabilises the gyroscopic stabilisation).
    mo = modes(_tilt_only())
    assert start_nutation_growth(_tilt_only()) == pytest.approx(-mo.slow_growth, rel=1e-6)
    assert start_nutation_growth(_example("certify.toml")) < -0.04  # the damper: tau 24 s


def test_auto_takes_the_exact_model_where_the_nutation_grows() -> None:
    s = _tilt_only()
    growth = start_nutation_growth(s)
    choice = choose_model(_run(s, 3600.0))
    assert choice.model == "exact" and not choice.valid and choice.nutation_grows
    # The same eigenvalues (LAPACK) of the same matrix: to rounding of its 10 rad/s scale.
    assert choice.nutation_growth == pytest.approx(growth, abs=1e-13)
    assert "the nutation grows at 0.000186 1/s (e-fold in 89.5 min)" in choice.reason
    assert "the averaged model cannot follow it" in choice.reason
    # The bound is on growth * duration: 0.1 % of growth is allowed.
    short = MAX_NUTATION_GROWTH / growth
    assert choose_model(_run(s, 0.9 * short)).model == "averaged"
    assert choose_model(_run(s, 1.1 * short)).model == "exact"
    # An explicit choice is honoured, its reason says why it is not valid.
    forced = choose_model(_run(s, 3600.0), "averaged")
    assert forced.model == "averaged" and not forced.valid
    assert "averaged model as requested" in forced.reason and "nutation grows" in forced.reason
    assert forced.to_dict()["nutation_grows"] is True


def test_auto_takes_the_averaged_model_with_a_nutation_damper() -> None:
    choice = choose_model(_run(_example("certify.toml"), 6 * 3600.0))
    assert choice.model == "averaged" and choice.valid and not choice.nutation_grows
    assert choice.nutation_growth == pytest.approx(-0.0419, rel=1e-3)
