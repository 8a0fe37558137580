"""Modes of the linearised equations against closed forms, an independently expanded
characteristic polynomial, the symbolic Jacobian, and the nonlinear integrator."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest
import scipy.linalg
import sympy as sp

from gyrocompass import BaseMotion, Earth, Gyrocompass, InitialState, Rotor, Scenario, simulate
from gyrocompass.analysis import modes
from gyrocompass.analysis.steady.linearise import Conditions, state_matrix
from gyrocompass.equations import derivation as dv
from paper_variants import scenario

EPS = np.finfo(float).eps


def exact_linear_roots(sc: Scenario, beta: float) -> tuple[float, float]:
    """(omega_n, omega_s) of the linear equations written out by hand for a = 0 (the
    docstring of ``modes``): a biquadratic in lambda, solved in closed form."""
    om, r = sc.earth.rate, sc.earth.radius
    phi, v, k = sc.base.latitude, sc.base.speed, sc.base.course
    wx = -v * math.cos(k) / r
    wy = om * math.cos(phi) + v * math.sin(k) / r
    wz = om * math.sin(phi) + v * math.sin(k) / r * math.tan(phi)
    wh = math.hypot(wx, wy)
    inst = sc.instrument
    je, h, mlg = inst.equatorial_inertia, inst.angular_momentum, inst.pendulosity * 9.81
    cb, sb = math.cos(beta), math.sin(beta)
    p = wz * sb + wh * cb
    oz = wz * cb - wh * sb
    m_a, m_b = je * cb * cb, je
    h1 = (h - 2 * je * p) * cb
    k_a = wh * cb * (h - je * p)
    k_b = h * p + mlg * cb - je * (p * p - oz * oz)
    # m_a m_b L^2 + (m_a k_b + m_b k_a + h1^2) L + k_a k_b = 0, L = lambda^2 = -omega^2.
    bq, cq = m_a * k_b + m_b * k_a + h1 * h1, k_a * k_b
    disc = math.sqrt(bq * bq - 4 * m_a * m_b * cq)
    big = (bq + disc) / (2 * m_a * m_b)
    small = cq / (m_a * m_b * big)  # Vieta: avoids the cancellation in (bq - disc)
    return math.sqrt(big), math.sqrt(small)


def test_state_matrix_against_symbolic_jacobian_and_finite_differences() -> None:
    rng = np.random.default_rng(7)
    rates = tuple(rng.uniform(-1.0, 1.0, 3))
    acc = tuple(rng.uniform(-1.0, 1.0, 3))
    cond = Conditions(rates, acc, je=0.7, h=1.3, ml=0.4, g=9.81, steady=True)  # type: ignore[arg-type]
    y = rng.uniform(-0.8, 0.8, 4)
    a = state_matrix(cond, y)

    eom = dv.derive()
    qdd = eom.accelerations().subs({dv.dw0x: 0, dv.dw0y: 0, dv.dw0z: 0})
    states = [dv.alpha, dv.beta, dv.alpha_dot, dv.beta_dot]
    jac = sp.Matrix(qdd).jacobian(states)
    args = [*states, dv.w0x, dv.w0y, dv.w0z, dv.a0x, dv.a0y, dv.a0z, dv.Je, dv.H, dv.ml, dv.g]
    values = [*y, *rates, *acc, 0.7, 1.3, 0.4, 9.81]
    symbolic = np.array(sp.lambdify(args, jac.tolist(), modules="math")(*values), dtype=float)
    # Both are exact; they differ by rounding of O(1) entries (a few hundred ulp).
    np.testing.assert_allclose(a[2:], symbolic, rtol=0, atol=1e-13)
    np.testing.assert_array_equal(a[:2], np.hstack([np.zeros((2, 2)), np.eye(2)]))

    # Central differences: truncation ~ h^2 f''' ~ 1e-12, rounding ~ eps/h ~ 1e-10.
    step = 1e-6
    for j in range(4):
        dy = np.zeros(4)
        dy[j] = step
        hi = np.array(cond.accelerations(math, list(y + dy)))
        lo = np.array(cond.accelerations(math, list(y - dy)))
        np.testing.assert_allclose(a[2:, j], (hi - lo) / (2 * step), rtol=0, atol=1e-8)


@pytest.mark.parametrize(
    "sc",
    [
        scenario(acceleration=(1.0, 1.0, 0.0)),  # the paper's example
        scenario(coriolis=True, course=200.0, latitude=-35.0),
    ],
    ids=["paper", "southern"],
)
def test_eigenvalues_are_the_roots_of_the_characteristic_polynomial(sc: Scenario) -> None:
    mo = modes(sc)
    # det(lambda I - A) expanded by SymPy, in exact arithmetic on the float entries.
    lam = sp.Symbol("lambda")
    a = sp.Matrix(4, 4, [sp.Rational(float(x)) for x in mo.state_matrix.ravel()])
    coeffs = [float(c) for c in sp.Poly((lam * sp.eye(4) - a).det(), lam).all_coeffs()]
    # The block formula takes at most two products per term: it may err by a few ulp of
    # the sum of the absolute values of its terms (c1 and c3 vanish for this conservative
    # system, so only that scale is meaningful for them).
    k, d = np.abs(mo.state_matrix[2:, :2]), np.abs(mo.state_matrix[2:, 2:])
    scale = [
        1.0,
        d[0, 0] + d[1, 1],
        d[0, 0] * d[1, 1] + d[0, 1] * d[1, 0] + k[0, 0] + k[1, 1],
        d[0, 0] * k[1, 1] + d[1, 1] * k[0, 0] + d[0, 1] * k[1, 0] + d[1, 0] * k[0, 1],
        k[0, 0] * k[1, 1] + k[0, 1] * k[1, 0],
    ]
    for mine, ref, size in zip(mo.characteristic_polynomial, coeffs, scale, strict=True):
        assert abs(mine - ref) <= 8 * EPS * size
    roots = np.roots(coeffs)
    roots = roots[np.argsort(-np.abs(roots))]
    lams = np.array(mo.eigenvalues)
    # Nutation pair: both routes are backward stable, error ~ eps |A| / |lambda| ~ 1e-15.
    assert np.sort_complex(roots[:2]) == pytest.approx(np.sort_complex(lams[:2]), rel=1e-11)
    # Slow pair: its absolute error is still ~ eps |A| ~ 1e-12 1/s, relative ~1e-9 of
    # 2e-4 1/s; 1e-7 leaves room for the companion matrix of numpy.roots.
    assert np.sort(np.abs(roots[2:].imag)) == pytest.approx(
        np.sort(np.abs(lams[2:].imag)), rel=1e-7
    )
    # Conservative: no growth or decay beyond that rounding.
    assert abs(mo.nutation_growth) < 1e-9 and abs(mo.slow_growth) < 1e-11
    assert mo.stable


def test_frequencies_against_the_exact_linear_equations() -> None:
    sc = scenario()  # a = 0: the case written out in closed form
    mo = modes(sc)
    w_n, w_s = exact_linear_roots(sc, mo.equilibrium.beta)
    # Two independent evaluations of the same exact linearisation: rounding only (the
    # slow root is limited by the eigen-solver, eps |A|/omega_s ~ 1e-9).
    assert mo.nutation_angular_frequency == pytest.approx(w_n, rel=1e-13)
    assert mo.slow_angular_frequency == pytest.approx(w_s, rel=1e-8)
    assert mo.nutation_frequency == pytest.approx(w_n / (2 * math.pi), rel=1e-13)
    assert mo.slow_period == pytest.approx(2 * math.pi / w_s, rel=1e-8)


def _classical(sc: Scenario) -> tuple[float, float, float]:
    """(classical omega_s, eps_h = H w cos(phi)/(m l g), tan beta*) for a ship at rest."""
    om, phi = sc.earth.rate, sc.base.latitude
    inst = sc.instrument
    mlg, h = inst.pendulosity * sc.earth.gravity, inst.angular_momentum
    return math.sqrt(mlg * om * math.cos(phi) / h), h * om * math.cos(phi) / mlg, 0.0


@pytest.mark.parametrize("offset", [1e-4, 1e-3])
def test_slow_frequency_against_the_classical_formula(offset: float) -> None:
    sc = scenario(speed=0.0, offset=offset)
    mo = modes(sc)
    w_cl, eps_h, _ = _classical(sc)
    tan_b = math.tan(mo.equilibrium.beta)
    om, phi = sc.earth.rate, sc.base.latitude
    inst = sc.instrument
    h, mlg = inst.angular_momentum, inst.pendulosity * sc.earth.gravity
    # Leading order in J_e*omega/H: omega_s^2 = (w_h/H)(m l g + H w_h + H w0z tan beta*).
    eps = eps_h + h * om * math.sin(phi) * tan_b / mlg
    # The coupling neglected there: the pendulum's own frequency against the nutation,
    # J_e m l g/H^2 (3e-7 at l = 0.1 mm, 3e-6 at 1 mm), and J_e omega/H (1e-8); each
    # enters omega_s with a factor 1/2.
    je = inst.equatorial_inertia
    neglected = je * mlg / h**2 + je * om / h
    assert mo.slow_angular_frequency / w_cl == pytest.approx(math.sqrt(1.0 + eps), rel=neglected)
    assert neglected < 1e-5  # and it is small
    # The classical formula is low by about eps/2: 1.9 % at l = 0.1 mm, 0.2 % at 1 mm.
    deviation = mo.slow_angular_frequency / w_cl - 1.0
    assert deviation == pytest.approx(0.5 * eps, rel=0.02)  # (1+eps)^(1/2) - 1 - eps/2 ~ eps^2/8
    assert 0.001 < deviation < 0.03


def test_classical_deviation_scales_inversely_with_pendulosity() -> None:
    # eps ~ H w_h/(m l g) + tan^2 beta*: tenfold l gives a tenfold smaller first term and a
    # hundredfold smaller second, so the ratio lies between 10 and 100, near 10 here.
    dev = []
    for offset in (1e-4, 1e-3):
        sc = scenario(speed=0.0, offset=offset)
        dev.append(modes(sc).slow_angular_frequency / _classical(sc)[0] - 1.0)
    assert 10.0 < dev[0] / dev[1] < 11.5


@pytest.mark.parametrize("latitude", [0.0, 40.0])
def test_free_gyroscope_nutation(latitude: float) -> None:
    # l = 0 and (practically) no Earth rate, base at rest: the linearised equations are
    # J_e cos^2(b) a'' + H cos(b) b' = 0, J_e b'' - H cos(b) a' = 0, so
    # J_e^2 cos^2(b) L^4 + H^2 cos^2(b) L^2 = 0: omega_n = H/J_e at any b.
    earth = Earth(rate=1e-30, radius=6.3e6, gravity=9.81)
    sc = scenario(latitude=latitude, speed=0.0, offset=0.0, earth=earth)
    mo = modes(sc)
    inst = sc.instrument
    # The free axis stays along the Earth's axis: beta* = latitude.
    assert mo.equilibrium.beta == pytest.approx(math.radians(latitude), abs=1e-14)
    # Corrections are 2 omega ~ 1e-30 1/s; rounding of |A| ~ H/J_e leaves ~1e-15.
    h_je = inst.angular_momentum / inst.equatorial_inertia
    assert mo.nutation_angular_frequency == pytest.approx(h_je, rel=1e-13)
    assert mo.slow_angular_frequency < 1e-12


def _zero_crossing_frequency(t: np.ndarray, x: np.ndarray) -> float:
    """Angular frequency from the upward zero crossings of ``x`` (a constant offset shifts
    every crossing alike, so it does not bias the period)."""
    i = np.nonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))[0]
    tc = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return float(2 * math.pi * (len(tc) - 1) / (tc[-1] - tc[0]))


def test_nutation_frequency_against_the_integrator() -> None:
    sc = scenario(acceleration=(1.0, 1.0, 0.0))  # the paper's example
    mo = modes(sc)
    eq = mo.equilibrium
    # A small kick of the inner gimbal: amplitude ~1e-3/3648 = 3e-7 rad, so the
    # nonlinear frequency shift (~amplitude^2) is far below the 1e-7 asked.
    start = replace(sc, initial=InitialState(eq.alpha, eq.beta, 0.0, 1e-3))
    tr = simulate(start, duration=0.05, output_step=1e-5, tolerance=1e-14)
    measured = _zero_crossing_frequency(tr.t, tr.beta_rate)
    # 29 periods at 172 samples each: interpolating a crossing errs by ~(omega dt)^3/6
    # of a step, ~1e-9 of the frequency.
    assert measured == pytest.approx(mo.nutation_angular_frequency, rel=1e-7)


def test_linearisation_against_the_integrator() -> None:
    # An instrument whose two modes differ by a factor ~30, so both act over the run:
    # H = 10 N m s, J_e = 1 kg m^2, m l = 18 kg m, omega = 0.01 rad/s.
    rotor = Rotor(axial_inertia=1.0, equatorial_inertia=1.0, spin_rate=10.0)
    sc = Scenario(
        Gyrocompass(rotor, offset=1.0, pendulum_mass=18.0),
        BaseMotion(
            latitude=math.radians(60.0),
            speed=10.0,
            course=math.radians(30.0),
            acceleration=(0.3, -0.2, 0.1),
        ),
        Earth(rate=0.01, radius=6.3e6, gravity=9.81),
    )
    mo = modes(sc)
    eq = mo.equilibrium
    # Here the pendulum stiffens the nutation too: omega_n^2 ~ (H/J_e)^2 + m l g/J_e.
    assert 30.0 < mo.nutation_angular_frequency / mo.slow_angular_frequency < 100.0
    t = np.linspace(0.0, 30.0, 301)  # about 1.1 slow periods and 80 nutation periods
    errors = []
    for size in (1e-5, 2e-5):
        dy = size * np.array([1.0, -0.5, 0.3, 0.2])
        start = replace(sc, initial=InitialState(eq.alpha + dy[0], eq.beta + dy[1], *dy[2:]))
        tr = simulate(start, duration=30.0, output_step=0.1, solver="dop853", tolerance=1e-13)
        exact = tr.states() - np.array([eq.alpha, eq.beta, 0.0, 0.0])
        linear = np.array([scipy.linalg.expm(mo.state_matrix * ti) @ dy for ti in t])
        errors.append(float(np.max(np.abs(exact - linear))) / size)
    # The linear solution is right to first order: the relative error is O(size).
    assert errors[0] < 1e-3
    # ... and it is the quadratic term: doubling the size doubles the relative error.
    assert errors[1] / errors[0] == pytest.approx(2.0, rel=0.05)


def test_reversed_spin_has_the_same_modes() -> None:
    sc = scenario(coriolis=True)
    rotor = sc.instrument.rotor
    rev = replace(
        sc, instrument=replace(sc.instrument, rotor=replace(rotor, spin_rate=-rotor.spin_rate))
    )
    a, b = modes(sc), modes(rev)
    assert b.stable
    assert b.nutation_angular_frequency == pytest.approx(a.nutation_angular_frequency, rel=1e-13)
    assert b.slow_angular_frequency == pytest.approx(a.slow_angular_frequency, rel=1e-8)


def test_to_dict_is_json() -> None:
    mo = modes(scenario(acceleration=(1.0, 1.0, 0.0)))
    data = json.loads(json.dumps(mo.to_dict(), allow_nan=False))
    assert data["nutation_rad_s"] == mo.nutation_angular_frequency
    assert data["nutation_hz"] == pytest.approx(data["nutation_rad_s"] / (2 * math.pi), rel=1e-15)
    assert data["slow_period_s"] == pytest.approx(2 * math.pi / data["slow_rad_s"], rel=1e-15)
    assert [complex(*z) for z in data["eigenvalues"]] == list(mo.eigenvalues)
    assert len(data["characteristic_polynomial"]) == 5


def test_nutation_frequency_to_first_order_in_the_stiffness() -> None:
    # docs/steady-state-and-modes.md: omega_n = H/J_e - 2P + (m l g cos b/H + P +
    # omega_h/cos b)/2 for a = 0; the pendulum's term m l g/(2H) is 6 times the 2P kept
    # by a formula without it.  Next order: J_e (stiffness/H)^2, ~1e-10 rad/s here.
    sc = scenario()
    mo = modes(sc)
    cond = Conditions.of(sc)
    beta = mo.equilibrium.beta
    wx, wy, wz = cond.rates
    wh = math.hypot(wx, wy)
    p = wz * math.sin(beta) + wh * math.cos(beta)
    first = cond.h / cond.je - 2 * p
    stiff = 0.5 * (cond.ml * cond.g * math.cos(beta) / cond.h + p + wh / math.cos(beta))
    assert abs(mo.nutation_angular_frequency - (first + stiff)) < 1e-9
    assert stiff > 5 * 2 * p


def test_values_zero_to_rounding_are_shown_as_zero_and_real_ones_kept() -> None:
    # The model is conservative: the odd coefficients of det(lambda I - A) and the real
    # parts of a stable spectrum are zero, computed as rounding; a top-heavy rotor's real
    # slow pair and every even coefficient are results and must survive.
    from gyrocompass.analysis.approximation.roots import coefficients_to_rounding, zero_to_rounding

    stable = modes(scenario())
    top = modes(scenario(offset=-1e-4))
    for mo in (stable, top):
        poly = coefficients_to_rounding(mo.characteristic_polynomial, mo.eigenvalues)
        assert poly[1] == poly[3] == 0.0
        assert poly[0] == 1.0 and poly[2] > 0.0 and poly[4] != 0.0
    assert all(z.real == 0.0 for z in zero_to_rounding(stable.eigenvalues))
    assert any(z.real != 0.0 for z in stable.eigenvalues)  # computed as rounding
    slow = zero_to_rounding(top.eigenvalues)[2:]
    assert [z.imag for z in slow] == [0.0, 0.0]
    assert slow[0].real == pytest.approx(top.slow_growth, rel=1e-12) and slow[0].real > 1e-4
