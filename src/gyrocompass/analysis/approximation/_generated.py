"""Numbers of the successive approximations, generated from
:mod:`gyrocompass.analysis.approximation.symbolic.expansion` and
:mod:`gyrocompass.analysis.approximation.symbolic.printed_expressions`.

Do not edit: run ``python -m gyrocompass.analysis.approximation.symbolic.codegen``.
Each function takes a math namespace ``m`` first and returns a flat tuple.
"""

# ruff: noqa
# fmt: off


def zeroth(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """r0 (alpha, beta rows); arguments: expansion.PARAMETERS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = je*w0y
    x1 = cos_alpha_0*x0
    x2 = betadot_r*x1
    x3 = ml*sin_beta_0
    x4 = w0y*w0y
    x5 = je*sin_alpha_0
    x6 = cos_alpha_0*x5
    x7 = cos_alpha_0*cos_alpha_0
    x8 = w0x*x0
    x9 = cos_beta_0*sin_beta_0
    x10 = je*x9
    x11 = 2*betadot_r*x10
    x12 = cos_alpha_0*w0x
    x13 = w0z*x10
    x14 = w0y*x5*x9
    x15 = w0x*w0x
    x16 = sin_alpha_0*sin_alpha_0
    x17 = cos_beta_0*cos_beta_0
    x18 = sin_beta_0*sin_beta_0
    x19 = w0x*x5
    x20 = H*cos_beta_0
    x21 = H*sin_beta_0
    x22 = alphadot_r*x1
    x23 = cos_beta_0*ml
    x24 = alphadot_r*x19
    x25 = w0z*x1
    x26 = w0z*x19
    return (H*betadot_r*cos_beta_0 + H*cos_alpha_0*cos_beta_0*w0x + H*cos_beta_0*sin_alpha_0*w0y + betadot_r*cos_alpha_0*je*w0y*x18 + betadot_r*je*sin_alpha_0*w0x*x17 + betadot_r*je*sin_alpha_0*w0x + cos_alpha_0*je*sin_alpha_0*x15 + cos_alpha_0*je*sin_alpha_0*x18*x4 + je*w0x*w0y*x16 + je*w0x*w0y*x18*x7 - (a0x*cos_alpha_0*x3 + a0y*sin_alpha_0*x3 + alphadot_r*x11 + betadot_r*x18*x19 + w0z*x11 + w0z*x14 + x12*x13 + x15*x18*x6 + x16*x18*x8 + x17*x2 + x2 + x4*x6 + x7*x8), a0y*cos_alpha_0*x23 + a0z*x3 + (alphadot_r*alphadot_r)*x10 + 2*alphadot_r*x13 + cos_alpha_0*w0y*x21 + g*x3 + (w0z*w0z)*x10 + 2*x12*x14 + x17*x22 + x17*x25 + x18*x24 + x18*x26 + x22 - (a0x*sin_alpha_0*x23 + alphadot_r*x20 + sin_alpha_0*w0x*x21 + w0z*x20 + x10*x15*x16 + x10*x4*x7 + x17*x24 + x17*x26 + x18*x22 + x18*x25 + x24),)


def mass(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """M0 (2x2, row by row); arguments: expansion.PARAMETERS."""
    cos_beta_0 = m.cos(beta_0)
    return ((cos_beta_0*cos_beta_0)*je, 0, 0, je,)


def velocity(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """C (2x2, row by row); arguments: expansion.PARAMETERS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = 2*cos_beta_0*je*sin_beta_0
    x1 = cos_alpha_0*je*w0y
    x2 = cos_beta_0*cos_beta_0
    x3 = sin_beta_0*sin_beta_0
    x4 = alphadot_r*x0 + je*sin_alpha_0*w0x*x3 + w0z*x0 + x1*x2 + x1 - (H*cos_beta_0 + cos_alpha_0*je*w0y*x3 + je*sin_alpha_0*w0x*x2 + je*sin_alpha_0*w0x)
    return (-betadot_r*x0, -x4, x4, 0,)


def stiffness(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """K (2x2, row by row); arguments: expansion.PARAMETERS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = w0x*w0x
    x1 = cos_alpha_0*cos_alpha_0
    x2 = je*x1
    x3 = x0*x2
    x4 = w0y*w0y
    x5 = je*(sin_alpha_0*sin_alpha_0)
    x6 = x4*x5
    x7 = x2*x4
    x8 = x0*x5
    x9 = betadot_r*je
    x10 = cos_alpha_0*w0x
    x11 = sin_alpha_0*w0y
    x12 = sin_beta_0*sin_beta_0
    x13 = cos_beta_0*cos_beta_0
    x14 = je*x13
    x15 = betadot_r*x14
    x16 = je*x12
    x17 = betadot_r*x16
    x18 = sin_alpha_0*w0x
    x19 = je*x18
    x20 = cos_alpha_0*w0y
    x21 = 4*x20
    x22 = cos_beta_0*sin_beta_0
    x23 = w0z*x22
    x24 = x19*x23
    x25 = je*x23
    x26 = x16*x18
    x27 = H*cos_beta_0
    x28 = ml*sin_beta_0
    x29 = a0x*sin_alpha_0*x28 + x12*x7 + x12*x8 + x20*x27 - (a0y*cos_alpha_0*x28 + x18*x27)
    x30 = H*sin_beta_0
    x31 = 2*x15
    x32 = 4*x18
    x33 = cos_beta_0*ml
    x34 = w0z*x14
    x35 = 2*x22
    x36 = a0x*cos_alpha_0*x33 + a0y*sin_alpha_0*x33 + cos_alpha_0*je*sin_alpha_0*x0*x35 + w0x*w0y*x35*x5 + x10*x30 + x10*x34 + x11*x30 + x11*x34 - (2*cos_alpha_0*cos_beta_0*je*sin_alpha_0*sin_beta_0*x4 + cos_alpha_0*je*w0x*w0z*x12 + 2*cos_beta_0*je*sin_beta_0*w0x*w0y*x1 + je*sin_alpha_0*w0y*w0z*x12)
    x37 = alphadot_r*je
    x38 = alphadot_r*x14
    x39 = alphadot_r*alphadot_r
    x40 = w0z*w0z
    x41 = 2*alphadot_r
    x42 = x22*x37
    x43 = 2*x20
    return (x10*x15 + x10*x9 + x11*x15 + x11*x9 + x19*x21 + x24 + x29 + x3 + x6 - (x10*x17 + x11*x17 + x12*x3 + x12*x6 + x20*x25 + x21*x26 + x7 + x8), 2*alphadot_r*betadot_r*je*x12 + 4*betadot_r*cos_alpha_0*cos_beta_0*je*sin_beta_0*w0y + 2*betadot_r*je*w0z*x12 - (alphadot_r*x31 + betadot_r*x30 + w0z*x31 + x22*x32*x9 + x36), alphadot_r*cos_alpha_0*je*w0x*x12 + alphadot_r*je*sin_alpha_0*w0y*x12 - (x10*x37 + x10*x38 + x11*x37 + x11*x38 + x36), a0z*x33 + alphadot_r*x30 + g*x33 + w0z*x30 + x14*x18*x43 + x14*x39 + x14*x40 + 4*x24 + x29 + x32*x42 + x34*x41 - (w0z*x16*x41 + x13*x7 + x13*x8 + x16*x39 + x16*x40 + x21*x25 + x21*x42 + x26*x43),)


def hessians(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """Hessians of N2 (2x6x6, row by row) in the small quantities; arguments: expansion.PARAMETERS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = betadot_r*je
    x1 = cos_alpha_0*w0y
    x2 = x0*x1
    x3 = sin_alpha_0*w0x
    x4 = x0*x3
    x5 = 4*je
    x6 = w0x*w0x
    x7 = cos_alpha_0*sin_alpha_0
    x8 = x6*x7
    x9 = x5*x8
    x10 = w0x*w0y
    x11 = sin_alpha_0*sin_alpha_0
    x12 = x10*x11*x5
    x13 = w0y*w0y
    x14 = x13*x7
    x15 = x14*x5
    x16 = cos_alpha_0*cos_alpha_0
    x17 = x10*x16
    x18 = x17*x5
    x19 = cos_beta_0*cos_beta_0
    x20 = x19*x2
    x21 = sin_beta_0*sin_beta_0
    x22 = x21*x4
    x23 = x2*x21
    x24 = x19*x4
    x25 = cos_alpha_0*w0x
    x26 = cos_beta_0*sin_beta_0
    x27 = je*w0z
    x28 = x26*x27
    x29 = sin_alpha_0*w0y
    x30 = ml*sin_beta_0
    x31 = H*cos_beta_0
    x32 = a0x*cos_alpha_0*x30 + a0y*sin_alpha_0*x30 - (x25*x31 + x29*x31)
    x33 = 4*x26
    x34 = x0*x33
    x35 = 2*je
    x36 = x26*x35
    x37 = H*sin_beta_0
    x38 = 8*x26
    x39 = a0y*cos_alpha_0*cos_beta_0*ml + je*x25*x29*x38 + x1*x37 - (H*sin_alpha_0*sin_beta_0*w0x + a0x*cos_beta_0*ml*sin_alpha_0)
    x40 = x1*x19*x27 + x11*x13*x36 + x16*x36*x6 + x21*x27*x3 + x39 - (cos_alpha_0*je*w0y*w0z*x21 + 2*cos_beta_0*je*sin_beta_0*x11*x6 + 2*cos_beta_0*je*sin_beta_0*x13*x16 + je*sin_alpha_0*w0x*w0z*x19)
    x41 = -(x25*x34 + x29*x34 + x40)
    x42 = x19*x25 + x19*x29 + x25 + x29 - (x21*x25 + x21*x29)
    x43 = je*x42
    x44 = x0*x38
    x45 = x19*x35
    x46 = x21*x35
    x47 = x10*x11
    x48 = x26*x5
    x49 = w0z*x48
    x50 = x14*x45 + x17*x45 + x25*x49 + x29*x49 + x32 + x46*x47 + x46*x8 - (x14*x46 + x17*x46 + x45*x47 + x45*x8)
    x51 = 2*x0*(x21 - x19)
    x52 = alphadot_r*x45 + w0z*x45 + x3*x48 + x37 - (2*alphadot_r*je*x21 + 4*cos_alpha_0*cos_beta_0*je*sin_beta_0*w0y + 2*je*w0z*x21)
    x53 = -x52
    x54 = -x36
    x55 = alphadot_r*je
    x56 = x1*x55
    x57 = x19*x56
    x58 = x21*x3*x55
    x59 = x33*x55
    x60 = x25*x59 + x29*x59 + x50
    x61 = -je*x42
    x62 = w0z*x5
    return (x12*x21 + x15 + x18 + x2 + x20 + x21*x9 + x22 + x25*x28 + x28*x29 + x32 - (x12 + x15*x21 + x18*x21 + x23 + x24 + x4 + x9), x41, 0, x43, 0, 0, x41, alphadot_r*x44 + w0z*x44 + 4*x20 + 4*x22 + x50 - (betadot_r*x31 + 4*x23 + 4*x24), x51, x53, x54, 0, 0, x51, 0, x54, 0, 0, x43, x53, x54, 0, 0, 0, 0, x54, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, alphadot_r*cos_alpha_0*je*w0y*x21 + alphadot_r*je*sin_alpha_0*w0x*x19 + alphadot_r*je*sin_alpha_0*w0x - (x40 + x56 + x57 + x58), x60, x61, 0, 0, 0, x60, H*alphadot_r*cos_beta_0 + H*cos_beta_0*w0z + 4*alphadot_r*cos_alpha_0*je*w0y*x21 + 4*alphadot_r*je*sin_alpha_0*w0x*x19 + 4*cos_alpha_0*je*w0y*w0z*x21 + 4*cos_beta_0*je*sin_beta_0*x11*x6 + 4*cos_beta_0*je*sin_beta_0*x13*x16 + 4*je*sin_alpha_0*w0x*w0z*x19 - (a0z*x30 + (alphadot_r*alphadot_r)*x48 + g*x30 + (w0z*w0z)*x48 + w0z*x38*x55 + x1*x19*x62 + x21*x3*x62 + x39 + 4*x57 + 4*x58), x52, 0, 0, 0, x61, x52, x36, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,)


def coefficients(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """A1, A2, A3, B1, B2, B3 of (16) at rest; arguments: expansion.PARAMETERS (reference rates unused)."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = w0x*w0x
    x1 = (cos_alpha_0*cos_alpha_0)*je
    x2 = x0*x1
    x3 = w0y*w0y
    x4 = je*(sin_alpha_0*sin_alpha_0)
    x5 = x3*x4
    x6 = x1*x3
    x7 = x0*x4
    x8 = sin_beta_0*sin_beta_0
    x9 = sin_alpha_0*w0x
    x10 = je*x9
    x11 = cos_alpha_0*w0y
    x12 = 4*x11
    x13 = sin_beta_0*w0z
    x14 = cos_beta_0*x13
    x15 = x10*x14
    x16 = je*x14
    x17 = x8*x9
    x18 = je*x17
    x19 = H*cos_beta_0
    x20 = ml*sin_beta_0
    x21 = a0x*sin_alpha_0*x20 + x11*x19 + x6*x8 + x7*x8 - (a0y*cos_alpha_0*x20 + x19*x9)
    x22 = cos_beta_0*cos_beta_0
    x23 = x11*x22
    x24 = je*(x11 + 2*x14 + x17 + x23 - (x11*x8 + x22*x9 + x9))
    x25 = H*sin_beta_0
    x26 = cos_alpha_0*w0x
    x27 = sin_alpha_0*w0y
    x28 = cos_beta_0*ml
    x29 = je*w0z
    x30 = x22*x29
    x31 = x29*x8
    x32 = 2*cos_beta_0*sin_beta_0
    x33 = cos_alpha_0*je*sin_alpha_0*x32
    x34 = w0x*w0y*x32
    x35 = a0x*cos_alpha_0*x28 + a0y*sin_alpha_0*x28 + x0*x33 + x25*x26 + x25*x27 + x26*x30 + x27*x30 + x34*x4 - (x1*x34 + x26*x31 + x27*x31 + x3*x33)
    x36 = je*(w0z*w0z)
    return (x10*x12 + x15 + x2 + x21 + x5 - (x11*x16 + x12*x18 + x2*x8 + x5*x8 + x6 + x7), x24, x35, x24, x35, H*x13 + a0z*x28 + g*x28 + 2*x10*x23 + 4*x15 + x21 + x22*x36 - (2*x11*x18 + x12*x16 + x22*x6 + x22*x7 + x36*x8),)


def characteristic(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """Coefficients of (16) as derived, highest power first; arguments: expansion.PARAMETERS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = je*je
    x1 = cos_beta_0*cos_beta_0
    x2 = x0*x1
    x3 = sin_alpha_0*w0x
    x4 = H*je
    x5 = cos_beta_0*x4
    x6 = x3*x5
    x7 = je*ml
    x8 = sin_beta_0*x7
    x9 = a0x*sin_alpha_0
    x10 = x8*x9
    x11 = H*H
    x12 = x1*x11
    x13 = cos_beta_0**3
    x14 = x13*x7
    x15 = cos_alpha_0*w0y
    x16 = x15*x5
    x17 = a0y*cos_alpha_0
    x18 = x17*x8
    x19 = x13*x4
    x20 = x19*x3
    x21 = x15*x19
    x22 = 3*x1
    x23 = sin_beta_0*w0z
    x24 = x23*x4
    x25 = x0*x15
    x26 = 2*x3
    x27 = x1*x10
    x28 = w0x*w0x
    x29 = cos_alpha_0*cos_alpha_0
    x30 = x0*x29
    x31 = x28*x30
    x32 = cos_beta_0**4
    x33 = w0z*w0z
    x34 = x0*x33
    x35 = x32*x34
    x36 = w0y*w0y
    x37 = sin_alpha_0*sin_alpha_0
    x38 = x0*x37
    x39 = x36*x38
    x40 = sin_beta_0*sin_beta_0
    x41 = 2*x40
    x42 = x16*x41
    x43 = x1*x18
    x44 = cos_beta_0*x23
    x45 = 3*x44
    x46 = sin_beta_0**3
    x47 = cos_beta_0*x46
    x48 = 4*w0z
    x49 = x15*x2
    x50 = 4*x3
    x51 = sin_beta_0**4
    x52 = x0*x51
    x53 = x15*x52
    x54 = x0*x47
    x55 = x30*x36
    x56 = x51*x55
    x57 = x28*x38
    x58 = x29*x36
    x59 = 2*x2
    x60 = x31*x40
    x61 = x28*x37
    x62 = x2*x40
    x63 = x33*x62
    x64 = x40*x59
    x65 = x15*x3
    x66 = H*ml
    x67 = w0z*x17
    x68 = a0z*x1
    x69 = g*x1
    x70 = a0z*cos_beta_0
    x71 = ml*ml
    x72 = sin_beta_0*x17*x71
    x73 = cos_beta_0*g
    x74 = cos_alpha_0**3
    x75 = w0y**3
    x76 = x74*x75
    x77 = sin_alpha_0**3
    x78 = w0x**3
    x79 = sin_alpha_0*x78
    x80 = x29*x5*x79
    x81 = x24*x58
    x82 = w0x*x77
    x83 = x36*x82
    x84 = x5*x83
    x85 = x24*x61
    x86 = x46*x7
    x87 = a0x*x77
    x88 = x28*x8*x87
    x89 = x28*x74
    x90 = x7*x70
    x91 = x7*x73
    x92 = a0x*w0x
    x93 = 2*x92
    x94 = sin_beta_0*x66
    x95 = cos_beta_0*x29*x94
    x96 = cos_beta_0*x37*x94
    x97 = a0y*w0y
    x98 = 2*x97
    x99 = w0z*x8
    x100 = x15*x26
    x101 = x11*x40
    x102 = x1*x71
    x103 = 2*x17
    x104 = x103*x9
    x105 = x36*x37
    x106 = w0z*x15*x9
    x107 = x8*x97
    x108 = x28*x29
    x109 = cos_alpha_0**4
    x110 = w0y**4
    x111 = x109*x110
    x112 = x0*x40
    x113 = sin_alpha_0**4
    x114 = w0x**4
    x115 = x113*x114
    x116 = a0x*a0x
    x117 = a0y*a0y
    x118 = x36*x86
    x119 = w0z**3
    x120 = w0z*x14
    x121 = 3*x40
    x122 = cos_beta_0*x121*x7
    x123 = x15*x50
    x124 = x77*x78
    x125 = 4*x44
    x126 = x0*x125
    x127 = x15*x37
    x128 = x0*x13*x23
    x129 = 2*x1
    x130 = 5*x1
    x131 = cos_alpha_0*x75
    x132 = x34*x40
    x133 = x114*x37
    x134 = x2*x29
    x135 = x110*x37
    x136 = x2*x33
    x137 = x30*x51
    x138 = x28*x36
    x139 = x109*x138
    x140 = x113*x138
    x141 = 6*x124
    x142 = 2*x112
    x143 = x3*x76
    x144 = 6*x143
    x145 = x13*x23
    x146 = x15*x57
    x147 = 3*x62
    x148 = x147*x29
    return (x2, 0, a0z*x14 + g*x14 + x10 + x12 + x20 + x25*x26 + x25*x45 + x27 + x3*x48*x54 + x31 + x35 + x39 + x42 + x51*x57 + x56 + x58*x59 + x59*x61 + x6 + 3*x63 + x64*x65 - (x0*x3*x45 + x16 + x18 + x21 + x22*x24 + x25*x47*x48 + x26*x53 + x39*x40 + x40*x55 + x40*x57 + x41*x6 + x43 + x49*x50 + x58*x62 + x60 + x61*x62), 0, H*a0x*ml*sin_alpha_0*w0z*x40 + H*a0z*cos_alpha_0*ml*w0y*x1 + 3*H*cos_alpha_0*cos_beta_0*je*x37*x40*x75 + H*cos_alpha_0*cos_beta_0*je*x37*x75 + H*cos_alpha_0*g*ml*w0y*x1 + 6*H*cos_alpha_0*je*sin_alpha_0*sin_beta_0*w0x*w0y*w0z*x1 + 4*H*cos_alpha_0*je*sin_alpha_0*sin_beta_0*w0x*w0y*w0z + H*cos_alpha_0*je*w0y*x13*x33 + 5*H*cos_beta_0*je*sin_alpha_0*w0x*x29*x36 + 2*H*cos_beta_0*je*sin_alpha_0*w0x*x33*x40 + 3*H*cos_beta_0*je*w0y*x28*x40*x74 + H*cos_beta_0*je*w0y*x28*x74 + 2*H*cos_beta_0*je*x40*x74*x75 + H*cos_beta_0*je*x77*x78 + 3*H*je*sin_alpha_0*w0x*x13*x29*x36 + H*je*sin_beta_0*w0z*x28*x29 + H*je*sin_beta_0*w0z*x36*x37 + H*je*w0z*x28*x29*x46 + H*je*w0z*x28*x37*x46 + H*je*w0z*x29*x36*x46 + H*je*w0z*x36*x37*x46 + H*je*x13*x77*x78 + a0x*a0z*cos_beta_0*sin_alpha_0*sin_beta_0*x71 + 4*a0x*cos_alpha_0*je*ml*sin_beta_0*w0x*w0y*x37 + a0x*cos_beta_0*g*sin_alpha_0*sin_beta_0*x71 + 2*a0x*cos_beta_0*je*ml*w0x*w0z*x29*x40 + 5*a0x*cos_beta_0*je*ml*w0x*w0z*x37*x40 + 3*a0x*je*ml*sin_alpha_0*sin_beta_0*x1*x29*x36 + a0x*je*ml*sin_alpha_0*sin_beta_0*x1*x33 + a0x*je*ml*sin_alpha_0*sin_beta_0*x28*x29 + 2*a0x*je*ml*sin_alpha_0*x29*x36*x46 + 4*a0x*je*ml*sin_beta_0*w0x*w0y*x1*x74 + a0x*je*ml*sin_beta_0*x36*x77 + 2*a0x*je*ml*x28*x46*x77 + 4*a0y*cos_alpha_0*je*ml*sin_beta_0*x1*x36*x37 + a0y*cos_alpha_0*je*ml*sin_beta_0*x28*x37 + a0y*cos_alpha_0*je*ml*x33*x46 + a0y*cos_alpha_0*je*ml*x36*x37*x46 + 5*a0y*cos_beta_0*je*ml*w0y*w0z*x29*x40 + 2*a0y*cos_beta_0*je*ml*w0y*w0z*x37*x40 + 2*a0y*je*ml*sin_alpha_0*sin_beta_0*w0x*w0y*x1*x29 + 6*a0y*je*ml*sin_alpha_0*w0x*w0y*x29*x46 + a0y*je*ml*sin_beta_0*x1*x36*x74 + a0y*je*ml*sin_beta_0*x36*x74 + a0y*je*ml*x28*x46*x74 + 4*a0z*cos_alpha_0*cos_beta_0*je*ml*sin_alpha_0*w0x*w0y + a0z*cos_beta_0*je*ml*x28*x29 + a0z*cos_beta_0*je*ml*x28*x37*x40 + a0z*cos_beta_0*je*ml*x29*x36*x40 + a0z*cos_beta_0*je*ml*x36*x37 + a0z*je*ml*sin_alpha_0*sin_beta_0*w0x*w0z*x1 + 4*cos_alpha_0*cos_beta_0*g*je*ml*sin_alpha_0*w0x*w0y + 20*cos_alpha_0*cos_beta_0*sin_beta_0*w0y*w0z*x0*x28*x37 + cos_alpha_0*cos_beta_0*sin_beta_0*w0y*w0z*x11 + cos_alpha_0*cos_beta_0*w0y*x0*x119*x46 + 4*cos_alpha_0*sin_alpha_0*w0x*w0y*x0*x1*x33 + 2*cos_alpha_0*sin_alpha_0*w0x*w0y*x0*x33*x51 + 4*cos_alpha_0*sin_beta_0*w0z*x0*x13*x37*x75 + 6*cos_alpha_0*w0x*x0*x1*x40*x75*x77 + 2*cos_alpha_0*w0x*x0*x1*x75*x77 + 2*cos_alpha_0*w0x*x0*x51*x75*x77 + 6*cos_alpha_0*w0y*x0*x40*x77*x78 + cos_beta_0*g*je*ml*x28*x29 + cos_beta_0*g*je*ml*x28*x37*x40 + cos_beta_0*g*je*ml*x29*x36*x40 + cos_beta_0*g*je*ml*x36*x37 + 4*cos_beta_0*sin_alpha_0*sin_beta_0*w0z*x0*x29*x78 + 15*cos_beta_0*sin_alpha_0*w0x*w0z*x0*x29*x36*x46 + 4*cos_beta_0*sin_beta_0*w0x*w0z*x0*x36*x77 + 4*cos_beta_0*sin_beta_0*w0z*x0*x74*x75 + 5*cos_beta_0*w0z*x0*x46*x77*x78 + g*je*ml*sin_alpha_0*sin_beta_0*w0x*w0z*x1 + 5*sin_alpha_0*sin_beta_0*w0x*w0z*x0*x13*x29*x36 + sin_alpha_0*sin_beta_0*w0x*x0*x119*x13 + 6*sin_alpha_0*w0x*x0*x40*x74*x75 + 6*sin_alpha_0*w0y*x0*x1*x40*x74*x78 + 2*sin_alpha_0*w0y*x0*x1*x74*x78 + 2*sin_alpha_0*w0y*x0*x51*x74*x78 + 4*sin_beta_0*w0y*w0z*x0*x13*x28*x74 + sin_beta_0*w0z*x0*x13*x74*x75 + x0*x1*x109*x110 + x0*x1*x113*x114 + x0*x1*x28*x29*x33*x40 + x0*x1*x28*x29*x33 + 6*x0*x1*x28*x29*x36*x37*x40 + 10*x0*x1*x28*x29*x36*x37 + 5*x0*x1*x28*x33*x37*x40 + 5*x0*x1*x29*x33*x36*x40 + x0*x1*x33*x36*x37*x40 + x0*x1*x33*x36*x37 + x0*x109*x110*x51 + x0*x109*x28*x36*x40 + x0*x110*x29*x37*x40 + x0*x113*x114*x51 + x0*x113*x28*x36*x40 + x0*x114*x29*x37*x40 + 10*x0*x28*x29*x36*x37*x51 + x0*x28*x33*x37*x40 + x0*x29*x33*x36*x40 + x1*x11*x28*x37 + x1*x11*x29*x36 + x116*x37*x40*x71 + x117*x29*x40*x71 - (2*a0y*x118*x74 + a0y*x8*x89 + sin_beta_0*x119*x13*x25 + w0y*x126*x89 + w0y*x142*x74*x79 + 15*w0z*x146*x47 + 5*w0z*x54*x76 + 4*x1*x107*x82 + x1*x127*x8*x93 + x1*x88 + x10*x58 + x100*x101 + x100*x12 + x100*x35 + x101*x105 + x101*x108 + x102*x104 + x102*x116*x29 + x102*x117*x37 + x103*x61*x86 + x104*x40*x71 + x105*x129*x24 + x105*x132 + x105*x18 + x105*x35 + x105*x40*x90 + x105*x40*x91 + 10*x105*x60 + x106*x122 + 2*x106*x14 + x107*x29*x50 + x108*x129*x24 + 4*x108*x27 + x108*x40*x90 + x108*x40*x91 + x108*x86*x9 + x11*x3*x44 + x111*x112 + x111*x2*x40 + x112*x115 + x115*x2*x40 + x118*x87 + x119*x3*x54 + x120*x29*x93 + x120*x37*x98 + x121*x80 + x121*x84 + x122*x3*x67 + x123*x132 + x123*x40*x90 + x123*x40*x91 + x124*x126 + x124*x128 + x124*x15*x64 + x124*x41*x5 + x125*x131*x38 + 6*x127*x86*x92 + 4*x128*x83 + x130*x81 + x130*x85 + x131*x142*x82 + x133*x134 + x133*x137 + x133*x148 + x134*x135 + x135*x137 + x135*x148 + x136*x58 + x136*x61 + x139*x147 + x139*x2 + x139*x52 + x14*x26*x67 + x140*x147 + x140*x2 + x140*x52 + x141*x49 + x141*x53 + x143*x64 + x144*x2 + x144*x52 + 5*x145*x146 + 4*x145*x30*x79 + x15*x68*x99 + x15*x69*x99 + 5*x16*x61 + x18*x22*x61 + x19*x76 + x20*x33 + 3*x21*x61 + 20*x3*x44*x55 + x3*x66*x68 + x3*x66*x69 + x31*x32*x33 + x33*x42 + x33*x43 + x33*x56 + x33*x60 + x33*x86*x9 + x34*x51*x61 + x40*x66*x67 + x5*x76 + x58*x90 + x58*x91 + x61*x90 + x61*x91 + 8*x63*x65 + x70*x72 + x72*x73 + x80 + x81 + x84 + x85 + x88 + x93*x95 + x93*x96 + x95*x98 + x96*x98),)


def spun_up(m, je, H, ml, g, w0x, w0y, w0z, a0x, a0y, a0z, alpha_0, beta_0, alphadot_r, betadot_r):  # noqa: PLR0913
    """Coefficients of (17) as derived, highest power first; arguments: expansion.PARAMETERS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = cos_beta_0*cos_beta_0
    x1 = H*H
    x2 = x0*x1
    x3 = sin_beta_0*sin_beta_0
    x4 = H*ml
    x5 = a0y*cos_alpha_0
    x6 = sin_alpha_0*w0x
    x7 = x0*x4*x6
    x8 = cos_beta_0*sin_beta_0
    x9 = ml*ml
    x10 = x8*x9
    x11 = cos_alpha_0*cos_alpha_0
    x12 = 2*x4*x8
    x13 = x11*x12
    x14 = a0x*w0x
    x15 = sin_alpha_0*sin_alpha_0
    x16 = x12*x15
    x17 = a0y*w0y
    x18 = 2*cos_alpha_0*w0y*x6
    x19 = x1*x3
    x20 = x0*x9
    x21 = 2*a0x*sin_alpha_0*x5
    x22 = w0x*w0x
    x23 = w0y*w0y
    x24 = a0x*a0x
    x25 = a0y*a0y
    return ((je*je)*x0, 0, x2, 0, H*a0x*ml*sin_alpha_0*w0z*x3 + H*a0z*cos_alpha_0*ml*w0y*x0 + H*cos_alpha_0*g*ml*w0y*x0 + a0x*a0z*cos_beta_0*sin_alpha_0*sin_beta_0*x9 + a0x*cos_beta_0*g*sin_alpha_0*sin_beta_0*x9 + cos_alpha_0*cos_beta_0*sin_beta_0*w0y*w0z*x1 + x0*x1*x11*x23 + x0*x1*x15*x22 + x11*x25*x3*x9 + x15*x24*x3*x9 - (a0z*x10*x5 + a0z*x7 + g*x10*x5 + g*x7 + w0z*x1*x6*x8 + w0z*x3*x4*x5 + x11*x19*x22 + x11*x20*x24 + x13*x14 + x13*x17 + x14*x16 + x15*x19*x23 + x15*x20*x25 + x16*x17 + x18*x19 + x18*x2 + x20*x21 + x21*x3*x9),)


def spun_up_means(m, je, h, beta_0, alphadot_0, betadot_0):  # noqa: PLR0913
    """Means <y_i y_j> (6x6, row by row) of the spun-up nutation; arguments: Je, h = H cos(beta0) - B1, beta0 and the initial rates."""
    cos_beta_0 = m.cos(beta_0)
    x0 = betadot_0*betadot_0
    x1 = alphadot_0*alphadot_0
    x2 = cos_beta_0*cos_beta_0
    x3 = x1*x2
    x4 = h*h
    x5 = je*je
    x6 = x5/x4
    x7 = (1/2)*x6
    x8 = -alphadot_0*betadot_0*x2*x6
    x9 = x0 + x3
    x10 = (1/2)*je*x9/h
    x11 = 1.0/x2
    x12 = x0*x11 + x1
    x13 = (1/2)*x12
    x14 = -x13
    x15 = -x10
    x16 = (1/2)*x9
    x17 = -x16
    x18 = (1/2)*x12
    x19 = h*x18/je
    x20 = -x19
    x21 = x18*x4/x5
    return (x7*(3*x0 + x3), x8, 0, x10, x14, 0, x8, x2*x7*(x0 + 3*x3), x15, 0, 0, x17, 0, x15, x13, 0, 0, x19, x10, 0, 0, x16, x20, 0, x14, 0, 0, x20, x11*x21, 0, 0, x17, x19, 0, 0, x21,)


def printed_coefficients(m, a, b, c, d, k, je, H, ml, g, a0x, a0y, a0z, alpha_0, beta_0, alphadot_0, betadot_0):  # noqa: PLR0913
    """A1 ... B3 by the printed expressions; arguments: printed_expressions.SYMBOLS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = ml*sin_beta_0
    x1 = a0y*cos_alpha_0*x0
    x2 = k*k
    x3 = cos_beta_0*cos_beta_0
    x4 = je*x3
    x5 = x2*x4
    x6 = b*b
    x7 = x4*x6
    x8 = b*k
    x9 = 4*x8
    x10 = cos_alpha_0*sin_alpha_0
    x11 = cos_alpha_0*cos_alpha_0
    x12 = 2*x11
    x13 = a*sin_beta_0
    x14 = 2*cos_beta_0
    x15 = a0x*cos_alpha_0
    x16 = a0y*sin_alpha_0
    x17 = cos_beta_0*ml
    x18 = je*x14
    x19 = a*d
    x20 = sin_beta_0*x18
    x21 = x10*x20
    x22 = a*a
    x23 = c*c
    return (a0x*sin_alpha_0*x0 + x10*x4*x9 + x12*x7 + x5 - (x1 + x12*x5 + x7), je*(c + x13*x14), x17*(x15 + x16), x18*(c*cos_beta_0 - x13), H*d*sin_beta_0 + x15*x17 + x16*x17 + 2*x19*x4 + x20*x8 + x21*x6 - (cos_beta_0*je*sin_beta_0*x11*x9 + je*x19 + x2*x21), a0x*ml*sin_alpha_0*sin_beta_0 + a0z*cos_beta_0*ml + cos_beta_0*g*ml + je*x22*x3 + (1/2)*je*x23 - (H*c*cos_beta_0 + H*x13 + (1/2)*je*x22 + x1 + x23*x4),)


def printed_example_coefficients(m, alpha_0, beta_0):  # noqa: PLR0913
    """The printed numerical A1 ... B3 of the example at (alpha0, beta0)."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = 4.6e-5*sin_beta_0
    x1 = 1.66e-8*cos_beta_0*sin_beta_0
    x2 = 4.6e-5*cos_beta_0
    return (x0*(sin_alpha_0 - cos_alpha_0), 4.8e-9 - x1, x2*(cos_alpha_0 + sin_alpha_0), 9.6e-9 - x1, cos_alpha_0*x2 + sin_alpha_0*x2 + 1.73e-6*sin_beta_0, 9.07e-5*cos_beta_0 + 4.6e-5*sin_alpha_0*sin_beta_0 - (cos_alpha_0*x0 + 3.0e-5*sin_beta_0),)


def printed_16(m, a, b, c, d, k, je, H, ml, g, a0x, a0y, a0z, alpha_0, beta_0, alphadot_0, betadot_0, A1, A2, A3, B1, B2, B3):  # noqa: PLR0913
    """The printed determinant (16); arguments: SYMBOLS, then A1 ... B3."""
    cos_beta_0 = m.cos(beta_0)
    x0 = cos_beta_0*cos_beta_0
    x1 = H*cos_beta_0
    return ((je*je)*x0, 0, A1*je + A2*B1 + B3*je*x0 + (H*H)*x0 - (A2*x1 + B1*x1), A2*B2 + A3*x1 - (A3*B1 + B2*x1), A1*B3 - A3*B2,)


def printed_17(m, a, b, c, d, k, je, H, ml, g, a0x, a0y, a0z, alpha_0, beta_0, alphadot_0, betadot_0):  # noqa: PLR0913
    """The printed (17); arguments: SYMBOLS."""
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = H*H
    return (cos_beta_0*(je*je), 0, cos_beta_0*x0, -d*sin_beta_0*x0, 0,)


def printed_24(m, a, b, c, d, k, je, H, ml, g, a0x, a0y, a0z, alpha_0, beta_0, alphadot_0, betadot_0, A1, A2, A3, B1, B2, B3):  # noqa: PLR0913
    """The printed determinant (24); arguments: SYMBOLS, then A1 ... B3."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = je*je
    x1 = cos_beta_0*cos_beta_0
    x2 = x0*x1
    x3 = c*je
    x4 = H*cos_beta_0
    x5 = B3*je*x1
    x6 = H*H
    x7 = 4*b*cos_alpha_0*k*sin_alpha_0
    x8 = a0x*cos_alpha_0*ml
    x9 = d*sin_beta_0
    x10 = a*d
    x11 = a0y*ml*sin_alpha_0
    x12 = je*x10
    x13 = 2*cos_beta_0**3*x12
    x14 = x4*x9
    x15 = cos_beta_0*x12
    return (x2, 0, A1*je + B1*x3 + x1*x6 + x2*x7 + x5 - (B1*x4 + x3*x4), B1*a0y*cos_beta_0*ml*sin_alpha_0 + H*a*cos_beta_0*d*je + H*a0x*cos_alpha_0*ml*x1 + H*c*d*je*sin_beta_0 + 2*a*c*d*x0*x1 - (B1*cos_beta_0*x8 + H*x1*x11 + H*x13 + c*x0*x10 + cos_beta_0*x6*x9), A1*B3 + x11*x13 + x11*x14 + x15*x8 + x5*x7 - (x11*x15 + x13*x8 + x14*x8),)


def printed_discriminant(m, a, b, c, d, k, je, H, ml, g, a0x, a0y, a0z, alpha_0, beta_0, alphadot_0, betadot_0):  # noqa: PLR0913
    """The printed discriminant of (17)/lambda; arguments: SYMBOLS."""
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = je*je
    return (-H**4*(cos_beta_0*cos_beta_0)*x0*(4*(H*H)*cos_beta_0**4 + 27*(d*d)*(sin_beta_0*sin_beta_0)*x0),)


def cubic_discriminant(m, a, b, c, d, k, je, H, ml, g, a0x, a0y, a0z, alpha_0, beta_0, alphadot_0, betadot_0):  # noqa: PLR0913
    """The discriminant of the printed cubic (17)/lambda; arguments: SYMBOLS."""
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = je*je
    x1 = cos_beta_0*cos_beta_0
    return (-H**4*x0*x1*(4*(H*H)*x1 + 27*(d*d)*(sin_beta_0*sin_beta_0)*x0),)


def printed_drift(m, a, b, c, d, k, je, H, ml, g, a0x, a0y, a0z, alpha_0, beta_0, alphadot_0, betadot_0, B1):  # noqa: PLR0913
    """The printed averaged drift (alpha, beta); arguments: SYMBOLS, then B1."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    x0 = H*cos_beta_0
    x1 = alphadot_0*alphadot_0
    x2 = (1/2)*sin_beta_0
    x3 = x1*x2
    x4 = betadot_0*betadot_0
    x5 = x2*x4
    x6 = 1.0/H
    x7 = a0x*cos_alpha_0*ml
    x8 = sin_beta_0*x7
    x9 = 1.0/(H*H)
    x10 = alphadot_0*betadot_0
    x11 = x10*x9
    x12 = a0y*ml
    x13 = sin_beta_0*x12
    x14 = (3/2)*x1
    x15 = je*x6
    x16 = a*x15
    x17 = cos_beta_0*x9
    x18 = x1*x17
    x19 = cos_alpha_0*x12
    x20 = x17*x4
    x21 = cos_beta_0*cos_beta_0
    x22 = x16*x21
    x23 = je*ml*x9
    x24 = sin_beta_0*x14*x23
    x25 = x23*x5
    x26 = c*c
    x27 = je*je
    x28 = sin_beta_0*x27
    x29 = a*a
    x30 = cos_beta_0*x10
    x31 = x3*x6
    x32 = (3/2)*x6
    x33 = x15*x4
    x34 = k*k
    x35 = cos_alpha_0*x34
    x36 = sin_alpha_0*x33*x35
    x37 = b*b
    x38 = x15*x30
    x39 = cos_alpha_0*cos_alpha_0
    x40 = b*k
    x41 = x1*x15*x40
    x42 = 4*x21
    x43 = sin_alpha_0*x1
    x44 = x33*x39*x40
    return (je*((1/2)*a*je*x1*x6 + (1/2)*a*je*x4*x6 + a0x*cos_beta_0*ml*sin_alpha_0*x1*x9 + a0x*cos_beta_0*ml*sin_alpha_0*x4*x9 + (3/2)*c*je*sin_beta_0*x1*x6 + (1/2)*c*je*sin_beta_0*x4*x6 + 3*cos_beta_0*sin_beta_0*x1*x27*x29*x9 + (1/2)*cos_beta_0*sin_beta_0*x1 + cos_beta_0*sin_beta_0*x27*x29*x4*x9 + (1/2)*cos_beta_0*sin_beta_0*x4 - (a0z*x24 + a0z*x25 + cos_beta_0*x14*x16 + (1/2)*cos_beta_0*x16*x4 + g*x24 + g*x25 + sin_alpha_0*x11*x13 + x1*x22 + x11*x8 + x18*x19 + 3*x18*x26*x28 + x19*x20 + x20*x26*x28 + x22*x4 + x3 + x5))/(x0 - c*je), x27*x6*(6*a*cos_beta_0*d*je*sin_beta_0*x1*x6 + 2*a*cos_beta_0*d*je*sin_beta_0*x4*x6 + a0x*alphadot_0*betadot_0*cos_beta_0*ml*sin_alpha_0*x6 + 8*alphadot_0*b*betadot_0*cos_alpha_0*cos_beta_0*je*k*sin_alpha_0*sin_beta_0*x6 + 2*alphadot_0*betadot_0*cos_beta_0*je*sin_beta_0*x34*x6 + 4*alphadot_0*betadot_0*cos_beta_0*je*sin_beta_0*x37*x39*x6 + 8*b*je*k*x1*x21*x39*x6 + 3*b*je*k*x1*x6 + 4*b*je*k*x21*x4*x6 + b*je*k*x4*x6 + 4*cos_alpha_0*je*sin_alpha_0*x1*x21*x34*x6 + 3*cos_alpha_0*je*sin_alpha_0*x1*x37*x6 + 4*cos_alpha_0*je*sin_alpha_0*x21*x37*x4*x6 + cos_alpha_0*je*sin_alpha_0*x37*x4*x6 + (3/2)*d*x1 + (1/2)*d*x4 - (cos_alpha_0*x15*x37*x42*x43 + 3*d*x1*x21 + d*x21*x4 + sin_alpha_0*x12*x31 + sin_alpha_0*x13*x32*x4 + 4*sin_beta_0*x34*x38*x39 + 2*sin_beta_0*x37*x38 + 3*x15*x35*x43 + x19*x30*x6 + 8*x21*x44 + x31*x7 + x32*x4*x8 + x36*x42 + x36 + 6*x39*x41 + x41*x42 + 2*x44))/(B1 - x0),)


def printed_drift_numeric(m, a, b, c, d, k, je, H, ml, g, a0x, a0y, a0z, alpha_0, beta_0, alphadot_0, betadot_0):  # noqa: PLR0913
    """The printed numerical drift formulas of the example; arguments: SYMBOLS."""
    sin_alpha_0 = m.sin(alpha_0)
    cos_alpha_0 = m.cos(alpha_0)
    sin_beta_0 = m.sin(beta_0)
    cos_beta_0 = m.cos(beta_0)
    tan_beta_0 = m.tan(beta_0)
    x0 = alphadot_0*alphadot_0
    x1 = betadot_0*betadot_0
    x2 = a0y*cos_alpha_0
    x3 = tan_beta_0*x0
    x4 = tan_beta_0*x1
    x5 = a0x*cos_alpha_0
    x6 = 8.0e-12*alphadot_0*betadot_0
    x7 = tan_beta_0*x6
    x8 = a0y*sin_alpha_0
    x9 = 1.0/cos_beta_0
    x10 = 4.0e-12*x3
    x11 = 1.2e-11*x4
    return (8.0e-12*a0x*sin_alpha_0*x0 + 8.0e-12*a0x*sin_alpha_0*x1 + 0.000138*sin_beta_0*x0 + 0.000138*sin_beta_0*x1 + 0.000136998868565*tan_beta_0*x0 + 0.000136999622855*tan_beta_0*x1 - (1.2006e-10*a0z*x3 + 4.002e-11*a0z*x4 + 8.0e-12*x0*x2 + 7.83e-11*x0 + 8.0e-12*x1*x2 + 2.61e-11*x1 + x5*x7 + x7*x8), 9.0e-13*cos_beta_0*x0 + 3.0e-13*cos_beta_0*x1 + x10*x5 + x10*x8 + x11*x5 + x11*x8 + x2*x6 - (a0x*sin_alpha_0*x6 + 4.5e-13*x0*x9 + 1.5e-13*x1*x9),)


def vibration_jacobian(m, alpha, beta, alpha_dot, beta_dot, w0x, w0y, w0z, dw0x, dw0y, dw0z, a0x, a0y, a0z, Je, H, ml, g):  # noqa: PLR0913
    """df/d(y, p) (4x13, row by row); arguments: codegen.JACOBIAN_ARGUMENTS."""
    sin_alpha = m.sin(alpha)
    cos_alpha = m.cos(alpha)
    sin_beta = m.sin(beta)
    cos_beta = m.cos(beta)
    x0 = 1.0/cos_beta
    x1 = cos_alpha*w0y - sin_alpha*w0x
    x2 = 1.0/Je
    x3 = H*x2
    x4 = cos_alpha*w0x + sin_alpha*w0y
    x5 = 2*beta_dot
    x6 = x4 + x5
    x7 = cos_beta*x6
    x8 = alpha_dot + w0z
    x9 = cos_beta - sin_beta
    x10 = x8*x9
    x11 = x1 + x8
    x12 = cos_beta*x11
    x13 = x12 - x10
    x14 = a0x*sin_alpha - a0y*cos_alpha
    x15 = ml*x2
    x16 = 1.0/(cos_beta*cos_beta)
    x17 = ml*(a0x*cos_alpha + a0y*sin_alpha)
    x18 = x17*x2
    x19 = cos_beta + sin_beta
    x20 = sin_beta*x11
    x21 = x20 - x19*x8
    x22 = alpha_dot*x4 + dw0x*sin_alpha - cos_alpha*dw0y
    x23 = x22 - x0*x18
    x24 = sin_beta*x0
    x25 = alpha_dot*sin_beta
    x26 = sin_beta*x15
    x27 = x16*x26
    x28 = x12 - x1*x19
    x29 = cos_beta*x28
    x30 = sin_beta*x13
    x31 = x1*x9 + x20
    x32 = cos_beta*x13 + sin_beta*x28 - H*cos_beta*x2
    x33 = alpha_dot + sin_beta*x3 + x29 - x30
    x34 = cos_beta*x15
    return (0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, -x0*(sin_beta*(alpha_dot*x1 + cos_alpha*dw0x + dw0y*sin_alpha + x0*x14*x15) + x1*x3 + x4*x7 - x1*x13), -x0*(cos_beta*x23 + x21*x6 + x24*(sin_beta*x23 + x3*(beta_dot + x4) - x13*x6) - (sin_beta*sin_beta)*x16*x18), x24*x5, -x0*(2*x10 + x3 - 2*x12), -x0*(cos_alpha*x25 + cos_alpha*x3 + sin_alpha*x7 - cos_alpha*x13), -x0*(sin_alpha*x25 + sin_alpha*x3 - (cos_alpha*x7 + sin_alpha*x13)), x24*x6, -sin_alpha*x24, cos_alpha*x24, -1, cos_alpha*x27, sin_alpha*x27, 0, x2*(H*sin_beta*x4 + cos_beta*x17) + x22 + x29*x4 - x30*x4, x13*x31 + x21*x28 - x2*(H*x31 + ml*(a0z*cos_beta + cos_beta*g + sin_beta*x14)), -(x1 + x32), 0, sin_alpha*x33, -cos_alpha*x33, -x32, -cos_alpha, -sin_alpha, 0, sin_alpha*x34, -cos_alpha*x34, -x26,)
