"""The previous generated form of the accelerations, kept as the benchmark's baseline.

This is ``accelerations`` as :mod:`gyrocompass.equations.codegen` wrote it before the
Euler form of the Resal trihedron (expanded polynomial in u, s, w and the sines and
cosines, with common subexpressions shared).  The same equations, arranged
differently: ``benchmarks/full_model.py`` checks that both give the same trajectory
and times them side by side.
"""

# ruff: noqa
# fmt: off


def accelerations(m, alpha, beta, alpha_dot, beta_dot, w0x, w0y, w0z, dw0x, dw0y, dw0z, a0x, a0y, a0z, je, H, ml, g):  # noqa: PLR0913
    """(alpha_ddot, beta_ddot) = M^-1 F; arguments: state (alpha, beta, alpha_dot, beta_dot), base rates w0, their derivatives dw0, base acceleration a0 (geographic E, N, Up), then Je, H, ml, g."""
    sin_alpha = m.sin(alpha)
    cos_alpha = m.cos(alpha)
    sin_beta = m.sin(beta)
    cos_beta = m.cos(beta)
    u = cos_alpha*w0x + sin_alpha*w0y
    s = -cos_alpha*w0y + sin_alpha*w0x
    w = alpha_dot + w0z
    x0 = 1.0/cos_beta
    x1 = 1.0/je
    x2 = ml*sin_beta
    x3 = x0*x2
    x4 = cos_beta*ml
    return (-2*beta_dot*s + 2*beta_dot*sin_beta*w*x0 + cos_alpha*dw0y*sin_beta*x0 - dw0x*sin_alpha*sin_beta*x0 - dw0z - s*u + sin_beta*u*w0z*x0 - x0*x1*(H*beta_dot + H*u - a0x*cos_alpha*x3 - a0y*sin_alpha*x3), -cos_alpha*dw0x + 2*cos_beta*cos_beta*s*w + cos_beta*s*s*sin_beta - cos_beta*sin_beta*w*w - dw0y*sin_alpha - s*w0z + x1*(H*cos_beta*w + H*s*sin_beta + a0x*sin_alpha*x4 - a0y*cos_alpha*x4 - a0z*x2 - g*x2),)


def voyage_rhs(m, t, y, p, layout):
    """The 7-state voyage right-hand side as :mod:`gyrocompass.equations.system` wrote it
    before ``voyage_kinematics``: the generated base rates, rate derivatives, track and
    Coriolis accelerations in the speed v = (v/R) R, flags and products of parameters
    taken as they come (each one more Taylor series in heyoka).  Reads the leading
    entries of the current parameter vector only."""
    from gyrocompass.equations import _generated as gen
    from gyrocompass.equations import system

    P = system._P
    al, be, ald, bed, phi, v_over_r, K = y
    Omega, R = p[P["earth_rate"]], p[P["earth_radius"]]
    v = v_over_r * R
    v_dot, K_dot = p[P["speed_rate"]], p[P["course_rate"]]
    phi_dot = p[P["follow_latitude"]] * v * m.cos(K) / R
    w = gen.base_rates(m, phi, v, K, Omega, R)
    dw = gen.base_rate_derivatives(m, phi, v, K, phi_dot, v_dot, K_dot, Omega, R)
    a = system.base_acceleration(m, t, phi, v, K, phi_dot, p, layout)
    acc = gen.accelerations(m, al, be, ald, bed, *w, *dw, *a, p[P["Je"]], p[P["H"]], p[P["ml"]], p[P["g"]])
    return [ald, bed, acc[0], acc[1], phi_dot, v_dot / R, K_dot]
