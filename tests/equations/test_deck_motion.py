"""The rolling, pitching and yawing deck, checked without the deck-frame formulas.

Newton-Euler: on a laboratory base (no Earth rate, no speed) the geographic frame is
inertial, so the rotor's angular momentum about the suspension point, built here from
the attitude matrices of the convention (heading, pitch, roll) by high-precision
numerical differentiation, must change at the rate of the gravity and inertia torques
about the two gimbal axes.  Then two physical identities: a deck held tilted is the same
as a constant horizontal acceleration, and a yawing deck turns only the outer gimbal's
reference (the spin axis does not follow it through frictionless bearings).
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import mpmath as mp
import numpy as np
import pytest

from gyrocompass import simulate
from gyrocompass.equations import System
from gyrocompass.model import (
    BaseMotion,
    Earth,
    Harmonic,
    InitialState,
    Leg,
    Oscillation,
    Scenario,
    SimulationSettings,
)
from gyrocompass.paper import example

LAB = Earth(rate=0.0, radius=6.3e6, gravity=9.81)


def _rz(a: Any) -> mp.matrix:
    c, s = mp.cos(a), mp.sin(a)
    return mp.matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def _rx(a: Any) -> mp.matrix:
    c, s = mp.cos(a), mp.sin(a)
    return mp.matrix([[1, 0, 0], [0, c, s], [0, -s, c]])


def _ry(a: Any) -> mp.matrix:
    c, s = mp.cos(a), mp.sin(a)
    return mp.matrix([[c, 0, -s], [0, 1, 0], [s, 0, c]])


def _angle(oscillations: Sequence[Oscillation], axis: str, tau: Any) -> Any:
    return sum(
        (o.amplitude * mp.sin(o.angular_frequency * tau + o.phase))
        for o in oscillations
        if o.axis == axis
    )


def _body(base: BaseMotion, course_rate: float, tau: Any) -> tuple[mp.matrix, Any]:
    """Rows: the ship's axes (starboard, forward, up) in geographic components; course."""
    osc = base.oscillations
    course = base.course + course_rate * tau
    heading = course + _angle(osc, "yaw", tau)
    b = _ry(_angle(osc, "roll", tau)) * _rx(_angle(osc, "pitch", tau)) * _rz(-heading)
    return b, course


def _cross(a: mp.matrix, b: mp.matrix) -> mp.matrix:
    return mp.matrix(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def _derivative(f: Callable[[Any], mp.matrix], tau: Any, n: int = 1) -> mp.matrix:
    """The n-th derivative of a matrix function, entry by entry (mpmath.diff)."""
    shape = f(tau)
    return mp.matrix(
        [
            [mp.diff(lambda x, i=i, j=j: f(x)[i, j], tau, n) for j in range(shape.cols)]
            for i in range(shape.rows)
        ]
    )


def newton_euler_residual(
    scenario: Scenario, course_rate: float, t: float, y: Sequence[float]
) -> tuple[float, float, float]:
    """Residuals of dL/dt = M about the inner axis x1 and the deck normal, and their scale.

    The motion near ``t`` is the Taylor polynomial of the state with the accelerations of
    the package's right-hand side; everything else comes from the convention alone.
    """
    system = System.of(scenario)
    p = system.parameters(scenario, 0.0, course_rate)
    rates = system.rhs(math, t, list(y), p)
    al, be, ald, bed = y[:4]
    aldd, bedd = rates[2], rates[3]
    inst, base = scenario.instrument, scenario.base
    je, h, ml, g = inst.equatorial_inertia, inst.angular_momentum, inst.pendulosity, LAB.gravity

    def resal(tau: Any) -> mp.matrix:
        s = tau - t
        b, course = _body(base, course_rate, tau)
        deck = _rz(course) * b
        return _rx(be + bed * s + bedd * s * s / 2) * _rz(al + ald * s + aldd * s * s / 2) * deck

    def momentum(tau: Any) -> mp.matrix:
        e = resal(tau)
        omega = -(_derivative(resal, tau) * e.T)  # [Omega]x in Resal axes
        body = mp.matrix([je * omega[2, 1], h, je * omega[1, 0]])
        return e.T * body

    def suspension(tau: Any) -> mp.matrix:
        b, _ = _body(base, course_rate, tau)
        return b.T * mp.matrix(base.lever_arm)

    with mp.workdps(30):
        tau = mp.mpf(t)
        e = resal(tau)
        x1, z1 = e[0, :].T, e[2, :].T
        b, course = _body(base, course_rate, tau)
        normal = b[2, :].T
        k_s, k_c = mp.sin(course), mp.cos(course)
        a = mp.matrix(list(base.acceleration))
        for hm in base.harmonics:
            value = hm.amplitude * mp.sin(hm.angular_frequency * tau + hm.phase)
            axis = {"surge": [k_s, k_c, 0], "sway": [k_c, -k_s, 0], "heave": [0, 0, 1]}[hm.axis]
            a += value * mp.matrix(axis)
        a += _derivative(suspension, tau, 2)
        torque = _cross(-z1, mp.matrix([0, 0, -g]) - a) * ml
        residual = _derivative(momentum, tau) - torque
        r_x = float(mp.fsum(residual[i] * x1[i] for i in range(3)))
        r_n = float(mp.fsum(residual[i] * normal[i] for i in range(3)))
    scale = ml * g + h * (abs(ald) + abs(bed) + 1.0)
    return r_x, r_n, scale


def lab_scenario(**base: Any) -> Scenario:
    sc = example.paper_scenario()
    return replace(sc, earth=LAB, base=BaseMotion(latitude=math.radians(50.0), **base))


OSCILLATIONS = (
    Oscillation("roll", math.radians(20.0), 7.0, 0.3),
    Oscillation("pitch", math.radians(8.0), 5.0, 1.1),
    Oscillation("yaw", math.radians(4.0), 11.0, -0.4),
    Oscillation("roll", math.radians(3.0), 2.5, 2.0),
)


def _random_state(rng: random.Random) -> list[float]:
    return [
        rng.uniform(-math.pi, math.pi),
        rng.uniform(-0.6, 0.6),
        rng.uniform(-0.3, 0.3),
        rng.uniform(-0.3, 0.3),
    ]


@pytest.mark.parametrize(
    "base",
    [
        {"oscillations": OSCILLATIONS, "lever_arm": (0.7, -3.0, 9.0), "course": 0.8},
        {
            "oscillations": OSCILLATIONS[:1],
            "harmonics": (Harmonic("sway", 0.4, 3.0, 0.2),),
            "acceleration": (0.1, -0.2, 0.3),
            "course": -2.0,
        },
    ],
)
def test_periodic_deck_obeys_newton_euler(base: dict[str, Any]) -> None:
    scenario = lab_scenario(**base)
    assert System.of(scenario).periodic
    rng = random.Random(61)
    for _ in range(3):
        t = rng.uniform(0.0, 30.0)
        r_x, r_n, scale = newton_euler_residual(scenario, 0.0, t, _random_state(rng))
        # The package's side is double precision (about 1e-16 of H times the rates,
        # a few ulps through the rotations); the differentiation is exact to 1e-25.
        assert abs(r_x) < 1e-12 * scale and abs(r_n) < 1e-12 * scale


def test_turning_rolling_ship_obeys_newton_euler() -> None:
    # A turn on the spot (no speed, so no transport rate): the voyage system, with the
    # course as a state and the turn's rate in the deck's rotation and lever arm.
    rate = 0.05
    scenario = lab_scenario(
        oscillations=OSCILLATIONS[:2],
        lever_arm=(1.0, 2.0, 6.0),
        legs=(Leg.turn(course=3.0, turn_rate=rate),),
    )
    assert not System.of(scenario).periodic and len(System.of(scenario).states) == 7
    rng = random.Random(62)
    for _ in range(2):
        t = rng.uniform(0.0, 20.0)
        y = [*_random_state(rng), scenario.base.latitude, 0.0, scenario.base.course + rate * t]
        r_x, r_n, scale = newton_euler_residual(scenario, rate, t, y)
        assert abs(r_x) < 1e-12 * scale and abs(r_n) < 1e-12 * scale


def _settings() -> SimulationSettings:
    return SimulationSettings(duration=0.5, output_step=1e-3, tolerance=1e-15)


def test_static_tilt_is_a_constant_horizontal_acceleration() -> None:
    # Roll held at 10 deg (a period of 1e9 s, phase 90 deg: over 0.5 s the angle moves by
    # 1e-17 rad) against a level deck accelerating as the tilted gravity would push it:
    # in deck axes the gravity -g D e_z = -g e_z - a with a = g (D e_z - e_z).
    roll, course = math.radians(10.0), 0.5
    tilted = lab_scenario(
        oscillations=(Oscillation("roll", roll, 1e9, math.pi / 2),), course=course
    )
    d = np.asarray((_rz(course) * _ry(roll) * _rz(-course)).tolist(), dtype=float)
    accel = tuple(float(x) for x in 9.81 * (d[:, 2] - np.array([0.0, 0.0, 1.0])))
    level = lab_scenario(acceleration=accel, course=course)
    initial = InitialState(alpha=0.3, beta=0.05, alpha_rate=0.02)
    runs = [simulate(replace(s, initial=initial, simulation=_settings())) for s in (tilted, level)]
    # Both at a 1e-15 tolerance: the nutation (about 0.2 rad amplitude here) agrees to
    # the integrators' error, far below the 1.7e-3 rad difference a 0.1 deg error in
    # the equivalent tilt would make in beta.
    np.testing.assert_allclose(runs[0].alpha, runs[1].alpha, rtol=0, atol=1e-10)
    np.testing.assert_allclose(runs[0].beta, runs[1].beta, rtol=0, atol=1e-10)


def test_yaw_turns_only_the_reference_of_alpha() -> None:
    # The outer axis is the deck normal and its bearings are frictionless: on a level
    # deck that yaws, the spin axis keeps its geographic azimuth, so alpha measured on
    # the deck is the still deck's alpha plus the yaw angle (alpha is positive to the
    # west, yaw to starboard: towards east).
    yaw = Oscillation("yaw", math.radians(15.0), 0.37, 0.2)
    earth = example.paper_scenario().earth  # the Earth turns: w0 rotates into deck axes
    sc = replace(example.paper_scenario(InitialState(alpha_rate=0.01)), earth=earth)
    # The same initial spin axis, seen from the deck: alpha and its rate shifted by the yaw.
    nu = yaw.angular_frequency
    start = InitialState(
        alpha=yaw.amplitude * math.sin(yaw.phase),
        alpha_rate=0.01 + yaw.amplitude * nu * math.cos(yaw.phase),
    )
    moving = replace(
        sc, base=replace(sc.base, oscillations=(yaw,)), initial=start, simulation=_settings()
    )
    still = replace(sc, simulation=_settings())
    a, b = simulate(moving), simulate(still)
    psi = yaw.amplitude * np.sin(yaw.angular_frequency * a.t + yaw.phase)
    np.testing.assert_allclose(a.alpha, b.alpha + psi, rtol=0, atol=1e-10)
    np.testing.assert_allclose(a.beta, b.beta, rtol=0, atol=1e-10)
