"""The forms the generated equations are written in, each checked against the derivation.

:mod:`gyrocompass.equations.codegen` prints them: the accelerations as Euler's equations
of the Resal trihedron (:func:`resal_form`, a third of the expanded form's cost in a
Taylor step), the liquid ballistic's forces and the mass matrix's diagonal, and the
voyage kinematics in :math:`v/R` with the products of parameters named
(:func:`voyage_kinematics_form`).  Each form is proven identical to the derived
expression before anything is written (:func:`check_identity`,
:func:`check_kinematics`).
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from gyrocompass.equations import derivation as d

STATE = (d.alpha, d.beta, d.alpha_dot, d.beta_dot)

BASE = (d.w0x, d.w0y, d.w0z, d.dw0x, d.dw0y, d.dw0z, d.a0x, d.a0y, d.a0z)

PARAMS = (d.Je, d.H, d.ml, d.g)

KIN_STATE = (d.phi, d.speed, d.course)

KIN_RATES = (d.phi_dot, d.speed_dot, d.course_dot)

EARTH = (d.earth_rate, d.earth_radius)

# The instrument's options; dry friction enters through k_f = 1/q_f, so that the
# integrator multiplies by a parameter instead of dividing.
friction_gain = sp.Symbol("k_f", positive=True)

DAMPING = (d.c_tilt, d.c_outer, d.c_inner, d.f_outer, d.f_inner, friction_gain)

PARTS = (d.J_x, d.J_y, d.J_z, d.J_o)

BALLISTIC = (d.ml_b, d.ml_be, d.lag_gain)

TRIG_NAMES = {
    sp.sin(d.alpha): sp.Symbol("sin_alpha"),
    sp.cos(d.alpha): sp.Symbol("cos_alpha"),
    sp.sin(d.beta): sp.Symbol("sin_beta"),
    sp.cos(d.beta): sp.Symbol("cos_beta"),
}

follow, coriolis = sp.symbols("follow coriolis", real=True)


def resal_form(
    damped: bool = False,
) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    r"""The accelerations as Euler's equations of the Resal trihedron.

    With the trihedron's angular velocity in its own axes,

    .. math::

        \Omega_x = \dot\beta + u,\quad
        \Omega_y = w\sin\beta - s\cos\beta,\quad
        \Omega_z = s\sin\beta + w\cos\beta,

    :math:`u = \omega_{0x}\cos\alpha + \omega_{0y}\sin\alpha`,
    :math:`s = \omega_{0x}\sin\alpha - \omega_{0y}\cos\alpha`,
    :math:`w = \omega_{0z} + \dot\alpha`, and the rotor's moment
    :math:`\mathbf L = J_e\Omega_x\mathbf x_1 + H\mathbf y_1 + J_e\Omega_z\mathbf z_1`,
    the x1 and z1 components of :math:`\dot{\mathbf L} = \mathbf M` read

    .. math::

        J_e\dot\Omega_x = \Omega_z(H - J_e\Omega_y) + Q_\beta,\qquad
        J_e\dot\Omega_z = -\Omega_x(H - J_e\Omega_y) + Q_\alpha/\cos\beta,

    and :math:`\ddot\alpha, \ddot\beta` follow from differentiating the definitions of
    :math:`\Omega_x, \Omega_z`:

    .. math::

        \ddot\beta = \dot\Omega_x + s\dot\alpha - \dot u_0,\qquad
        \ddot\alpha = \frac{\Omega_y(2\dot\beta + u) - H\Omega_x/J_e
            + \sin\beta\,(Q_\alpha/(J_e\sin\beta\cos\beta) - \dot s_0 - u\dot\alpha)}
            {\cos\beta} - \dot\omega_{0z},

    :math:`\dot u_0, \dot s_0` being the parts of :math:`\dot u, \dot s` due to
    :math:`\dot{\boldsymbol\omega}_0`.  :math:`\Omega_z + i\Omega_y =
    (w - is)(\cos\beta + i\sin\beta)` is formed with three products instead of four.

    This is the same pair of equations as
    :meth:`~gyrocompass.equations.derivation.EquationsOfMotion.accelerations`
    (:func:`check_identity` proves it when the module is generated), written with
    11 products and quotients of Taylor series (and the sines and cosines of α and β)
    instead of 24: that is what a Taylor step costs.  Parameters multiply or divide a
    series on their own (``H*omega_x/je``), never as a product of parameters, which
    heyoka would treat as one more series.

    With ``damped``, the non-potential forces of
    :func:`~gyrocompass.equations.derivation.damping_forces` are added:
    :math:`Q_\beta^{nc}` to the torque about :math:`x_1` and
    :math:`Q_\alpha^{nc}/\cos\beta` to the one about :math:`z_1`.

    Returns the assignments ``(symbol, expression)`` in order and the two outputs.
    """
    sa, ca, sb, cb = TRIG_NAMES.values()
    names = "u s w du ds omega_x k1 k2 k3 omega_y omega_z torque_x torque_z"
    u, s, w, du, ds, ox, k1, k2, k3, oy, oz, qx, qz = sp.symbols(names)
    assignments = [
        (u, d.w0x * ca + d.w0y * sa),
        (s, d.w0x * sa - d.w0y * ca),
        (w, d.w0z + d.alpha_dot),
        # Rates of u and s due to the rate of change of w0 (the rest is -s*alpha_dot, u*alpha_dot).
        (du, d.dw0x * ca + d.dw0y * sa),
        (ds, d.dw0x * sa - d.dw0y * ca),
        (ox, d.beta_dot + u),
        (k1, cb * (w - s)),
        (k2, w * (sb - cb)),
        (k3, s * (cb + sb)),
        (oy, k1 + k2),
        (oz, k1 + k3),
        # Q_beta (eq. 5) and Q_alpha / sin(beta); a0z and g apart, since a sum of
        # two parameters would be one more Taylor series to multiply.
        (qx, d.ml * ((d.a0x * sa - d.a0y * ca) * cb - d.a0z * sb - d.g * sb)),
        (qz, d.ml * (d.a0x * ca + d.a0y * sa)),
    ]
    if not damped:
        beta_ddot = (d.H * oz + qx) / d.Je - oz * oy + s * d.alpha_dot - du
        alpha_ddot = (
            oy * (2 * d.beta_dot + u)
            - d.H * ox / d.Je
            + sb * (qz / (d.Je * cb) - ds - u * d.alpha_dot)
        ) / cb - d.dw0z
        return assignments, [alpha_ddot, beta_ddot]
    qa, qb = sp.symbols("torque_alpha torque_beta")
    c_tilt, c_outer, c_inner, f_outer, f_inner, k_f = DAMPING
    assignments += [
        (
            qa,
            -(c_tilt * sb + c_outer * d.alpha_dot + f_outer * sp.tanh(k_f * d.alpha_dot)),
        ),
        (qb, qx - (c_inner * d.beta_dot + f_inner * sp.tanh(k_f * d.beta_dot))),
    ]
    beta_ddot = (d.H * oz + qb) / d.Je - oz * oy + s * d.alpha_dot - du
    alpha_ddot = (
        oy * (2 * d.beta_dot + u)
        - d.H * ox / d.Je
        + (sb * qz + qa) / (d.Je * cb)
        - sb * (ds + u * d.alpha_dot)
    ) / cb - d.dw0z
    return assignments, [alpha_ddot, beta_ddot]


def check_identity(
    assignments: Sequence[tuple[sp.Symbol, sp.Expr]],
    outputs: Sequence[sp.Expr],
    reference: Sequence[sp.Expr],
) -> None:
    r"""Raise unless ``outputs`` (after the ``assignments``) equal ``reference`` exactly.

    Both sides become rational functions of the sines and cosines of alpha and beta;
    the numerator of their difference must vanish modulo
    :math:`\sin^2 + \cos^2 = 1` (a Groebner basis, so the remainder is zero exactly
    when the difference is).
    """
    sa, ca, sb, cb = TRIG_NAMES.values()
    identities = [sa**2 + ca**2 - 1, sb**2 + cb**2 - 1]
    # Dry friction's tanh terms as plain symbols, with k_f = 1/q_f.
    tanh_a, tanh_b = sp.symbols("tanh_a tanh_b")
    friction = {
        sp.tanh(d.alpha_dot / d.friction_rate): tanh_a,
        sp.tanh(d.beta_dot / d.friction_rate): tanh_b,
    }
    for k, (out, ref) in enumerate(zip(outputs, reference, strict=True)):
        for sym, expr in reversed(assignments):
            out = out.subs(sym, expr)
        out = out.subs(friction_gain, 1 / d.friction_rate).subs(friction)
        ref = sp.sympify(ref).subs(friction)
        ref = sp.expand_trig(ref).subs(TRIG_NAMES)
        numerator = sp.expand(sp.fraction(sp.together(out - ref))[0])
        remainder = sp.reduced(numerator, identities, sa, sb, ca, cb)[1]
        if sp.expand(remainder) != 0:
            raise ArithmeticError(f"codegen: output {k} differs from the derivation")


def ballistic_form() -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    r"""The liquid ballistic's torques and the imbalance's rate, from the components of
    the apparent gravity :math:`\mathbf G = g\mathbf e_z + \mathbf a` on the Resal
    axes:

    .. math::

        G_x = a_x\cos\alpha + a_y\sin\alpha,\quad
        G_y = (a_z + g)\sin\beta - h\cos\beta,\quad
        G_z = (a_z + g)\cos\beta + h\sin\beta,

    :math:`h = a_x\sin\alpha - a_y\cos\alpha`;
    :math:`Q_\beta^b = m l_b(xG_z + \tfrac12x^2G_y)`,
    :math:`Q_\alpha^b = -m l_b G_x(x\cos\beta + \tfrac12x^2\sin\beta)
    - \varepsilon Q_\beta^b` and :math:`\dot x = (G_y - xG_z)/(g\tau)`
    (:func:`~gyrocompass.equations.derivation.ballistic_forces`,
    :func:`~gyrocompass.equations.derivation.liquid_rate`; :func:`check_identity`
    proves the two the same).

    Returns the assignments ``(symbol, expression)`` in order and the three outputs
    :math:`(Q_\alpha^b, Q_\beta^b, \dot x)`.
    """
    sa, ca, sb, cb = TRIG_NAMES.values()
    x = d.liquid
    names = "g_x h g_y g_z half lever_alpha lever_beta"
    gx, h, gy, gz, half, lever_a, lever_b = sp.symbols(names)
    assignments = [
        (gx, d.a0x * ca + d.a0y * sa),
        (h, d.a0x * sa - d.a0y * ca),
        (gy, d.a0z * sb + d.g * sb - h * cb),
        (gz, d.a0z * cb + d.g * cb + h * sb),
        (half, x * x / 2),
        (lever_a, gx * (x * cb + half * sb)),
        (lever_b, x * gz + half * gy),
    ]
    q_alpha = -(d.ml_b * lever_a + d.ml_be * lever_b)
    return assignments, [q_alpha, d.ml_b * lever_b, d.lag_gain * (gy - x * gz)]


def mass_diagonal(inst: d.EquationsOfMotion) -> list[sp.Expr]:
    r"""The diagonal of the instrument's mass matrix, after checking that it is
    diagonal (so that a generalised force adds :math:`Q_i/M_{ii}` to
    :math:`\ddot q_i`)."""
    mass = inst.mass_matrix
    if sp.simplify(mass[0, 1]) != 0 or sp.simplify(mass[1, 0]) != 0:
        raise ArithmeticError("codegen: the instrument's mass matrix is not diagonal")
    return [mass[0, 0], mass[1, 1]]


KIN_TRIG = {
    sp.sin(d.phi): sp.Symbol("sin_phi"),
    sp.cos(d.phi): sp.Symbol("cos_phi"),
    sp.sin(d.course): sp.Symbol("sin_K"),
    sp.cos(d.course): sp.Symbol("cos_K"),
}

# The voyage system's state v/R and its parameter-only products, which the voyage
# parameter vector carries precomputed (a product of parameters would otherwise be one
# more Taylor series in heyoka).
speed_over_radius = sp.Symbol("r", real=True)

DERIVED = {
    sp.Symbol("follow_Omega"): follow * d.earth_rate,
    sp.Symbol("v_dot_R"): d.speed_dot / d.earth_radius,
    sp.Symbol("R_K_dot"): d.earth_radius * d.course_dot,
    sp.Symbol("coriolis_R"): coriolis * d.earth_radius,
    sp.Symbol("coriolis_2_Omega_R"): 2 * coriolis * d.earth_rate * d.earth_radius,
}

VOYAGE_ARGS = (
    d.phi,
    speed_over_radius,
    d.course,
    d.earth_rate,
    d.speed_dot,
    d.course_dot,
    follow,
    *DERIVED,
)


def voyage_kinematics_form() -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    r"""Base rates, their derivatives, the base acceleration and :math:`\dot\varphi`
    for the voyage system, in terms of :math:`r = v/R`.

    With :math:`a = r\sin K`, :math:`b = r\cos K`, :math:`q = a/\cos\varphi`,

    .. math::

        \boldsymbol\omega_0 = (-b,\ \Omega\cos\varphi + a,\ \Omega\sin\varphi + q\sin\varphi),
        \qquad \dot\varphi = f b,

    (:math:`f` the follow-latitude flag) and the rates and accelerations follow with
    13 products and quotients of Taylor series besides the sines and cosines of
    :math:`\varphi` and :math:`K`, and no tangent: the voyage system with one harmonic
    then takes 47 such operations per step instead of 59 with the functions of
    v above (``benchmarks/full_model.py``, section 5).  Every parameter multiplies a
    series on its own; products of parameters are in :data:`DERIVED`.
    The acceleration is the track's plus the coriolis flag times the Coriolis and
    transport term; the constant and harmonic parts are added by the caller.

    Returns the assignments ``(symbol, expression)`` in order and the ten outputs
    :math:`(\boldsymbol\omega_0, \dot{\boldsymbol\omega}_0, \mathbf a, \dot\varphi)`.
    """
    s_phi, c_phi, s_k, c_k = KIN_TRIG.values()
    f_omega, vd_r, r_kd, c_r, c_2omega_r = DERIVED
    r = speed_over_radius
    names = "a b q tq g omega_sin w0z e"
    a, b, q, tq, g, osp, w0z, e = sp.symbols(names)
    assignments = [
        (a, s_k * r),
        (b, c_k * r),
        (q, a / c_phi),
        (tq, s_phi * q),  # tan(phi) v sin(K) / R
        (g, vd_r * s_k + d.course_dot * b),
        (osp, d.earth_rate * s_phi),
        (w0z, osp + tq),
        (e, w0z + osp),  # (w0 + Omega)_z, the factor of the horizontal Coriolis terms
    ]
    w0 = [-b, d.earth_rate * c_phi + a, w0z]
    dw0 = [
        d.course_dot * a - vd_r * c_k,
        g - f_omega * (b * s_phi),
        f_omega * (b * c_phi) + (s_phi * g + follow * (b * q)) / c_phi,
    ]
    acc = [
        r_kd * b + d.speed_dot * s_k - c_r * (b * e),
        d.speed_dot * c_k - r_kd * a + c_r * (a * e),
        -(c_2omega_r * (c_phi * a) + c_r * (r * r)),
    ]
    return assignments, [*w0, *dw0, *acc, follow * b]


def check_kinematics(
    assignments: Sequence[tuple[sp.Symbol, sp.Expr]], outputs: Sequence[sp.Expr]
) -> None:
    r"""Raise unless :func:`voyage_kinematics_form` is identically the derivation's
    base kinematics with :math:`v = rR`, :math:`\dot\varphi = f v\cos K/R` and the
    acceleration track + coriolis flag x (Coriolis and transport)."""
    kin = d.derive_base_kinematics()
    v = speed_over_radius * d.earth_radius
    phi_dot = follow * v * sp.cos(d.course) / d.earth_radius
    track, cor = kin.track_acceleration, kin.coriolis_acceleration
    reference = [
        *kin.rates,
        *kin.rate_derivatives,
        *(track[i] + coriolis * cor[i] for i in range(3)),
        phi_dot,
    ]
    s_phi, c_phi, s_k, c_k = KIN_TRIG.values()
    identities = [s_phi**2 + c_phi**2 - 1, s_k**2 + c_k**2 - 1]
    for k, (out, ref) in enumerate(zip(outputs, reference, strict=True)):
        for sym, expr in reversed(assignments):
            out = out.subs(sym, expr)
        out = out.subs(DERIVED)
        ref = sp.sympify(ref).subs({d.phi_dot: phi_dot}).subs(d.speed, v)
        ref = ref.rewrite(sp.sin, sp.cos).subs(sp.tan(d.phi), sp.sin(d.phi) / sp.cos(d.phi))
        ref = sp.expand_trig(ref.subs(sp.tan(d.phi), sp.sin(d.phi) / sp.cos(d.phi)))
        ref = ref.subs(KIN_TRIG)
        numerator = sp.expand(sp.fraction(sp.together(out - ref))[0])
        remainder = sp.reduced(numerator, identities, s_phi, s_k, c_phi, c_k)[1]
        if sp.expand(remainder) != 0:
            raise ArithmeticError(f"codegen: voyage kinematics output {k} differs")
