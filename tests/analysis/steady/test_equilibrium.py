"""The steady position against closed forms derived by hand, the classical speed error,
and the integrator (a second route)."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from gyrocompass import (
    Earth,
    InitialState,
    InputError,
    Leg,
    Scenario,
    base_kinematics,
    simulate,
)
from gyrocompass.analysis import EquilibriumError, equilibrium, modes
from gyrocompass.model import Harmonic
from paper_variants import scenario

EPS = np.finfo(float).eps


def numbers(sc: Scenario) -> dict[str, float]:
    """The constants and the frame's rates straight from eq. (1), not via the library."""
    om, r = sc.earth.rate, sc.earth.radius
    phi, v, k = sc.base.latitude, sc.base.speed, sc.base.course
    wx = -v * math.cos(k) / r
    wy = om * math.cos(phi) + v * math.sin(k) / r
    wz = om * math.sin(phi) + v * math.sin(k) / r * math.tan(phi)
    inst = sc.instrument
    return {
        "wx": wx,
        "wy": wy,
        "wz": wz,
        "wh": math.hypot(wx, wy),
        "Je": inst.equatorial_inertia,
        "H": inst.angular_momentum,
        "ml": inst.pendulosity,
        "g": sc.earth.gravity,
    }


def effective_momentum(n: dict[str, float], alpha: float, beta: float) -> float:
    """H_e = H - J_e (frame rate about the spin axis), from the hand reduction (E1)-(E2)."""
    s = n["wx"] * math.sin(alpha) - n["wy"] * math.cos(alpha)
    return n["H"] - n["Je"] * (n["wz"] * math.sin(beta) - s * math.cos(beta))


@pytest.mark.parametrize(
    ("speed_kmh", "course_deg"), [(100.0, 30.0), (40.0, 0.0), (300.0, 135.0), (0.0, 0.0)]
)
def test_classical_speed_error_is_exact_without_acceleration(
    speed_kmh: float, course_deg: float
) -> None:
    sc = scenario(speed=speed_kmh / 3.6, course=course_deg)
    eq = equilibrium(sc)
    om, r, phi = sc.earth.rate, sc.earth.radius, sc.base.latitude
    v, k = sc.base.speed, sc.base.course
    delta = math.atan2(v * math.cos(k), r * om * math.cos(phi) + v * math.sin(k))
    # Rounding of atan2 and of the rates: a few ulp of delta (or of 1 for delta = 0).
    assert eq.classical_speed_error == pytest.approx(delta, rel=8 * EPS, abs=8 * EPS)
    # With a = 0 the azimuth equation is u cos(beta) H_e = 0, so alpha* = delta exactly:
    # the J_e terms and beta* do not correct it.  Only rounding of the root remains.
    assert abs(eq.alpha - delta) <= 16 * EPS * max(abs(delta), 1.0)
    assert abs(eq.difference) <= 16 * EPS * max(abs(delta), 1.0)
    assert eq.residual <= 1e-15  # rad/s^2; the terms are ~H*omega/J_e = 0.2 rad/s^2
    assert eq.steady


def test_tilt_against_the_pendulous_balance() -> None:
    sc = scenario()
    eq = equilibrium(sc)
    n = numbers(sc)
    he = effective_momentum(n, eq.alpha, eq.beta)
    # (E3) with a = 0 and u = 0 (s = -omega_h): exact, so only rounding is left.
    tan_b = he * n["wz"] / (n["ml"] * n["g"] + he * n["wh"])
    assert math.tan(eq.beta) == pytest.approx(tan_b, rel=64 * EPS)
    # North end up for H > 0: the pendulum must supply the moment H*w0z*cos(beta).
    assert eq.beta > 0.0
    # Leading order, beta* ~ H w0z/(m l g): low by the gyroscopic stiffness H w_h
    # (relative H w_h/(m l g) = 3.7 %) and by tan^2 - atan (relative beta^2/3 = 0.1 %).
    lead = n["H"] * n["wz"] / (n["ml"] * n["g"])
    eps_h = n["H"] * n["wh"] / (n["ml"] * n["g"])
    assert eq.beta / lead - 1.0 == pytest.approx(-eps_h, rel=0.1)
    # Without the J_e terms (H_e = H) the balance is off by J_e(w0z sin b + w_h cos b)/H.
    jterm = n["Je"] * (n["wz"] * math.sin(eq.beta) + n["wh"] * math.cos(eq.beta)) / n["H"]
    assert 1e-9 < jterm < 1e-7  # the size the docstring claims (about 1e-8)
    # Propagated through (E3): d(tan b)/tan b = (dH_e/H_e) m l g/(m l g + H w_h), and
    # d(b)/b = d(tan b)/tan b * sin(2b)/(2b).  Second order in jterm is ~1e-16.
    expected = jterm / (1.0 + eps_h) * math.sin(2 * eq.beta) / (2 * eq.beta)
    assert (eq.tilt_estimate - eq.beta) / eq.beta == pytest.approx(expected, rel=1e-4)


def test_tilt_correction_scales_with_equatorial_inertia() -> None:
    # beta* - tilt_estimate is linear in J_e (at fixed H): a factor 4 in J_e gives 4.
    gaps = []
    for factor in (1.0, 4.0):
        eq = equilibrium(scenario(je_factor=factor))
        gaps.append(eq.tilt_estimate - eq.beta)
    # Second-order terms in J_e*omega/H ~ 1e-8 are far below the 1e-3 asked.
    assert gaps[1] / gaps[0] == pytest.approx(4.0, rel=1e-3)


def test_acceleration_across_the_axis_shifts_the_azimuth() -> None:
    # An eastward a1 tilts the apparent vertical by a1/g about the meridian, which turns
    # the north-seeking direction by (a1/g) w0z/w_h.
    results = []
    for eps in (1e-3, 2e-3):
        sc = scenario(acceleration=(eps, 0.0, 0.0))
        eq = equilibrium(sc)
        n = numbers(sc)
        a1 = eps * math.cos(eq.alpha)
        he = effective_momentum(n, eq.alpha, eq.beta)
        # (E4), exact: only rounding of the root remains (relative 1e-12 is generous).
        exact = math.asin(n["ml"] * a1 * math.tan(eq.beta) / (n["wh"] * he))
        assert eq.difference == pytest.approx(exact, rel=1e-12)
        lead = a1 / n["g"] * n["wz"] / n["wh"]
        # Neglected at leading order: H w_h/(m l g) (3.7 %) and tan^2 beta* (0.4 %).
        assert eq.difference == pytest.approx(lead, rel=0.06)
        results.append(eq.difference)
    # Linear in the acceleration; the nonlinearity is of relative order a/g ~ 1e-4.
    assert results[1] / results[0] == pytest.approx(2.0, rel=1e-3)


def test_coriolis_acceleration_is_the_correction_to_the_speed_error() -> None:
    sc = scenario(coriolis=True)
    eq = equilibrium(sc)
    n = numbers(sc)
    acc = base_kinematics(sc).acceleration
    a1 = acc[0] * math.cos(eq.alpha) + acc[1] * math.sin(eq.alpha)
    lead = a1 / n["g"] * n["wz"] / n["wh"]
    # Same leading order as above; a2 and a0z of the Coriolis term add ~1e-4 relative.
    assert eq.difference == pytest.approx(lead, rel=0.06)
    # It is a small correction: a few parts in a thousand of the speed error.
    assert abs(eq.difference) < 1e-2 * abs(eq.classical_speed_error)


def test_equilibrium_stays_put_in_the_integrator() -> None:
    # Second route: the Taylor integrator, started at rest at (alpha*, beta*), stays there;
    # started at the mirrored tilt -beta* (the sign the printed eq. 11 would give), it does
    # not.  This checks the sign of beta* independently of the root finder.
    sc = scenario(acceleration=(0.3, -0.2, 0.1), coriolis=True)
    eq = equilibrium(sc)
    at = simulate(
        replace(sc, initial=InitialState(eq.alpha, eq.beta)),
        duration=1.0,
        output_step=0.01,
        tolerance=1e-15,
    )
    drift = max(np.max(np.abs(at.alpha - eq.alpha)), np.max(np.abs(at.beta - eq.beta)))
    # The residual (~1e-17 rad/s^2) over 1 s gives ~1e-17 rad; rounding of the angles
    # (~0.06 rad) is ~1e-17.  1e-13 leaves room for the integrator's error per step.
    assert drift < 1e-13
    away = simulate(
        replace(sc, initial=InitialState(eq.alpha, -eq.beta)),
        duration=1.0,
        output_step=0.01,
        tolerance=1e-15,
    )
    # The unbalanced moment ~ 2 m l g beta* makes the axis precess at ~1e-4 rad/s.
    assert np.max(np.abs(away.alpha - eq.alpha)) > 1e-5


def test_voyage_uses_the_conditions_at_the_start_without_vibration() -> None:
    sc = scenario(coriolis=True)
    turning = replace(sc, base=replace(sc.base, legs=(Leg.turn(math.radians(90.0), 0.01),)))
    eq_turn = equilibrium(turning)
    assert not eq_turn.steady
    # The same start conditions as a steady base with the turn's acceleration added.
    extra = np.subtract(base_kinematics(turning).acceleration, base_kinematics(sc).acceleration)
    steady = replace(sc, base=replace(sc.base, acceleration=tuple(extra)))
    eq_steady = equilibrium(steady)
    assert eq_steady.steady
    assert eq_turn.alpha == pytest.approx(eq_steady.alpha, rel=1e-12)
    assert eq_turn.beta == pytest.approx(eq_steady.beta, rel=1e-12)
    # Vibration averages out: the harmonic's instantaneous value at t = 0 is not used.
    shaken = replace(sc, base=replace(sc.base, harmonics=(Harmonic("heave", 2.0, 5.0, 1.0),)))
    eq_shaken = equilibrium(shaken)
    assert (eq_shaken.alpha, eq_shaken.beta) == (equilibrium(sc).alpha, equilibrium(sc).beta)


def test_reversed_spin_mirrors_the_position() -> None:
    sc = scenario(acceleration=(0.0, 0.0, 0.0))
    rotor = sc.instrument.rotor
    reverse = replace(
        sc, instrument=replace(sc.instrument, rotor=replace(rotor, spin_rate=-rotor.spin_rate))
    )
    eq, eq_r = equilibrium(sc), equilibrium(reverse)
    # The end of the axis along H seeks north: alpha* + pi, beta* -> -beta*.
    assert math.remainder(eq_r.alpha - eq.alpha - math.pi, 2 * math.pi) == pytest.approx(
        0.0, abs=1e-14
    )
    assert eq_r.beta == pytest.approx(-eq.beta, rel=1e-12)
    assert eq_r.difference == pytest.approx(0.0, abs=1e-14)


def test_to_dict_is_json_with_degrees() -> None:
    eq = equilibrium(scenario(coriolis=True))
    data = json.loads(json.dumps(eq.to_dict(), allow_nan=False))
    assert data["alpha_deg"] == math.degrees(eq.alpha)
    assert data["beta_deg"] == math.degrees(eq.beta)
    assert data["classical_speed_error_deg"] == math.degrees(eq.classical_speed_error)
    assert data["difference_rad"] == eq.difference
    assert data["residual_rad_s2"] == eq.residual


def test_bad_input_is_reported() -> None:
    with pytest.raises(InputError, match=r"scenario must be a gyrocompass\.Scenario; got str"):
        equilibrium("paper.toml")  # type: ignore[arg-type]


def test_no_equilibrium_is_a_failed_computation_not_bad_input() -> None:
    # A free gyroscope (l = 0) points along the Earth's axis, beta* = latitude: at 85 deg
    # that is beyond the suspension's 80 deg.  The scenario is valid; the search failed.
    with pytest.raises(EquilibriumError, match=r"no equilibrium with \|beta\| < 80 deg") as err:
        equilibrium(scenario(latitude=85.0, speed=0.0, offset=0.0))
    assert not isinstance(err.value, InputError)


def test_lab_base_has_no_steady_position() -> None:
    # No Earth rate and no speed: nothing points north.  Simulation accepts the base
    # (tests/equations/test_deck_motion.py); the steady position and the modes refuse it
    # with one line that says why.
    lab = scenario(speed=0.0, earth=Earth(rate=0.0, radius=6.3e6, gravity=9.81))
    for analysis in (equilibrium, modes):
        with pytest.raises(InputError, match="no horizontal rotation to point north") as err:
            analysis(lab)
        assert "\n" not in str(err.value)
