"""The equations with the instrument's options (damping, friction, neglected inertias)
against an energy balance, the classical nutation of unequal inertias, and each other.

* Energy: with constant base rates and acceleration, the Jacobi integral of the
  extended Routhian changes at the power of the non-potential torques,
  :math:`\\dot h = Q^{nc}\\cdot\\dot q` (zero for the paper's model).  The rate of
  :math:`h` along the generated accelerations is taken by the complex step, exact to
  rounding.
* The damped Resal form and the expanded form agree when no inertia is added.
* Added transverse inertias turn the nutation into :math:`H/\\sqrt{A_x A_z}`.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import sympy as sp

from gyrocompass.analysis import modes
from gyrocompass.equations import _generated as gen
from gyrocompass.equations import codegen
from gyrocompass.equations import derivation as d
from gyrocompass.model import BaseMotion, Damping, NeglectedParts
from gyrocompass.paper.example import paper_scenario

STEP = 1e-30
# O(1) values so that every term counts: Je, H, ml, g; w0; a0; damping; parts.
PARAMS = (0.7, 2.3, 0.4, 9.81)
W0 = (0.3, -0.5, 0.8)
A0 = (0.2, -0.1, 0.4)
DAMPING = (0.6, 0.25, 0.35, 0.15, 0.05, 3.0)  # c_tilt, c_outer, c_inner, f_o, f_i, k_f
PARTS = (0.3, 0.45, 0.2, 0.55)  # J_x, J_y, J_z, J_o


@pytest.fixture(scope="module")
def jacobi() -> sp.Expr:
    return d.derive_instrument().jacobi_integral()


def _h(jacobi: sp.Expr):  # type: ignore[no-untyped-def]
    args = [d.alpha, d.beta, d.alpha_dot, d.beta_dot, d.w0x, d.w0y, d.w0z, d.a0x, d.a0y, d.a0z]
    args += [d.Je, d.H, d.ml, d.g, d.J_x, d.J_y, d.J_z, d.J_o]
    return sp.lambdify(args, jacobi, modules="numpy")


@pytest.mark.parametrize("seed", range(5))
def test_jacobi_integral_changes_at_the_power_of_the_damping(jacobi: sp.Expr, seed: int) -> None:
    h = _h(jacobi)
    rng = np.random.default_rng(seed)
    y = np.array([rng.uniform(-3, 3), rng.uniform(-1.2, 1.2), *rng.normal(size=2)])
    acc = gen.instrument_accelerations(math, *y, *W0, 0.0, 0.0, 0.0, *A0, *PARAMS, *DAMPING, *PARTS)
    velocity = np.array([y[2], y[3], acc[0], acc[1]])
    z = y + 1j * STEP * velocity
    h_dot = np.imag(h(*z, *W0, *A0, *PARAMS, *PARTS)) / STEP
    c_tilt, c_outer, c_inner, f_outer, f_inner, k_f = DAMPING
    q_alpha = -c_tilt * math.sin(y[1]) - c_outer * y[2] - f_outer * math.tanh(k_f * y[2])
    q_beta = -c_inner * y[3] - f_inner * math.tanh(k_f * y[3])
    power = q_alpha * y[2] + q_beta * y[3]
    scale = abs(float(np.real(h(*y, *W0, *A0, *PARAMS, *PARTS)))) + abs(power) + 1.0
    assert h_dot == pytest.approx(power, abs=1e-12 * scale)


def test_jacobi_integral_reduces_to_the_papers() -> None:
    # With no parts the extended Jacobi integral is the paper model's.
    zero = dict.fromkeys(codegen.PARTS, 0)
    extended = d.derive_instrument().jacobi_integral().subs(zero)
    assert sp.expand(extended - d.derive().jacobi_integral()) == 0


@pytest.mark.parametrize("seed", range(3))
def test_damped_form_is_the_expanded_form_without_parts(seed: int) -> None:
    rng = np.random.default_rng(10 + seed)
    y = [rng.uniform(-3, 3), rng.uniform(-1.2, 1.2), *rng.normal(size=2)]
    base = (*W0, *rng.normal(size=3), *A0)
    damped = gen.damped_accelerations(math, *y, *base, *PARAMS, *DAMPING)
    full = gen.instrument_accelerations(math, *y, *base, *PARAMS, *DAMPING, 0.0, 0.0, 0.0, 0.0)
    plain = gen.accelerations(math, *y, *base, *PARAMS)
    zero = gen.damped_accelerations(math, *y, *base, *PARAMS, *([0.0] * 5), 1.0)
    assert damped == pytest.approx(full, rel=1e-12, abs=1e-12)
    assert zero == pytest.approx(plain, rel=1e-13, abs=1e-13)


def test_added_transverse_inertias_set_the_nutation() -> None:
    # A gyroscope with transverse moments A_x, A_z nutates at H/sqrt(A_x A_z); here
    # A_x = Je + Je, A_z = Je + 2 Je.  The pendulum and the Earth rate shift it by
    # ~mlg Je/H^2 ~ 1e-5 relative.
    sc = paper_scenario()
    je = sc.instrument.equatorial_inertia
    parts = NeglectedParts(inner_gimbal=(je, 0.0, 2 * je))
    mo = modes(replace(sc, instrument=replace(sc.instrument, parts=parts)))
    h = sc.instrument.angular_momentum
    assert mo.nutation_angular_frequency == pytest.approx(h / (je * math.sqrt(6.0)), rel=1e-4)


def test_pendulum_inertia_is_m_l_squared_about_x1() -> None:
    # The pendulum's own inertia adds m l^2 to the beta equation's mass Je: the nutation
    # H/sqrt((Je + m l^2) Je) with J_y not entering at beta* ~ 0.  A large offset makes
    # m l^2 count (l = 5 cm: m l^2 = 1.15e-3 kg m^2, ten times Je); on a base at rest,
    # where the pendulum keeps the axis level (beta* ~ 1e-6 rad).
    sc = replace(paper_scenario(), base=BaseMotion(latitude=math.radians(60.0)))
    inst = replace(sc.instrument, offset=0.05, parts=NeglectedParts(pendulum_inertia=True))
    mo = modes(replace(sc, instrument=inst))
    je, h = inst.equatorial_inertia, inst.angular_momentum
    ml2 = inst.mass * inst.offset**2
    assert mo.nutation_angular_frequency == pytest.approx(h / math.sqrt((je + ml2) * je), rel=1e-3)


def test_damping_damps_the_nutation_of_a_free_gyroscope() -> None:
    # Viscous damping at the gimbals: the nutation decays at about (c_a/A_z + c_b/A_x)/2.
    sc = paper_scenario()
    c = 1e-4
    inst = replace(sc.instrument, damping=Damping(outer_viscous=c, inner_viscous=c))
    mo = modes(replace(sc, instrument=inst))
    je = inst.equatorial_inertia
    assert -mo.nutation_growth == pytest.approx(c / je, rel=1e-3)
