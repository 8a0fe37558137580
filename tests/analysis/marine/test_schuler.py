"""Schuler tuning and the ballistic deflection of a manoeuvre, against the classical
formulas."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from gyrocompass.analysis.marine.schuler import (
    ballistic_deflection,
    schuler_design,
    schuler_period,
    undamped_period,
)
from gyrocompass.analysis.marine.speed_error import speed_error_table
from gyrocompass.model import Earth, Gyrocompass, InputError, Leg
from gyrocompass.paper.example import paper_instrument
from small_instruments import EARTH, LATITUDE, ROTOR, at_rest, tuned, untuned

KNOT = 1852.0 / 3600.0


def test_schuler_period_is_84_4_minutes() -> None:
    # 2 pi sqrt(R/g) with the WGS-84 mean radius and standard gravity: 84.4 min, the
    # figure every gyrocompass text gives.
    assert schuler_period(EARTH) / 60.0 == pytest.approx(84.4, abs=0.01)


@pytest.mark.parametrize("latitude", [0.0, 45.0, 70.0])
def test_design_tunes_the_exact_period(latitude: float) -> None:
    phi = math.radians(latitude)
    d = schuler_design(paper_instrument(), EARTH, phi)
    assert undamped_period(d.instrument, EARTH, phi) == pytest.approx(d.schuler_period, rel=1e-9)
    # Classical m l/H = 1/(R w_h); the exact w_s^2 = w_h (mlg/H + w_h) lowers m l by
    # the relative amount e = R w_h^2/g (3.5e-3 cos^2 phi), to within the next order e^2
    # and the nutation's coupling J_e m l g/H^2 (8e-6: the pendulum's stiffness in the
    # quartic's lambda^2 coefficient beside (H/J_e)^2).
    w_h = EARTH.rate * math.cos(phi)
    e = EARTH.radius * w_h**2 / EARTH.gravity
    inst = d.instrument
    coupling = inst.equatorial_inertia * inst.pendulosity * EARTH.gravity / inst.angular_momentum**2
    ratio = d.pendulosity / d.classical_pendulosity
    assert ratio == pytest.approx(1.0 - e, abs=e * e + coupling)
    assert d.spin_rate == paper_instrument().rotor.spin_rate


def test_design_keeping_the_pendulosity_chooses_the_spin() -> None:
    inst = Gyrocompass(ROTOR, 3e-5)
    d = schuler_design(inst, EARTH, LATITUDE, keep="pendulosity")
    assert d.pendulosity == inst.pendulosity
    assert undamped_period(d.instrument, EARTH, LATITUDE) == pytest.approx(
        d.schuler_period, rel=1e-9
    )
    assert d.spin_rate == pytest.approx(d.classical_spin_rate, rel=5e-3)


def test_design_rejects_a_free_gyroscope_for_keep_pendulosity() -> None:
    with pytest.raises(InputError, match=r"pendulum\.offset > 0"):
        schuler_design(Gyrocompass(ROTOR, 0.0), EARTH, LATITUDE, keep="pendulosity")


@pytest.mark.parametrize("kind", ["stop", "turn"])
def test_tuned_instrument_is_deflected_to_its_new_settle_point(kind: str) -> None:
    # Schuler tuning: the ballistic deflection (ml/H) dv_N equals the change of the speed
    # error, so the axis ends the manoeuvre at its new settle point.  The manoeuvre takes
    # 10-60 s of an 84-min period, during which the axis also precesses by ~1 % of its
    # offset: the residual is held to 5 % of the deflection.
    sc = at_rest(tuned(), speed=20 * KNOT, course=0.0)
    leg = Leg.speed_change(0.0, 1.0) if kind == "stop" else Leg.turn(math.pi, math.radians(3))
    b = ballistic_deflection(sc, leg)
    assert b.exact == pytest.approx(b.classical, rel=2e-2)
    assert abs(b.residual) < 0.05 * abs(b.exact)
    assert b.settle_point_change == pytest.approx(b.classical, rel=2e-2)


def test_untuned_instrument_is_left_to_swing() -> None:
    # A quarter of the tuned pendulosity: the deflection is a quarter of the speed error's
    # change, and three quarters are left to swing about the new settle point.
    sc = at_rest(untuned(), speed=20 * KNOT, course=0.0)
    b = ballistic_deflection(sc, Leg.speed_change(0.0, 1.0))
    assert b.exact == pytest.approx(b.classical, rel=2e-2)
    assert b.exact == pytest.approx(0.25 * b.settle_point_change, rel=3e-2)
    assert b.residual == pytest.approx(-0.75 * b.settle_point_change, rel=3e-2)


def test_ballistic_deflection_needs_a_manoeuvre() -> None:
    with pytest.raises(InputError, match="speed change or a turn"):
        ballistic_deflection(at_rest(tuned()), Leg.steady(10.0))


def test_speed_error_table_is_classical_without_the_coriolis_term() -> None:
    # Without a horizontal acceleration across the spin axis alpha* = delta exactly
    # (equilibrium (E1)); with the Coriolis term it differs by ~(a1/g) w_0z/w_h.
    sc = at_rest(tuned())
    lat, spd, crs = [0.0, LATITUDE, math.radians(70)], [5 * KNOT, 30 * KNOT], [0.0, 1.0, 2.5]
    plain = speed_error_table(replace(sc, base=replace(sc.base, coriolis=False)), lat, spd, crs)
    assert plain.exact.shape == (3, 2, 3)
    assert abs(plain.difference).max() < 1e-12
    # Classical speed error: tan(delta) = v cos K/(R w cos phi + v sin K).
    v, k, phi = spd[1], crs[0], lat[2]
    rw = EARTH.radius * EARTH.rate
    delta = math.atan(v * math.cos(k) / (rw * math.cos(phi) + v * math.sin(k)))
    assert plain.classical[2, 1, 0] == pytest.approx(delta, rel=1e-12)
    coriolis = speed_error_table(sc, lat, spd, crs)
    assert 0.0 < abs(coriolis.difference).max() < 1e-2 * abs(coriolis.classical).max()
    assert len(coriolis.rows()) == 18


def test_speed_error_table_of_a_damped_instrument_adds_the_latitude_error() -> None:
    # Damping in tilt settles the axis off the meridian by -c_t tan(phi)/(m l g)
    # (classical); the exact linear balance has m l g + H w_h in the denominator, so the
    # two differ by H w_h/(m l g) of it (a Schuler-tuned instrument: w_h R w_h/g, under
    # 4e-3 cos^2 phi), and the speed error adds to both.
    from small_instruments import damped

    sc = replace(at_rest(damped()), base=replace(at_rest(damped()).base, coriolis=False))
    lat, spd, crs = [math.radians(20), math.radians(70)], [0.0, 20 * KNOT], [0.0, 0.8]
    table = speed_error_table(sc, lat, spd, crs)
    dmp, inst = sc.instrument.damping, sc.instrument
    for i, phi in enumerate(lat):
        latitude_error = -dmp.tilt / (inst.pendulosity * EARTH.gravity) * math.tan(phi)
        assert abs(latitude_error) > math.radians(0.1)  # the damping matters here
        assert table.classical[i, 0, 0] == pytest.approx(latitude_error, rel=1e-12)
        assert abs(table.difference[i]).max() < 4e-3 * abs(latitude_error)


def test_earth_without_rate_has_no_schuler_tuning() -> None:
    lab = Earth(rate=1e-12, radius=EARTH.radius, gravity=EARTH.gravity)
    with pytest.raises(InputError):
        schuler_design(paper_instrument(), lab, math.radians(89.5))


def test_example_instruments_are_the_documented_designs() -> None:
    # examples/certify.toml: the paper's rotor tuned at 45 deg (offset printed to 8
    # digits) and damped in tilt at 1.25 % of m l g (printed to 4 digits);
    # examples/certify-small.toml: exactly the small instrument the tests certify.
    from pathlib import Path

    from gyrocompass.io import load_scenario
    from small_instruments import damped

    root = Path(__file__).resolve().parents[3] / "examples"
    real = load_scenario(root / "certify.toml").instrument
    d = schuler_design(paper_instrument(), EARTH, LATITUDE)
    assert real.offset == pytest.approx(d.offset, rel=1e-7)
    assert real.damping.tilt == pytest.approx(0.0125 * d.pendulosity * EARTH.gravity, rel=1e-3)
    small = load_scenario(root / "certify-small.toml")
    # The file types the offset schuler_design computed on one machine: a root found
    # through eigenvalues, which differs in its last bits between processors (3e-14
    # relative measured), and the tilt damping is proportional to it.  Those two to
    # 1e-12; every other field, typed as given, exactly.
    small_inst, design = small.instrument, damped()
    assert small_inst.offset == pytest.approx(design.offset, rel=1e-12)
    assert small_inst.damping.tilt == pytest.approx(design.damping.tilt, rel=1e-12)
    same = replace(
        small_inst,
        offset=design.offset,
        damping=replace(small_inst.damping, tilt=design.damping.tilt),
    )
    assert same == design
    assert small.base.latitude == LATITUDE and small.earth == EARTH
