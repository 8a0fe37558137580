"""Kinematics of the moving base against a ship moving on a sphere in Earth-fixed axes.

The independent route never uses eq. (1): the ship's position on a sphere of radius R
in Earth-centred Earth-fixed (ECEF) Cartesian axes, the local east/north/up axes as
vectors in them, and time derivatives along the ship's motion

.. math::  \\dot\\varphi = v\\cos K/R,\\quad \\dot\\lambda = v\\sin K/(R\\cos\\varphi),
           \\quad \\dot v,\\ \\dot K \\text{ given}.

The geographic frame's angular velocity is :math:`\\Omega\\hat z +
\\tfrac12\\sum_i \\mathbf e_i\\times\\dot{\\mathbf e}_i`; the acceleration relative to
the frame in which g is measured is the ECEF acceleration plus
:math:`2\\boldsymbol\\Omega\\times\\mathbf v`.  Derivatives are taken by the complex step
(exact to rounding) and, once, by finite differences of positions from an integrated
track.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from gyrocompass.equations import _generated as gen
from gyrocompass.equations import base_kinematics
from gyrocompass.model import BaseMotion, Earth, Harmonic, Leg, Scenario
from gyrocompass.paper.example import paper_instrument

STEP = 1e-30  # complex step


class Ship:
    """A ship on a rotating sphere: state (φ, λ, v, K) and its rates."""

    def __init__(self, omega: float, radius: float) -> None:
        self.omega, self.radius = omega, radius

    @staticmethod
    def enu(phi: complex, lam: complex) -> NDArray[np.complex128]:
        """Rows: east, north, up unit vectors in ECEF components."""
        sp_, cp = np.sin(phi), np.cos(phi)
        sl, cl = np.sin(lam), np.cos(lam)
        return np.array(
            [[-sl, cl, 0.0 * sl], [-sp_ * cl, -sp_ * sl, cp], [cp * cl, cp * sl, sp_]],
            dtype=complex,
        )

    def rates(self, y: NDArray[np.complex128], v_dot: float, k_dot: float) -> NDArray:
        phi, _lam, v, k = y
        return np.array(
            [
                v * np.cos(k) / self.radius,
                v * np.sin(k) / (self.radius * np.cos(phi)),
                v_dot,
                k_dot,
            ]
        )

    def position(self, y: NDArray) -> NDArray:
        return self.radius * self.enu(y[0], y[1])[2]

    def velocity(self, y: NDArray) -> NDArray:
        """Earth-relative velocity, ECEF components: v (sin K e_E + cos K e_N)."""
        axes = self.enu(y[0], y[1])
        return y[2] * (np.sin(y[3]) * axes[0] + np.cos(y[3]) * axes[1])

    def frame_rate(self, y: NDArray, v_dot: float, k_dot: float) -> NDArray:
        """Angular velocity of the geographic frame (inertial), geographic components."""
        h = STEP
        yd = self.rates(y.astype(complex), v_dot, k_dot).real
        axes = self.enu(y[0], y[1]).real
        axes_dot = self.enu(y[0] + 1j * h * yd[0], y[1] + 1j * h * yd[1]).imag / h
        transport = 0.5 * sum(np.cross(axes[i], axes_dot[i]) for i in range(3))
        earth = np.array([0.0, 0.0, self.omega])
        return axes @ (earth + transport)

    def along(
        self, f: Callable[[NDArray], NDArray], y: NDArray, v_dot: float, k_dot: float
    ) -> NDArray:
        """d/dt f(y) along the ship's motion (complex step)."""
        yd = self.rates(y.astype(complex), v_dot, k_dot).real
        return np.asarray(f(y + 1j * STEP * yd)).imag / STEP

    def acceleration(self, y: NDArray, v_dot: float, k_dot: float) -> NDArray:
        """ECEF acceleration plus 2Ω×v, in geographic components."""
        acc = self.along(self.velocity, y, v_dot, k_dot)
        vel = self.velocity(y).real
        coriolis = 2.0 * np.cross(np.array([0.0, 0.0, self.omega]), vel)
        return self.enu(y[0], y[1]).real @ (acc + coriolis)


# An exaggerated world (small sphere, fast spin, fast ship) makes the transport terms
# v/R as large as the Earth rate, so each term is tested; then the real Earth.
WORLDS = [
    pytest.param(Ship(omega=0.3, radius=50.0), 7.0, id="exaggerated"),
    pytest.param(Ship(omega=7.292115e-5, radius=6.371e6), 15.0, id="earth"),
]


def states(ship: Ship, speed: float, n: int, seed: int) -> list[tuple[NDArray, float, float]]:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        y = np.array(
            [rng.uniform(-1.3, 1.3), rng.uniform(-3, 3), speed * rng.uniform(0.2, 1.0), 0.0]
        )
        y[3] = rng.uniform(-math.pi, math.pi)
        v_dot = rng.normal() * speed / 10.0
        k_dot = rng.normal() * 0.05
        out.append((y, v_dot, k_dot))
    return out


@pytest.mark.parametrize(("ship", "speed"), WORLDS)
def test_base_rates_are_the_geographic_frames_rate(ship: Ship, speed: float) -> None:
    """Eq. (1) against the rate of the east/north/up axes of a ship on the sphere."""
    for y, v_dot, k_dot in states(ship, speed, 30, seed=1):
        expected = ship.frame_rate(y, v_dot, k_dot)
        got = gen.base_rates(math, y[0], y[2], y[3], ship.omega, ship.radius)
        # Rounding of O(10) operations on the rates: 1e-14 of the largest component.
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-14 * np.abs(expected).max())


def frame_rate_analytic(ship: Ship, y: NDArray) -> NDArray:
    """As :meth:`Ship.frame_rate`, with the axes' derivatives written out, so that it
    can itself be differentiated by the complex step (ω0 depends on φ, λ, v, K only)."""
    sp_, cp = np.sin(y[0]), np.cos(y[0])
    sl, cl = np.sin(y[1]), np.cos(y[1])
    zero = 0.0 * sl
    d_phi = np.array([[zero, zero, zero], [-cp * cl, -cp * sl, -sp_], [-sp_ * cl, -sp_ * sl, cp]])
    d_lam = np.array([[-cl, -sl, zero], [sp_ * sl, -sp_ * cl, zero], [-cp * sl, cp * cl, zero]])
    yd = ship.rates(y, 0.0, 0.0)
    axes = ship.enu(y[0], y[1])
    axes_dot = d_phi * yd[0] + d_lam * yd[1]
    transport = 0.5 * sum(np.cross(axes[i], axes_dot[i]) for i in range(3))
    return axes @ (np.array([0.0, 0.0, ship.omega]) + transport)


@pytest.mark.parametrize(("ship", "speed"), WORLDS)
def test_rate_derivatives_along_a_manoeuvre(ship: Ship, speed: float) -> None:
    """dω0/dt (turning, speeding up, latitude following the track) against the complex-step
    derivative of the geographic frame's rate, and of the generated base rates."""
    for y, v_dot, k_dot in states(ship, speed, 30, seed=2):
        phi_dot = y[2] * math.cos(y[3]) / ship.radius
        got = np.array(
            gen.base_rate_derivatives(
                math, y[0], y[2], y[3], phi_dot, v_dot, k_dot, ship.omega, ship.radius
            )
        )
        scale = np.abs(got).max()
        # The written-out axis derivatives agree with the complex-step ones ...
        rate = ship.frame_rate(y, v_dot, k_dot)
        np.testing.assert_allclose(
            frame_rate_analytic(ship, y.astype(complex)).real,
            rate,
            rtol=0,
            atol=1e-14 * np.abs(rate).max(),
        )
        # ... so the complex-step time derivative of the frame rate is an independent
        # dω0/dt.  Rounding of O(10) operations: 1e-13 of the largest component.
        expected = ship.along(lambda z: frame_rate_analytic(ship, z), y, v_dot, k_dot)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-13 * scale)
        # And the generated rates, differentiated along the manoeuvre.
        from_rates = ship.along(lambda z: _gen_rates(z, ship.omega, ship.radius), y, v_dot, k_dot)
        np.testing.assert_allclose(got, from_rates, rtol=0, atol=1e-13 * scale)


def _gen_rates(z: NDArray, omega: float, radius: float) -> NDArray:
    return np.array(gen.base_rates(np, z[0], z[2], z[3], omega, radius))


@pytest.mark.parametrize(("ship", "speed"), WORLDS)
def test_base_acceleration_on_the_sphere(ship: Ship, speed: float) -> None:
    """track + Coriolis/transport = ECEF acceleration of the ship + 2Ω×v (geographic)."""
    for y, v_dot, k_dot in states(ship, speed, 30, seed=3):
        phi_dot = y[2] * math.cos(y[3]) / ship.radius
        track = gen.track_acceleration(math, y[0], y[2], y[3], phi_dot, v_dot, k_dot)
        cor = gen.coriolis_acceleration(math, y[0], y[2], y[3], ship.omega, ship.radius)
        got = np.add(track, cor)
        expected = ship.acceleration(y, v_dot, k_dot)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-13 * np.abs(expected).max())


def test_turn_and_speed_change_accelerations() -> None:
    """A turn gives v·K̇ to starboard (across the track); a speed change v̇ along it."""
    phi, v, course = 0.7, 12.0, 0.4
    along = np.array([math.sin(course), math.cos(course), 0.0])
    starboard = np.array([math.cos(course), -math.sin(course), 0.0])
    turn = np.array(gen.track_acceleration(math, phi, v, course, 0.0, 0.0, 0.02))
    # Exact products of a few numbers: rounding only.
    np.testing.assert_allclose(turn, v * 0.02 * starboard, rtol=1e-15, atol=1e-17)
    speed_up = np.array(gen.track_acceleration(math, phi, v, course, 0.0, 0.3, 0.0))
    np.testing.assert_allclose(speed_up, 0.3 * along, rtol=1e-15, atol=1e-17)


@pytest.mark.parametrize(("ship", "speed"), WORLDS)
def test_coriolis_part_is_coriolis_plus_curvature(ship: Ship, speed: float) -> None:
    """coriolis_acceleration − 2Ω×v is the Earth-relative acceleration of a ship that keeps
    speed and course (the sphere's curvature); its vertical part is −v²/R."""
    for y, _, _ in states(ship, speed, 20, seed=4):
        phi, v, k = y[0], y[2], y[3]
        cor = np.array(gen.coriolis_acceleration(math, phi, v, k, ship.omega, ship.radius))
        earth = ship.omega * np.array([0.0, math.cos(phi), math.sin(phi)])
        vel = v * np.array([math.sin(k), math.cos(k), 0.0])
        curvature = cor - 2.0 * np.cross(earth, vel)
        ecef = ship.acceleration(y, 0.0, 0.0) - 2.0 * np.cross(earth, vel)
        scale = np.abs(cor).max()
        np.testing.assert_allclose(curvature, ecef, rtol=0, atol=1e-13 * scale)
        assert curvature[2] == pytest.approx(-v * v / ship.radius, rel=1e-12)


def test_acceleration_from_positions_of_an_integrated_track() -> None:
    """Second differences of ECEF positions along a turning, accelerating track."""
    ship = Ship(omega=0.3, radius=50.0)
    y0 = np.array([0.6, 0.2, 5.0, 0.9])
    v_dot, k_dot = 0.4, 0.1

    def rhs(_t: float, y: NDArray) -> NDArray:
        return ship.rates(y.astype(complex), v_dot, k_dot).real

    h = 1e-3
    sol = solve_ivp(rhs, (0.0, h), y0, method="DOP853", rtol=1e-13, atol=1e-14)
    back = solve_ivp(rhs, (0.0, -h), y0, method="DOP853", rtol=1e-13, atol=1e-14)
    r = [ship.position(y).real for y in (back.y[:, -1], y0, sol.y[:, -1])]
    acc_ecef = (r[0] - 2.0 * r[1] + r[2]) / (h * h)
    vel = ship.velocity(y0).real
    axes = ship.enu(y0[0], y0[1]).real
    expected = axes @ (acc_ecef + 2.0 * np.cross([0.0, 0.0, ship.omega], vel))
    phi_dot = y0[2] * math.cos(y0[3]) / ship.radius
    got = np.add(
        gen.track_acceleration(math, y0[0], y0[2], y0[3], phi_dot, v_dot, k_dot),
        gen.coriolis_acceleration(math, y0[0], y0[2], y0[3], ship.omega, ship.radius),
    )
    # Truncation h²|r''''|/12 ~ 1e-7 and position errors 1e-12/h² ~ 1e-6 (R = 50 m);
    # the accelerations are O(1) m/s².
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-5)


# --------------------------------------------------------------------------------------
# The numeric base kinematics of a scenario (system.base_kinematics).


def _scenario(base: BaseMotion) -> Scenario:
    return Scenario(paper_instrument(), base, Earth.preset("wgs84"))


def test_base_kinematics_of_a_voyage_with_vibration() -> None:
    """In a turn: track + Coriolis + the steady acceleration + surge/sway/heave harmonics."""
    harmonics = (
        Harmonic("surge", 0.3, 5.0, 0.1),
        Harmonic("sway", 0.2, 7.0, 0.4),
        Harmonic("heave", 0.5, 9.0, 1.0),
    )
    base = BaseMotion(
        latitude=0.9,
        speed=10.0,
        course=0.3,
        acceleration=(0.01, -0.02, 0.03),
        legs=(Leg.steady(10.0), Leg.turn(course=1.3, turn_rate=0.01)),
        harmonics=harmonics,
        follow_latitude=True,
    )
    sc = _scenario(base)
    earth = sc.earth
    t = 50.0  # inside the turn (10 s steady, then 100 s of turn)
    course = 0.3 + 0.01 * (t - 10.0)
    state = (0.9, 10.0, course)
    kin = base_kinematics(sc, t, state)
    ship = Ship(earth.rate, earth.radius)
    y = np.array([0.9, 0.0, 10.0, course])
    # Ship frame: surge along the track, sway to starboard, heave up.
    along = np.array([math.sin(course), math.cos(course), 0.0])
    starboard = np.array([math.cos(course), -math.sin(course), 0.0])
    up = np.array([0.0, 0.0, 1.0])
    vib = sum(
        h.amplitude * math.sin(h.angular_frequency * t + h.phase) * e
        for h, e in zip(harmonics, (along, starboard, up), strict=True)
    )
    expected = ship.acceleration(y, 0.0, 0.01) + np.array(base.acceleration) + vib
    # Rounding of the m/s² values: 1e-13 of the largest (gravity is not in it).
    np.testing.assert_allclose(kin.acceleration, expected, rtol=0, atol=1e-13)
    np.testing.assert_allclose(kin.rates, ship.frame_rate(y, 0.0, 0.01), rtol=1e-13)
    # Latitude following and the turn both change ω0; eq. (1) is not used here.
    expected_rate = ship.along(lambda z: frame_rate_analytic(ship, z), y, 0.0, 0.01)
    np.testing.assert_allclose(
        kin.rate_derivatives, expected_rate, rtol=0, atol=1e-13 * np.abs(expected_rate).max()
    )


def test_base_kinematics_without_coriolis() -> None:
    """coriolis=False leaves only the steady acceleration for a steady ship."""
    base = BaseMotion(
        latitude=1.0, speed=20.0, course=0.5, acceleration=(1.0, 1.0, 0.0), coriolis=False
    )
    kin = base_kinematics(_scenario(base))
    np.testing.assert_allclose(kin.acceleration, (1.0, 1.0, 0.0), rtol=0, atol=1e-15)
    assert kin.rate_derivatives == (0.0, 0.0, 0.0)
