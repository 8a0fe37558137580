"""Equations of motion generated from :mod:`gyrocompass.equations.derivation`.

Do not edit: run ``python -m gyrocompass.equations.codegen``.  Each function takes
a math namespace ``m`` (numpy, math, or heyoka) first.
"""

# ruff: noqa
# fmt: off


def accelerations(m, alpha, beta, alpha_dot, beta_dot, w0x, w0y, w0z, dw0x, dw0y, dw0z, a0x, a0y, a0z, je, H, ml, g):  # noqa: PLR0913
    """(alpha_ddot, beta_ddot) = M^-1 F; arguments: state (alpha, beta, alpha_dot, beta_dot), base rates w0, their derivatives dw0, base acceleration a0 (geographic E, N, Up), then Je, H, ml, g.  Written as Euler's equations of the Resal trihedron (omega_x, omega_y, omega_z: its angular velocity in its own axes)."""
    sin_alpha = m.sin(alpha)
    cos_alpha = m.cos(alpha)
    sin_beta = m.sin(beta)
    cos_beta = m.cos(beta)
    u = cos_alpha*w0x + sin_alpha*w0y
    s = sin_alpha*w0x - cos_alpha*w0y
    w = alpha_dot + w0z
    du = cos_alpha*dw0x + dw0y*sin_alpha
    ds = dw0x*sin_alpha - cos_alpha*dw0y
    omega_x = beta_dot + u
    k1 = cos_beta*(w - s)
    k2 = w*(sin_beta - cos_beta)
    k3 = s*(cos_beta + sin_beta)
    omega_y = k1 + k2
    omega_z = k1 + k3
    torque_x = ml*(cos_beta*(a0x*sin_alpha - a0y*cos_alpha) - (a0z*sin_beta + g*sin_beta))
    torque_z = ml*(a0x*cos_alpha + a0y*sin_alpha)
    return ((omega_y*(2*beta_dot + u) + sin_beta*(torque_z/(cos_beta*je) - (alpha_dot*u + ds)) - H*omega_x/je)/cos_beta - dw0z, alpha_dot*s + (H*omega_z + torque_x)/je - (du + omega_y*omega_z),)


def residuals(m, alpha, beta, alpha_dot, beta_dot, alpha_ddot, beta_ddot, w0x, w0y, w0z, dw0x, dw0y, dw0z, a0x, a0y, a0z, je, H, ml, g):  # noqa: PLR0913
    """M q_ddot - F for the alpha and beta equations (zero on a solution)."""
    sin_alpha = m.sin(alpha)
    cos_alpha = m.cos(alpha)
    sin_beta = m.sin(beta)
    cos_beta = m.cos(beta)
    x0 = cos_alpha*je
    x1 = w0y*x0
    x2 = ml*sin_beta
    x3 = cos_beta*sin_beta
    x4 = x0*x3
    x5 = cos_beta*cos_beta
    x6 = w0y*w0y
    x7 = sin_alpha*x0
    x8 = w0x*w0y
    x9 = cos_alpha*cos_alpha
    x10 = je*x9
    x11 = je*x3
    x12 = 2*beta_dot*x11
    x13 = je*sin_alpha
    x14 = w0x*w0x
    x15 = sin_alpha*sin_alpha
    x16 = cos_alpha*w0y
    x17 = je*x5
    x18 = sin_beta*sin_beta
    x19 = w0x*x13
    x20 = je*x15
    x21 = H*cos_beta
    x22 = H*sin_beta
    x23 = alpha_dot*x1
    x24 = cos_beta*ml
    x25 = sin_alpha*w0x
    x26 = alpha_dot*x19
    x27 = x16*x17
    x28 = w0z*x18
    x29 = x17*x25
    return (H*beta_dot*cos_beta + H*cos_alpha*cos_beta*w0x + H*cos_beta*sin_alpha*w0y + alpha_ddot*je*x5 + beta_dot*cos_alpha*je*w0y*x18 + beta_dot*je*sin_alpha*w0x*x5 + beta_dot*je*sin_alpha*w0x + cos_alpha*je*sin_alpha*x14 + cos_alpha*je*sin_alpha*x18*x6 + cos_beta*dw0x*je*sin_alpha*sin_beta + dw0z*je*x5 + je*w0x*w0y*x15 + je*w0x*w0y*x18*x9 - (a0x*cos_alpha*x2 + a0y*sin_alpha*x2 + alpha_dot*x12 + beta_dot*x1 + beta_dot*x16*x17 + beta_dot*x18*x19 + dw0y*x4 + w0x*w0z*x4 + w0y*w0z*x13*x3 + w0z*x12 + x10*x8 + x14*x18*x7 + x18*x20*x8 + x6*x7), a0y*cos_alpha*x24 + a0z*x2 + (alpha_dot*alpha_dot)*x11 + 2*alpha_dot*w0z*x11 + alpha_dot*x27 + beta_ddot*je + dw0x*x0 + dw0y*x13 + g*x2 + (w0z*w0z)*x11 + w0z*x27 + x16*x22 + x18*x26 + x19*x28 + x23 + 2*x3*x7*x8 - (a0x*sin_alpha*x24 + alpha_dot*x21 + alpha_dot*x29 + w0z*x21 + w0z*x29 + x1*x28 + x10*x3*x6 + x14*x20*x3 + x18*x23 + x22*x25 + x26),)


def jacobi_integral(m, alpha, beta, alpha_dot, beta_dot, w0x, w0y, w0z, a0x, a0y, a0z, je, H, ml, g):  # noqa: PLR0913
    """Jacobi integral h (conserved for constant w0 and a0); arguments: state, w0, a0, Je, H, ml, g."""
    sin_alpha = m.sin(alpha)
    cos_alpha = m.cos(alpha)
    sin_beta = m.sin(beta)
    cos_beta = m.cos(beta)
    x0 = sin_beta*w0z
    x1 = cos_beta*ml
    x2 = cos_alpha*w0y
    x3 = sin_alpha*w0x
    x4 = cos_beta*cos_beta
    x5 = w0x*w0x
    x6 = (1/2)*je
    x7 = (cos_alpha*cos_alpha)*x6
    x8 = w0y*w0y
    x9 = (sin_alpha*sin_alpha)*x6
    x10 = sin_beta*sin_beta
    return (H*cos_beta*sin_alpha*w0x + a0y*cos_alpha*ml*sin_beta + (1/2)*(alpha_dot*alpha_dot)*je*x4 + (1/2)*(beta_dot*beta_dot)*je + cos_alpha*cos_beta*je*sin_beta*w0y*w0z + cos_alpha*je*sin_alpha*w0x*w0y*x10 - (H*cos_beta*x2 + H*x0 + a0x*ml*sin_alpha*sin_beta + a0z*x1 + cos_beta*je*x0*x3 + g*x1 + je*x2*x3 + (w0z*w0z)*x4*x6 + x10*x5*x9 + x10*x7*x8 + x5*x7 + x8*x9),)


def base_rates(m, phi, v, K, Omega, R):  # noqa: PLR0913
    """w0 of eq. (1) from latitude phi, speed v, course K, Earth rate Omega, radius R."""
    sin_phi = m.sin(phi)
    cos_phi = m.cos(phi)
    tan_phi = m.tan(phi)
    sin_K = m.sin(K)
    cos_K = m.cos(K)
    x0 = v/R
    x1 = sin_K*x0
    return (-cos_K*x0, Omega*cos_phi + x1, Omega*sin_phi + tan_phi*x1,)


def base_rate_derivatives(m, phi, v, K, phi_dot, v_dot, K_dot, Omega, R):  # noqa: PLR0913
    """d(w0)/dt from phi, v, K and their rates phi_dot, v_dot, K_dot."""
    sin_phi = m.sin(phi)
    cos_phi = m.cos(phi)
    tan_phi = m.tan(phi)
    sin_K = m.sin(K)
    cos_K = m.cos(K)
    x0 = 1.0/R
    x1 = K_dot*v
    x2 = Omega*phi_dot
    x3 = sin_K*x0
    x4 = v_dot*x3
    x5 = cos_K*x0*x1
    return (x0*(sin_K*x1 - cos_K*v_dot), x4 + x5 - sin_phi*x2, cos_phi*x2 + tan_phi*x4 + tan_phi*x5 + phi_dot*v*x3/(cos_phi*cos_phi),)


def track_acceleration(m, phi, v, K, phi_dot, v_dot, K_dot):  # noqa: PLR0913
    """(dv/dt) in geographic axes from a speed change v_dot and a turn K_dot."""
    sin_K = m.sin(K)
    cos_K = m.cos(K)
    x0 = K_dot*v
    return (cos_K*x0 + sin_K*v_dot, cos_K*v_dot - sin_K*x0, 0,)


def coriolis_acceleration(m, phi, v, K, Omega, R):  # noqa: PLR0913
    """(w0 + Omega) x v: Coriolis and transport acceleration of the moving base."""
    sin_phi = m.sin(phi)
    cos_phi = m.cos(phi)
    tan_phi = m.tan(phi)
    sin_K = m.sin(K)
    cos_K = m.cos(K)
    x0 = 2*Omega
    x1 = v/R
    x2 = v*(sin_K*tan_phi*x1 + sin_phi*x0)
    return (-cos_K*x2, sin_K*x2, -v*(cos_phi*sin_K*x0 + x1),)


def voyage_kinematics(m, phi, r, K, Omega, v_dot, K_dot, follow, follow_Omega, v_dot_R, R_K_dot, coriolis_R, coriolis_2_Omega_R):  # noqa: PLR0913
    """(w0, dw0, a0 without its constant and harmonic parts, phi_dot) of the voyage system from phi, r = v/R, K, Omega, v_dot, K_dot, the follow-latitude flag and the parameter products follow*Omega, v_dot/R, R*K_dot, coriolis*R, 2*coriolis*Omega*R."""
    sin_phi = m.sin(phi)
    cos_phi = m.cos(phi)
    sin_K = m.sin(K)
    cos_K = m.cos(K)
    a = r*sin_K
    b = cos_K*r
    q = a/cos_phi
    tq = q*sin_phi
    g = K_dot*b + sin_K*v_dot_R
    omega_sin = Omega*sin_phi
    w0z = omega_sin + tq
    e = omega_sin + w0z
    return (-b, Omega*cos_phi + a, w0z, K_dot*a - cos_K*v_dot_R, g - b*follow_Omega*sin_phi, b*cos_phi*follow_Omega + (b*follow*q + g*sin_phi)/cos_phi, R_K_dot*b + sin_K*v_dot - b*coriolis_R*e, a*coriolis_R*e + cos_K*v_dot - R_K_dot*a, -(a*coriolis_2_Omega_R*cos_phi + coriolis_R*(r*r)), b*follow,)
