"""The derived equations of motion against independent routes.

* The generated code evaluates the SymPy derivation (random states, to rounding).
* Newton–Euler with rotation matrices: the rate of the rotor's angular momentum about
  the suspension point equals the moment of gravity and of the inertial force, along
  the two gimbal axes z0 and x1 (massless, frictionless gimbals carry no moment there).
* Lagrange's equations with the spin angle kept as a coordinate: the Routhian
  reduction loses nothing and does not depend on the axial inertia J0.
* The Jacobi integral's time derivative vanishes along the flow of steady motion.

The independent routes use NumPy only, and differentiate along the motion by the
complex step, :math:`f'(x)\\,v = \\operatorname{Im} f(x + i h v)/h` with
:math:`h = 10^{-30}`: exact to rounding (no subtraction), so residuals that should
vanish come out at the level of :math:`10^{-16}` times the size of the terms.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest
import sympy as sp
from numpy.typing import NDArray

from gyrocompass.equations import _generated as gen
from gyrocompass.equations import codegen
from gyrocompass.equations import derivation as d
from gyrocompass.paper.example import paper_scenario

Array = NDArray[np.complex128]
STEP = 1e-30  # complex step: no subtractive cancellation, any tiny step is exact


@dataclass(frozen=True)
class Params:
    je: float
    j0: float
    H: float
    ml: float
    g: float


# O(1) parameters make every term of the equations count; the paper's rotor (20000 rpm,
# H/Je ~ 3.6e3 1/s) checks the same identities where the gyroscopic terms dominate.
UNIT = Params(je=0.7, j0=1.1, H=2.3, ml=0.4, g=9.81)
_PAPER = paper_scenario()
PAPER = Params(
    je=_PAPER.instrument.equatorial_inertia,
    j0=_PAPER.instrument.rotor.axial_inertia,
    H=_PAPER.instrument.angular_momentum,
    ml=_PAPER.instrument.pendulosity,
    g=_PAPER.earth.gravity,
)


@dataclass(frozen=True)
class Sample:
    """A random instant: state, base rates and their rates, base acceleration."""

    q: NDArray[np.float64]  # alpha, beta
    qd: NDArray[np.float64]  # alpha_dot, beta_dot
    w0: NDArray[np.float64]
    dw0: NDArray[np.float64]
    a0: NDArray[np.float64]

    def qdd(self, p: Params) -> NDArray[np.float64]:
        out = gen.accelerations(
            math, *self.q, *self.qd, *self.w0, *self.dw0, *self.a0, p.je, p.H, p.ml, p.g
        )
        return np.array(out, dtype=float)


def samples(n: int, seed: int, rate_scale: float = 1.0) -> list[Sample]:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        # |beta| < 1.2 rad keeps cos(beta) > 0.36: the Cardan suspension is far from lock.
        q = np.array([rng.uniform(-math.pi, math.pi), rng.uniform(-1.2, 1.2)])
        out.append(
            Sample(
                q=q,
                qd=rng.normal(size=2) * rate_scale,
                w0=rng.normal(size=3) * rate_scale,
                dw0=rng.normal(size=3) * rate_scale,
                a0=rng.normal(size=3),
            )
        )
    return out


# --------------------------------------------------------------------------------------
# Independent kinematics: rotation matrices in NumPy (complex-safe).


def rot_z(a: complex) -> Array:
    """Rows are the axes turned by ``a`` about z, in the old axes' components."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]], dtype=complex)


def rot_x(b: complex) -> Array:
    c, s = np.cos(b), np.sin(b)
    return np.array([[1, 0, 0], [0, c, s], [0, -s, c]], dtype=complex)


def rot_y(c_: complex) -> Array:
    c, s = np.cos(c_), np.sin(c_)
    return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]], dtype=complex)


def resal(alpha: complex, beta: complex) -> Array:
    """Rows x1, y1, z1 in geographic components: alpha about z0, then beta about x1."""
    return rot_x(beta) @ rot_z(alpha)


def frame_rate(alpha: complex, beta: complex, ad: complex, bd: complex, w0: Array) -> Array:
    """Absolute angular velocity of the Resal trihedron, geographic components."""
    x1 = resal(alpha, beta)[0]
    return w0 + ad * np.array([0, 0, 1], dtype=complex) + bd * x1


def angular_momentum(
    alpha: complex, beta: complex, ad: complex, bd: complex, w0: Array, p: Params
) -> Array:
    """L = Je(Ω·x1)x1 + Je(Ω·z1)z1 + H y1 about A, geographic components."""
    x1, y1, z1 = resal(alpha, beta)
    om = frame_rate(alpha, beta, ad, bd, w0)
    return p.je * (om @ x1) * x1 + p.je * (om @ z1) * z1 + p.H * y1


def moment(alpha: float, beta: float, a0: NDArray[np.float64], p: Params) -> NDArray[np.float64]:
    """Moment about A of m(g − a) at C, AC = −l z1."""
    z1 = resal(alpha, beta)[2].real
    force_per_l = p.ml * (np.array([0.0, 0.0, -p.g]) - a0)  # m*l*(g - a): l folded in
    return np.cross(-z1, force_per_l)


def along_motion(f: Callable[..., Array], s: Sample, qdd: NDArray[np.float64]) -> Array:
    """d/dt of f(alpha, beta, alpha_dot, beta_dot, w0) along the motion, by complex step."""
    h = STEP
    args = (
        s.q[0] + 1j * h * s.qd[0],
        s.q[1] + 1j * h * s.qd[1],
        s.qd[0] + 1j * h * qdd[0],
        s.qd[1] + 1j * h * qdd[1],
        s.w0 + 1j * h * s.dw0,
    )
    return np.asarray(f(*args)).imag / h


# --------------------------------------------------------------------------------------
# The generated code is the derivation.


@pytest.fixture(scope="module")
def eom() -> d.EquationsOfMotion:
    return d.derive()


def _lambdify_acc(eom: d.EquationsOfMotion) -> Callable[..., tuple[float, float]]:
    args = (*codegen.STATE, *codegen.BASE, *codegen.PARAMS)
    return sp.lambdify(args, list(eom.accelerations()), modules="math")


@pytest.mark.parametrize(("params", "scale"), [(UNIT, 1.0), (PAPER, 1e-2)])
def test_generated_accelerations_equal_the_derivation(
    eom: d.EquationsOfMotion, params: Params, scale: float
) -> None:
    derived = _lambdify_acc(eom)
    diffs, sizes = [], []
    for s in samples(200, seed=1, rate_scale=scale):
        args = (*s.q, *s.qd, *s.w0, *s.dw0, *s.a0, params.je, params.H, params.ml, params.g)
        ref = np.array(derived(*args))
        diffs.append(np.abs(s.qdd(params) - ref))
        sizes.append(np.abs(ref))
    # The two are different but exact arrangements of the same expression; each is
    # a few tens of operations, so they agree to ~10 roundings of the largest value.
    # Normwise over the batch (a per-sample relative error is meaningless where an
    # acceleration happens to cancel to near zero).
    rel = np.max(diffs, axis=0) / np.max(sizes, axis=0)
    assert np.all(rel < 1e-14), rel


def test_residuals_vanish_at_the_generated_accelerations() -> None:
    for p in (UNIT, PAPER):
        for s in samples(50, seed=2):
            qdd = s.qdd(p)
            args = (*s.q, *s.qd, *qdd, *s.w0, *s.dw0, *s.a0, p.je, p.H, p.ml, p.g)
            res = np.array(gen.residuals(math, *args))
            # M q'' and F are each of the size of the mass times the acceleration;
            # residual ~ rounding of that product.
            size = p.je * np.abs(qdd) + p.H * (np.abs(s.qd).sum() + np.abs(s.w0).sum())
            assert np.all(np.abs(res) < 1e-13 * size), (res, size)


def test_body_rates_are_the_papers_eq3(eom: d.EquationsOfMotion) -> None:
    """Eq. (3) as printed (it is correct), against the rates built from rotations."""
    a, b, ad, bd = d.alpha, d.beta, d.alpha_dot, d.beta_dot
    gdot = sp.Symbol("gamma_dot")
    om = eom.omega_resal.subs(sp.Derivative(sp.Function("gamma", real=True)(d.t), d.t), gdot)
    printed = [
        bd + d.w0x * sp.cos(a) + d.w0y * sp.sin(a),
        (-d.w0x * sp.sin(a) + d.w0y * sp.cos(a)) * sp.cos(b) + (d.w0z + ad) * sp.sin(b) + gdot,
        (d.w0x * sp.sin(a) - d.w0y * sp.cos(a)) * sp.sin(b) + (d.w0z + ad) * sp.cos(b),
    ]
    for k in range(3):
        assert sp.simplify(om[k] - printed[k]) == 0, k


def test_generalised_forces_are_the_papers_eq5(eom: d.EquationsOfMotion) -> None:
    a, b = d.alpha, d.beta
    printed = [
        d.ml * (d.a0x * sp.cos(a) + d.a0y * sp.sin(a)) * sp.sin(b),
        d.ml * ((d.a0x * sp.sin(a) - d.a0y * sp.cos(a)) * sp.cos(b) - (d.a0z + d.g) * sp.sin(b)),
    ]
    for k in range(2):
        assert sp.simplify(eom.generalised_forces[k] - printed[k]) == 0, k


def test_mass_matrix_is_diagonal_cardan(eom: d.EquationsOfMotion) -> None:
    """M = diag(Je cos²β, Je): the azimuth inertia vanishes at gimbal lock."""
    expected = sp.Matrix([[d.Je * sp.cos(d.beta) ** 2, 0], [0, d.Je]])
    assert sp.simplify(eom.mass_matrix - expected) == sp.zeros(2, 2)


def test_printer_writes_what_sympy_means() -> None:
    """The generated text of random rational expressions evaluates to SymPy's value
    (squares print as products, which need parentheses inside quotients)."""
    x, y, z, a = sp.symbols("x y z a")
    values = {"x": 1.3, "y": 0.7, "z": -2.1, "a": 0.37}
    printer = codegen._Printer({"fully_qualified_modules": False})
    rng = np.random.default_rng(3)
    for _ in range(200):
        expr: sp.Expr = sp.Integer(int(rng.integers(-3, 4)))
        for _ in range(int(rng.integers(1, 6))):
            base = [x, y, z, a][int(rng.integers(4))]
            term = base ** int(rng.choice([1, 2, -1, -2])) * int(rng.choice([-2, -1, 1, 3]))
            expr = expr + term if rng.random() < 0.5 else expr * term
        text = printer.doprint(expr)
        value = eval(text, {}, dict(values))
        exact = float(expr.subs({sp.Symbol(k): v for k, v in values.items()}))
        # A handful of operations on O(1) numbers: a few roundings.
        assert value == pytest.approx(exact, rel=1e-12, abs=1e-12), (expr, text)


# --------------------------------------------------------------------------------------
# Newton–Euler.


def test_resal_axes_follow_the_documented_convention() -> None:
    for s in samples(5, seed=4):
        al, be = s.q
        y1 = resal(al, be)[1].real
        expected = [-math.sin(al) * math.cos(be), math.cos(al) * math.cos(be), math.sin(be)]
        np.testing.assert_allclose(y1, expected, atol=1e-15)


@pytest.mark.parametrize(("params", "scale"), [(UNIT, 1.0), (PAPER, 1e-2)])
def test_newton_euler_moments_about_the_gimbal_axes(params: Params, scale: float) -> None:
    """(dL/dt − M)·z0 = 0 and (dL/dt − M)·x1 = 0 with dL/dt = (dL/dt)_geo + ω0 × L.

    This checks the whole Lagrange/Routhian derivation, including the terms in the rate
    of change of ω0 (random ω0, ω̇0 and a at each sample)."""

    def mom(al: complex, be: complex, ad: complex, bd: complex, w0: Array) -> Array:
        return angular_momentum(al, be, ad, bd, w0, params)

    for s in samples(100, seed=5, rate_scale=scale):
        qdd = s.qdd(params)
        L = mom(*s.q, *s.qd, s.w0.astype(complex)).real
        dL = along_motion(mom, s, qdd) + np.cross(s.w0, L)
        r = dL - moment(*s.q, s.a0, params)
        x1 = resal(*s.q)[0].real
        # Size of the terms: the gyroscopic moment H|Ω|, Je|q''| and the pendulum moment.
        size = (
            params.H * (np.abs(s.qd).sum() + np.abs(s.w0).sum())
            + params.je * (np.abs(qdd).sum() + np.abs(s.dw0).sum())
            + params.ml * (params.g + np.abs(s.a0).sum())
        )
        # Only rounding remains (complex step is exact): 1e-13 of the size of the terms.
        assert abs(r[2]) < 1e-13 * size, (r[2], size)
        assert abs(r @ x1) < 1e-13 * size, (r @ x1, size)


def test_newton_euler_check_detects_a_wrong_acceleration() -> None:
    """The check above is sharp: an error δ in β̈ (α̈) leaves exactly Je·δ
    (Je cos²β·δ) in the x1 (z0) moment, however small δ is against β̈."""
    s = samples(1, seed=6)[0]
    delta = 1e-9 * np.abs(s.qdd(UNIT))

    def mom(al: complex, be: complex, ad: complex, bd: complex, w0: Array) -> Array:
        return angular_momentum(al, be, ad, bd, w0, UNIT)

    L = mom(*s.q, *s.qd, s.w0.astype(complex)).real
    x1 = resal(*s.q)[0].real
    for k, axis in ((1, x1), (0, np.array([0.0, 0.0, 1.0]))):
        qdd = s.qdd(UNIT) + delta * np.eye(2)[k]
        r = along_motion(mom, s, qdd) + np.cross(s.w0, L) - moment(*s.q, s.a0, UNIT)
        mass = UNIT.je if k == 1 else UNIT.je * math.cos(s.q[1]) ** 2
        # The residual of the exact accelerations is ~1e-15; δ-terms are ~1e-9.
        assert r @ axis == pytest.approx(mass * delta[k], rel=1e-4)


# --------------------------------------------------------------------------------------
# Lagrange with the spin angle kept.


def body_rates(q: Array, qd: Array, w0: Array) -> Array:
    """The rotor's absolute angular velocity in rotor-fixed axes (alpha, beta, gamma)."""
    al, be, ga = q
    ad, bd, gd = qd
    axes = resal(al, be)
    om = frame_rate(al, be, ad, bd, w0) + gd * axes[1]
    body = rot_y(ga) @ axes  # rotor-fixed axes: the Resal axes turned by gamma about y1
    return body @ om


def kinetic_energy(q: Array, qd: Array, w0: Array, p: Params) -> complex:
    wx, wy, wz = body_rates(q, qd, w0)
    return 0.5 * (p.je * (wx * wx + wz * wz) + p.j0 * wy * wy)


def momenta(q: Array, qd: Array, w0: Array, p: Params) -> Array:
    """∂T/∂q̇ exactly: ω is linear in q̇, ω = A q̇ + B ω0, so ∂T/∂q̇ = Aᵀ I ω."""
    inertia = np.array([p.je, p.j0, p.je])
    om = body_rates(q, qd, w0)
    columns = [body_rates(q, np.eye(3)[j], np.zeros(3)) for j in range(3)]
    return np.array([col @ (inertia * om) for col in columns])


def test_routhian_reduction_equals_lagrange_with_the_spin_angle() -> None:
    """Full Lagrange equations in (α, β, γ), with γ̇ fixed by J0 ω_y = H and γ̈ by the γ
    equation: the α and β equations hold at the generated accelerations, whatever J0."""
    h = STEP
    for p in (UNIT, PAPER, Params(je=0.7, j0=0.2, H=2.3, ml=0.4, g=9.81)):
        scale = 1.0 if p is not PAPER else 1e-2
        for s in samples(40, seed=7, rate_scale=scale):
            qdd2 = s.qdd(p)
            ga = 0.3
            # Spun-up rotor: J0 ω_y = H gives γ̇ from the frame's own y1 rate.
            frame_y = (frame_rate(*s.q, *s.qd, s.w0) @ resal(*s.q)[1]).real
            gd = p.H / p.j0 - frame_y

            # γ̈ = −d/dt(Ω·y1), so that d/dt(J0 ω_y) = 0 (the γ equation, Q_γ = 0).
            def frame_y_of(al: complex, be: complex, ad: complex, bd: complex, w0: Array) -> Array:
                return np.asarray(frame_rate(al, be, ad, bd, w0) @ resal(al, be)[1])

            gdd = -float(along_motion(frame_y_of, s, qdd2))
            q = np.array([*s.q, ga], dtype=complex)
            qd = np.array([*s.qd, gd], dtype=complex)
            qdd = np.array([*qdd2, gdd])
            # d/dt ∂T/∂q̇ along the motion.
            pdot = momenta(q + 1j * h * qd, qd + 1j * h * qdd, s.w0 + 1j * h * s.dw0, p).imag / h
            dT_dq = np.array(
                [kinetic_energy(q + 1j * h * np.eye(3)[j], qd, s.w0, p).imag / h for j in range(3)]
            )
            # Generalised forces by virtual work of m(g − a) at C, AC = −l z1.
            force_per_l = p.ml * (np.array([0.0, 0.0, -p.g]) - s.a0)
            Q = np.array(
                [
                    force_per_l @ (-resal(*(q[:2] + 1j * h * np.eye(3)[j][:2]))[2]).imag / h
                    for j in range(3)
                ]
            )
            r = pdot - dT_dq - Q
            size = (
                p.H * (np.abs(s.qd).sum() + np.abs(s.w0).sum())
                + p.je * (np.abs(qdd2).sum() + np.abs(s.dw0).sum())
                + p.ml * (p.g + np.abs(s.a0).sum())
            )
            # α and β equations: rounding only.  The rotor-fixed components of ω are
            # projections of a vector dominated by the spin γ̇ (2e3 rad/s for the paper's
            # rotor), so each carries a rounding of eps·|γ̇|, which the momentum ~H
            # multiplies: allow 20 of those besides 1e-12 of the size of the terms.
            spin_rounding = 20 * np.finfo(float).eps * p.H * abs(gd)
            assert np.all(np.abs(r[:2]) < 1e-12 * size + spin_rounding), (r, size)
            # γ equation: zero by construction of γ̈, and ∂T/∂γ = 0 by the axial
            # symmetry, which this checks (T ~ H γ̇ sets the size of its rounding).
            assert abs(dT_dq[2]) < 1e-13 * p.H * abs(gd), dT_dq[2]
            assert abs(r[2]) < 1e-12 * size + spin_rounding, (r[2], size)


# --------------------------------------------------------------------------------------
# Jacobi integral.


def test_jacobi_integral_is_the_derivations(eom: d.EquationsOfMotion) -> None:
    args = (*codegen.STATE, *codegen.BASE[:3], *codegen.BASE[6:], *codegen.PARAMS)
    derived = sp.lambdify(args, eom.jacobi_integral(), modules="math")
    for s in samples(50, seed=8):
        a = (*s.q, *s.qd, *s.w0, *s.a0, UNIT.je, UNIT.H, UNIT.ml, UNIT.g)
        (h_gen,) = gen.jacobi_integral(math, *a)
        # Sums of ~20 terms of size up to ~10: rounding ~1e-14 absolute.
        assert h_gen == pytest.approx(derived(*a), rel=1e-13, abs=1e-13)


def test_jacobi_integral_is_constant_along_the_steady_flow() -> None:
    """dh/dt = ∂h/∂q q̇ + ∂h/∂q̇ q̈ = 0 for constant ω0 and a (complex step, exact)."""
    for p in (UNIT, PAPER):
        for s in samples(50, seed=9):
            steady = Sample(s.q, s.qd, s.w0, np.zeros(3), s.a0)
            qdd = steady.qdd(p)
            h = STEP
            z = (
                steady.q[0] + 1j * h * steady.qd[0],
                steady.q[1] + 1j * h * steady.qd[1],
                steady.qd[0] + 1j * h * qdd[0],
                steady.qd[1] + 1j * h * qdd[1],
            )
            (hz,) = gen.jacobi_integral(np, *z, *steady.w0, *steady.a0, p.je, p.H, p.ml, p.g)
            rate = hz.imag / h
            # Each term of dh/dt is a rate of work of the size of |Q||q̇| or H|ω0||q̇|.
            size = (
                p.H * (np.abs(s.w0).sum() + np.abs(s.qd).sum())
                + p.je * np.abs(qdd).sum()
                + p.ml * (p.g + np.abs(s.a0).sum())
            ) * (np.abs(s.qd).sum() + np.abs(s.w0).sum())
            assert abs(rate) < 1e-13 * size, (rate, size)
