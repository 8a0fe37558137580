"""The free gyroscope (no pendulum moment): closed-form solutions.

Without a moment the rotor's angular momentum L about A is fixed in inertial space.
For the axisymmetric rotor with massless gimbals, :math:`\\dot{\\mathbf y}_1 =
(\\mathbf L/J_e)\\times\\mathbf y_1`: the spin axis turns about L at
:math:`\\Omega_n = |\\mathbf L|/J_e = \\sqrt{H^2 + J_e^2\\omega_\\perp^2}/J_e` on a cone
of half-angle :math:`\\arctan(J_e\\omega_\\perp/H)`, :math:`\\omega_\\perp` being the
transverse rate.  For the gimbal equations this nutation frequency does not depend on
the elevation β0 (to first order :math:`J_e\\cos^2\\beta\\,\\ddot\\alpha = -H\\cos\\beta\\,
\\dot\\beta`, :math:`J_e\\ddot\\beta = H\\cos\\beta\\,\\dot\\alpha` give
:math:`\\Omega_n = H/J_e`): the cos β of the azimuth's inertia cancels that of its
gyroscopic coupling.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from numpy.typing import NDArray

from gyrocompass.equations import System, base_kinematics
from gyrocompass.model import BaseMotion, Earth, InitialState, Scenario
from gyrocompass.paper.example import paper_instrument
from gyrocompass.solvers import simulate
from gyrocompass.solvers.reference import ScipyStepper
from gyrocompass.solvers.taylor import TaylorStepper


def spin_axis(alpha: NDArray, beta: NDArray) -> NDArray:
    """y1 in geographic axes (E, N, Up), rows per sample."""
    return np.column_stack(
        [-np.sin(alpha) * np.cos(beta), np.cos(alpha) * np.cos(beta), np.sin(beta)]
    )


def rotate(v: NDArray, axis: NDArray, angle: NDArray) -> NDArray:
    """Rodrigues: turn v about the unit ``axis`` by ``angle`` (one per row)."""
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    return v * c + np.cross(axis, v) * s + axis * (v @ axis)[:, None] * (1.0 - c)


def momentum(y0: tuple[float, ...], w0: NDArray, je: float, H: float) -> NDArray:
    """L/… at t = 0 in geographic axes, from the absolute rate of the Resal trihedron."""
    al, be, ad, bd = y0
    x1 = np.array([math.cos(al), math.sin(al), 0.0])
    z1 = np.array([math.sin(al) * math.sin(be), -math.cos(al) * math.sin(be), math.cos(be)])
    y1 = spin_axis(np.array([al]), np.array([be]))[0]
    om = w0 + ad * np.array([0.0, 0.0, 1.0]) + bd * x1
    return je * (om @ x1) * x1 + je * (om @ z1) * z1 + H * y1


# The paper's rotor without its pendulum (l = 0).
INSTRUMENT = replace(paper_instrument(), offset=0.0)
JE, H = INSTRUMENT.equatorial_inertia, INSTRUMENT.angular_momentum


def _run_fixed_base(
    stepper: TaylorStepper | ScipyStepper, y0: tuple[float, ...], ml: float, g: float, t: NDArray
) -> NDArray:
    """The steady 4-state system with ω0 = 0 and a = 0 (Earth's validation forbids a
    zero rate, so the system is driven directly)."""
    pars = [JE, H, ml, g, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    stepper.reset(0.0, list(y0), pars)
    out, err = stepper.sample(t)
    assert err is None
    return out


Y0 = (0.2, 0.5, 30.0, -20.0)  # large rates: a cone of 1e-2 rad, Ω_n 4e-5 above H/Je
TIMES = np.linspace(0.0, 0.05, 2001)  # 29 periods, 70 samples per period


@pytest.mark.parametrize(
    ("ml", "g", "solver"),
    [(0.0, 9.81, "taylor"), (4.6e-5, 0.0, "taylor"), (0.0, 9.81, "dop853")],
    ids=["l=0", "g=0", "l=0 dop853"],
)
def test_spin_axis_cones_about_the_fixed_momentum(ml: float, g: float, solver: str) -> None:
    system = System(True)
    if solver == "taylor":
        stepper: TaylorStepper | ScipyStepper = TaylorStepper(system, 1e-15, 10)
    else:
        stepper = ScipyStepper(solver, system, 1e-13)
    out = _run_fixed_base(stepper, Y0, ml, g, TIMES)
    L = momentum(Y0, np.zeros(3), JE, H)
    axis = L / np.linalg.norm(L)
    rate = np.linalg.norm(L) / JE
    y1_0 = spin_axis(np.array([Y0[0]]), np.array([Y0[1]]))[0]
    exact = rotate(np.broadcast_to(y1_0, (len(TIMES), 3)), axis, rate * TIMES)
    got = spin_axis(out[:, 0], out[:, 1])
    # A relative error ε in the nutation rate shows as ε·Ω_n·t·(cone 9e-3) ≈ 1.6ε after
    # 29 periods; using H/Je for Ω_n (ε = 4e-5) would fail by 6e-5.  The integrators'
    # own error is 1e-13 at most (seen: 6e-16 heyoka at 1e-15, 2e-14 DOP853 at 1e-13).
    np.testing.assert_allclose(got, exact, rtol=0, atol=1e-13)

    # The cone's half-angle is arctan(Je ω⊥ / H), constant.
    w_perp = math.hypot(Y0[3], Y0[2] * math.cos(Y0[1]))
    half_angle = math.atan(JE * w_perp / H)
    angle = np.arctan2(np.linalg.norm(np.cross(got, axis), axis=1), got @ axis)
    np.testing.assert_allclose(angle, half_angle, rtol=1e-9)


def test_nutation_frequency_does_not_depend_on_elevation() -> None:
    """Measured from the run (zero crossings of β̇), against |L|/Je, at β0 = 0 and 0.5."""
    system = System(True)
    t = np.linspace(0.0, 0.05, 20001)  # 700 samples per period
    for beta0 in (0.0, 0.5):
        y0 = (0.1, beta0, 0.01, 0.0)  # the paper's initial rate
        out = _run_fixed_base(TaylorStepper(system, 1e-15, 10), y0, 0.0, 9.81, t)
        bd = out[:, 3]
        idx = np.nonzero(np.sign(bd[:-1]) != np.sign(bd[1:]))[0]
        # Linear interpolation at a zero of a near-sinusoid: error ~ (Δt Ω)³ ~ 1e-8 s·Ω.
        crossings = t[idx] - bd[idx] * (t[idx + 1] - t[idx]) / (bd[idx + 1] - bd[idx])
        measured = math.pi * (len(crossings) - 1) / (crossings[-1] - crossings[0])
        L = momentum(y0, np.zeros(3), JE, H)
        exact = np.linalg.norm(L) / JE
        assert measured == pytest.approx(exact, rel=1e-9)
        # The "H/(Je cos β0)" one might guess is 14% off at β0 = 0.5.
        if beta0 > 0:
            assert abs(measured - H / (JE * math.cos(beta0))) > 0.1 * exact


def test_free_gyro_on_the_rotating_earth() -> None:
    """Through simulate(): l = 0 on a steadily moving ship on the real Earth.

    L is fixed in inertial space, the geographic frame turns at the constant ω0, so in
    geographic axes y1(t) = R(ω̂0, −|ω0| t) R(L̂, Ω_n t) y1(0): the apparent drift of a
    free gyroscope (1.5e-3 rad in 20 s) with its nutation on top."""
    base = BaseMotion(latitude=0.8, speed=10.0, course=0.7, acceleration=(0.5, -0.3, 0.2))
    init = InitialState(alpha=0.05, beta=0.02, alpha_rate=0.01, beta_rate=0.0)
    sc = Scenario(INSTRUMENT, base, Earth.preset("wgs84"), init)
    duration = 20.0
    tr = simulate(sc, duration=duration, output_step=0.01, tolerance=1e-15)
    assert tr.completed
    w0 = np.array(base_kinematics(sc).rates)
    L = momentum(init.as_tuple(), w0, JE, H)
    y1_0 = spin_axis(np.array([init.alpha]), np.array([init.beta]))[0]
    inertial = rotate(
        np.broadcast_to(y1_0, (len(tr.t), 3)), L / np.linalg.norm(L), np.linalg.norm(L) / JE * tr.t
    )
    w_norm = np.linalg.norm(w0)
    exact = rotate(inertial, w0 / w_norm, -w_norm * tr.t)
    got = spin_axis(tr.alpha, tr.beta)
    # 11600 nutation periods, 6e4 steps at tol 1e-15 (seen: 7e-16); leaving out the
    # Earth's rotation would be off by 1e-3.
    np.testing.assert_allclose(got, exact, rtol=0, atol=1e-13)
    drift = np.arccos(np.clip(got[-1] @ y1_0, -1.0, 1.0))
    assert drift > 1e-3  # the Earth's rotation is seen
