"""The differences between the printed equations (6), (9)-(11) and the derived ones,
generated from :func:`gyrocompass.equations.paper.compare_with_paper`.

Do not edit: run ``python -m gyrocompass.paper.codegen``.  One row per term: the
equation, the term, its printed and derived coefficients, the kind of difference,
derived - printed at the example (N m) and that over the equation's largest term.
"""

# ruff: noqa
# fmt: off

EQUATION_DIFFERENCES = (
    ('(6) alpha', 'J_e*(b^2 - k^2)*sin(2 alpha)*cos(beta)^2', 0.5, -0.5, 'sign', 3.493494254208212e-14, 8.068153804687938e-12),
    ('(6) beta', 'J_e*c*(a + alpha_dot)*cos(2 beta)', 0.0, 1.0, 'dropped', 4.630228480340175e-11, 1.0691635609299855e-08),
    ('(9)-(10) alpha', 'J_e*(alpha_dot + a)*beta_dot*sin(2 beta)', 1.0, -1.0, 'sign', 2.3886137656477054e-09, 5.516454826861703e-07),
    ('(9)-(10) alpha', 'J_e*(b^2 - k^2)*sin(2 alpha)*cos(beta)^2', 0.5, -0.5, 'sign', 3.493494254208212e-14, 8.068153804687938e-12),
    ('(9),(11) beta', 'J_e*c*(a + alpha_dot)*cos(2 beta)', 0.0, 1.0, 'dropped', 4.630228480340175e-11, 1.0691635609299855e-08),
    ('(9),(11) beta', 'H*(a*cos(beta) - c*sin(beta))', 1.0, -1.0, 'sign', 5.812754798726643e-05, 1.26364234754927),
)

# (24) - (16) simplifies to zero: the second approximation's operator.
EQUATION_24_IS_16 = True

# The derived (22)-(23) term by term: (equation, side, monomial exponents).
SECOND_ORDER_TERMS = (
    ('(22)', 'right side', (0, 0, 1, 1, 0, 0)),
    ('(22)', 'right side', (0, 1, 0, 0, 1, 0)),
    ('(22)', 'right side', (0, 1, 0, 1, 0, 0)),
    ('(22)', 'right side', (0, 2, 0, 0, 0, 0)),
    ('(22)', 'right side', (1, 0, 0, 1, 0, 0)),
    ('(22)', 'right side', (1, 1, 0, 0, 0, 0)),
    ('(22)', 'right side', (2, 0, 0, 0, 0, 0)),
    ('(22)', 'left side', (0, 0, 0, 0, 1, 0)),
    ('(22)', 'left side', (0, 0, 0, 1, 0, 0)),
    ('(22)', 'left side', (0, 1, 0, 0, 0, 0)),
    ('(22)', 'left side', (1, 0, 0, 0, 0, 0)),
    ('(23)', 'right side', (0, 0, 2, 0, 0, 0)),
    ('(23)', 'right side', (0, 1, 1, 0, 0, 0)),
    ('(23)', 'right side', (0, 2, 0, 0, 0, 0)),
    ('(23)', 'right side', (1, 0, 1, 0, 0, 0)),
    ('(23)', 'right side', (1, 1, 0, 0, 0, 0)),
    ('(23)', 'right side', (2, 0, 0, 0, 0, 0)),
    ('(23)', 'left side', (0, 0, 0, 0, 0, 1)),
    ('(23)', 'left side', (0, 0, 1, 0, 0, 0)),
    ('(23)', 'left side', (0, 1, 0, 0, 0, 0)),
    ('(23)', 'left side', (1, 0, 0, 0, 0, 0)),
)


def second_order_terms(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """The derived coefficients of SECOND_ORDER_TERMS; arguments: analysis.approximation.symbolic.expansion.PARAMETERS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = cos_beta_0*sin_beta_0
    x1 = je*x0
    x2 = 2*x1
    x3 = H*sin_beta_0
    x4 = cos_beta_0*cos_beta_0
    x5 = je*x4
    x6 = 2*w0z
    x7 = x5*x6
    x8 = sin_beta_0*sin_beta_0
    x9 = je*x8
    x10 = cos_alpha_0*w0y
    x11 = je*x10
    x12 = 4*x0
    x13 = x11*x12
    x14 = sin_alpha_0*w0x
    x15 = je*x14
    x16 = x12*x15
    x17 = x16 + x3 + x7 - (x13 + x6*x9)
    x18 = w0y*w0y
    x19 = x18*x5
    x20 = cos_alpha_0*sin_alpha_0
    x21 = x19*x20
    x22 = w0x*w0x
    x23 = x20*x22*x9
    x24 = cos_alpha_0*cos_alpha_0
    x25 = w0x*w0y
    x26 = x24*x25*x5
    x27 = sin_alpha_0*sin_alpha_0
    x28 = je*x27
    x29 = x25*x28*x8
    x30 = cos_alpha_0*w0x
    x31 = w0z*x2
    x32 = sin_alpha_0*w0y
    x33 = ml*sin_beta_0
    x34 = a0x*x33
    x35 = cos_alpha_0*x34
    x36 = a0y*x33
    x37 = sin_alpha_0*x36
    x38 = (1/2)*x35 + (1/2)*x37 - ((1/2)*H*cos_alpha_0*cos_beta_0*w0x + (1/2)*H*cos_beta_0*sin_alpha_0*w0y)
    x39 = x30*x4 + x30 + x32*x4 + x32 - (cos_alpha_0*w0x*x8 + sin_alpha_0*w0y*x8)
    x40 = cos_beta_0*ml
    x41 = cos_alpha_0*x40
    x42 = a0y*x41
    x43 = x10*x3
    x44 = sin_alpha_0*x40
    x45 = a0x*x44
    x46 = x14*x3
    x47 = x10*x5
    x48 = w0z*x47
    x49 = x15*x8
    x50 = w0z*x49
    x51 = x11*x8
    x52 = w0z*x51
    x53 = x14*x5
    x54 = w0z*x53
    x55 = je*x24
    x56 = x22*x55
    x57 = x0*x56
    x58 = x18*x28
    x59 = x0*x58
    x60 = x30*x32
    x61 = x18*x55
    x62 = x0*x61
    x63 = x22*x28
    x64 = x0*x63
    x65 = -(2*x62 + 2*x64)
    x66 = 2*je
    x67 = 2*x25
    x68 = w0z*x1
    x69 = (1/2)*x68
    x70 = 2*x23 + 2*x29 - (2*cos_alpha_0*je*sin_alpha_0*x18*x8 + 2*je*w0x*w0y*x24*x8)
    x71 = H*cos_beta_0
    x72 = x15 + x51 + x53 + x71 - (x11 + x31 + x47 + x49)
    x73 = w0z*x5
    x74 = 2*cos_alpha_0*cos_beta_0*je*sin_alpha_0*sin_beta_0*x18 + cos_alpha_0*je*w0x*w0z*x8 + 2*cos_beta_0*je*sin_beta_0*w0x*w0y*x24 + je*sin_alpha_0*w0y*w0z*x8 - (a0x*x41 + a0y*x44 + x0*x28*x67 + x2*x20*x22 + x3*x30 + x3*x32 + x30*x73 + x32*x73)
    x75 = 4*x30
    x76 = je*x32
    x77 = w0z*x0
    x78 = x30*x8
    x79 = sin_alpha_0*x34 + x10*x71 + x61*x8 + x63*x8 - (cos_alpha_0*x36 + x14*x71)
    x80 = (1/2)*x33
    x81 = w0z*w0z
    x82 = x1*x32*x75 + (1/2)*x42 + (1/2)*x43 - ((1/2)*x45 + (1/2)*x46)
    return (x2, x2, x17, cos_alpha_0*je*sin_alpha_0*x18*x8 + cos_alpha_0*je*sin_alpha_0*x22*x4 + je*w0x*w0y*x24*x8 + je*w0x*w0y*x27*x4 - (x21 + x23 + x26 + x29 + x30*x31 + x31*x32 + x38), -je*x39, 8*x1*x60 + x42 + x43 + x48 + x50 + 2*x57 + 2*x59 + x65 - (x45 + x46 + x52 + x54), 2*cos_alpha_0*je*sin_alpha_0*x22 + 2*je*w0x*w0y*x27 - (x18*x20*x66 + x30*x69 + x32*x69 + x38 + x55*x67 + x70), x5, x72, x74, x15*x77 + x56 + x58 + x75*x76 + x79 - (x11*x77 + x56*x8 + x58*x8 + x61 + x63 + 4*x76*x78), -x1, -x17, a0z*x80 + g*x80 + x10*x7 + x2*x81 + x49*x6 + x65 + x82 - ((1/2)*w0z*x71 + x14*x7 + x51*x6), je*x39, H*cos_alpha_0*cos_beta_0*w0x + H*cos_beta_0*sin_alpha_0*w0y + 2*cos_alpha_0*je*sin_alpha_0*x22*x4 + 2*je*w0x*w0y*x27*x4 - (2*x21 + 2*x26 + 4*x32*x68 + x35 + x37 + x68*x75 + x70), (1/2)*x48 + (1/2)*x50 + x57 + x59 + x82 - ((1/2)*x52 + (1/2)*x54 + x62 + x64), je, -x72, a0z*x40 + g*x40 + w0z*x16 + w0z*x3 + 2*x5*x60 + x5*x81 + x79 - (w0z*x13 + x19*x24 + x22*x27*x5 + x32*x66*x78 + x81*x9), x74,)


# The printed (22)-(23) term by term: (equation, side, monomial exponents).
PRINTED_SECOND_ORDER_TERMS = (
    ('(22)', 'right side', (0, 0, 0, 1, 1, 0)),
    ('(22)', 'right side', (0, 0, 1, 1, 0, 0)),
    ('(22)', 'right side', (0, 1, 0, 1, 0, 0)),
    ('(22)', 'right side', (0, 2, 0, 0, 0, 0)),
    ('(22)', 'right side', (1, 1, 0, 0, 0, 0)),
    ('(22)', 'right side', (2, 0, 0, 0, 0, 0)),
    ('(22)', 'left side', (0, 0, 0, 0, 1, 0)),
    ('(22)', 'left side', (0, 0, 0, 1, 0, 0)),
    ('(22)', 'left side', (0, 1, 0, 0, 0, 0)),
    ('(22)', 'left side', (1, 0, 0, 0, 0, 0)),
    ('(23)', 'right side', (0, 0, 2, 0, 0, 0)),
    ('(23)', 'right side', (0, 1, 1, 0, 0, 0)),
    ('(23)', 'right side', (0, 2, 0, 0, 0, 0)),
    ('(23)', 'right side', (1, 1, 0, 0, 0, 0)),
    ('(23)', 'right side', (2, 0, 0, 0, 0, 0)),
    ('(23)', 'left side', (0, 0, 0, 0, 0, 1)),
    ('(23)', 'left side', (0, 0, 1, 0, 0, 0)),
    ('(23)', 'left side', (0, 1, 0, 0, 0, 0)),
    ('(23)', 'left side', (1, 0, 0, 0, 0, 0)),
)


def printed_second_order_terms(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r, A1, A2, A3, B1, B2, B3):  # noqa: PLR0913
    """The printed coefficients of PRINTED_SECOND_ORDER_TERMS; arguments: analysis.approximation.symbolic.expansion.PARAMETERS, then the printed A1 ... B3."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = cos_beta_0*sin_beta_0
    x1 = je*x0
    x2 = 2*x1
    x3 = H*sin_beta_0
    x4 = je*w0z
    x5 = cos_beta_0*cos_beta_0
    x6 = je*x5
    x7 = 4*x6
    x8 = cos_alpha_0*w0y
    x9 = 4*x1
    x10 = sin_alpha_0*w0x
    x11 = cos_alpha_0*w0x
    x12 = sin_alpha_0*w0y
    x13 = a0x*cos_alpha_0
    x14 = w0x*w0x
    x15 = w0y*w0y
    x16 = cos_alpha_0*sin_alpha_0
    x17 = x15*x16
    x18 = cos_alpha_0*cos_alpha_0
    x19 = w0x*w0y
    x20 = x19*x7
    x21 = 4*x0
    x22 = x14*x16
    x23 = a0x*sin_alpha_0
    x24 = ml*x23
    x25 = x15*x2
    x26 = x16*x19
    x27 = H*cos_beta_0
    x28 = 2*w0z*x6
    x29 = ml*sin_beta_0
    x30 = cos_beta_0*ml
    return (x2, -x2, x10*x9 + x3 + 2*x4 - (w0z*x7 + x8*x9), 2*H*cos_alpha_0*w0x*x5 + 2*H*sin_alpha_0*w0y*x5 + a0y*ml*sin_alpha_0 + 2*cos_alpha_0*je*sin_alpha_0*x14 + 4*cos_alpha_0*je*sin_alpha_0*x15*x5 + 8*je*w0x*w0y*x18*x5 + 2*je*w0x*w0y - (H*x11 + H*x12 + 2*je*x17 + 4*je*x18*x19 + ml*x13 + x11*x21*x4 + x12*x21*x4 + x20 + x22*x7), a0y*cos_alpha_0*ml + 2*cos_beta_0*je*sin_beta_0*x14 + 4*cos_beta_0*je*sin_beta_0*x15*x18 - (8*x1*x26 + x14*x18*x9 + x24 + x25), x7*(x17 + 2*x18*x19 - (x19 + x22)), x6, x27 - B1, cos_alpha_0*je*w0x*w0z + je*sin_alpha_0*w0y*w0z - (x11*x28 + x11*x3 + x12*x28 + x12*x3), A1 - x16*x20, -x1, je*w0z - (x28 + x3), a0y*cos_alpha_0*cos_beta_0*ml + a0z*x29 + g*x29 + (w0z*w0z)*x2 + w0z*x27 + x10*x3 + x26*x9 - (cos_beta_0*x24 + (sin_alpha_0*sin_alpha_0)*x14*x2 + x18*x25 + x3*x8), -x29*(a0y*sin_alpha_0 + x13), x30*(a0y*cos_alpha_0 - x23), je, cos_alpha_0*je*w0y - (je*x10 + x27), B3, x30*(a0y*sin_alpha_0 - x13),)
