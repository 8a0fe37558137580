"""Characteristic polynomials of the successive approximations, (16), (17), (24), and
their roots: closed forms where the structure allows, the companion matrix polished by
Newton's method otherwise, and the classification of each root.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

# ---------------------------------------------------------------------------------------
# Characteristic polynomials and their roots
# ---------------------------------------------------------------------------------------

RootKind = Literal["zero", "real", "imaginary", "complex"]


def classify_root(z: complex, scale: float) -> RootKind:
    """``"zero"``, ``"real"``, ``"imaginary"`` (a pure oscillation) or ``"complex"``.

    ``scale`` is the largest root's modulus: a root below ``1e-12 * scale`` is zero, a
    part below ``1e-9`` of the root's modulus is rounding.
    """
    r = abs(z)
    if r <= 1e-12 * scale:
        return "zero"
    if abs(z.imag) <= 1e-9 * r:
        return "real"
    if abs(z.real) <= 1e-9 * r:
        return "imaginary"
    return "complex"


def _polish(coeffs: Sequence[float], z: complex) -> complex:
    """Newton steps on the polynomial for a root from the companion matrix (recovers the
    small roots to full relative precision)."""
    p = np.poly1d(np.asarray(coeffs, dtype=float))
    dp = p.deriv()
    for _ in range(8):
        f, df = complex(p(z)), complex(dp(z))
        if df == 0:
            break
        step = f / df
        z -= step
        if abs(step) <= 1e-16 * abs(z):
            break
    return z


def polynomial_roots(coeffs: Sequence[float]) -> tuple[complex, ...]:
    """Roots of :math:`\\sum_j c_j\\lambda^{n-j}` (highest power first), computed on a
    rescaled variable and polished by Newton's method; exact zero trailing coefficients
    give exact zero roots."""
    cs = [float(x) for x in coeffs]
    while cs and cs[0] == 0.0:
        cs.pop(0)
    zeros = 0
    while len(cs) > 1 and cs[-1] == 0.0:
        cs.pop()
        zeros += 1
    if len(cs) <= 1:
        return (0j,) * zeros
    n = len(cs) - 1
    # Scale lambda = s*mu so that the leading and trailing terms balance.
    s = abs(cs[-1] / cs[0]) ** (1.0 / n)
    scaled = [cj * s ** (n - j) for j, cj in enumerate(cs)]
    mu = np.roots(scaled)
    found = [_polish(cs, complex(m) * s) for m in mu]
    return (0j,) * zeros + tuple(found)


def _biquadratic_roots(c4: float, c2: float, c0: float) -> tuple[complex, ...]:
    """Closed form for :math:`c_4\\lambda^4 + c_2\\lambda^2 + c_0 = 0`: :math:`\\mu =
    \\lambda^2` from the quadratic, the small root by the cancellation-free formula."""
    disc = c2 * c2 - 4.0 * c4 * c0
    sq = cmath.sqrt(disc)
    # q = -(c2 + sign(c2) sqrt(disc))/2: mu1 = q/c4, mu2 = c0/q.
    sign = 1.0 if c2 >= 0 else -1.0
    q = -0.5 * (c2 + sign * sq)
    mus = [q / c4, (c0 / q) if q != 0 else 0j]
    out: list[complex] = []
    for m in mus:
        r = cmath.sqrt(m)
        out += [r, -r]
    return tuple(out)


def _depressed_cubic_roots(c3: float, c1: float, c0: float) -> tuple[complex, ...]:
    """Closed form for :math:`c_3\\lambda^3 + c_1\\lambda + c_0 = 0` (the paper's (17)
    after its zero root), trigonometric/hyperbolic Cardano without cancellation."""
    p, q = c1 / c3, c0 / c3
    if p > 0:
        t = (
            -2.0
            * math.sqrt(p / 3.0)
            * math.sinh(math.asinh(1.5 * q / p * math.sqrt(3.0 / p)) / 3.0)
        )
    elif p < 0:
        arg = 1.5 * q / p * math.sqrt(-3.0 / p)
        if abs(arg) <= 1.0:
            base = 2.0 * math.sqrt(-p / 3.0)
            phi = math.acos(arg) / 3.0
            return tuple(complex(base * math.cos(phi - 2.0 * math.pi * j / 3.0)) for j in range(3))
        t = (
            -2.0
            * math.copysign(1.0, q)
            * math.sqrt(-p / 3.0)
            * math.cosh(math.acosh(abs(arg)) / 3.0)
        )
    else:
        t = -math.copysign(abs(q) ** (1.0 / 3.0), q)
    # The other two: lambda^2 + t lambda + (t^2 + p) = 0.
    disc = cmath.sqrt(t * t - 4.0 * (t * t + p))
    return (complex(t), (-t + disc) / 2.0, (-t - disc) / 2.0)


@dataclass(frozen=True)
class Characteristic:
    """A characteristic polynomial in :math:`\\lambda` and its roots.

    Attributes
    ----------
    coefficients
        :math:`(c_4, c_3, c_2, c_1, c_0)` of :math:`c_4\\lambda^4 + \\dots + c_0`, highest
        power first (units: N²·m²·s⁴ for :math:`c_4` down to N²·m² for :math:`c_0`).
    roots
        The roots, 1/s: the closed form where the structure allows it, else
        ``numeric_roots``; sorted with the nutation pair first (largest
        :math:`|\\operatorname{Im}\\lambda|`, positive imaginary part first).
    numeric_roots
        The roots by the companion matrix of the rescaled polynomial, polished with
        Newton's method, in the same order.
    closed_form_roots
        The roots in closed form (``None`` when the polynomial has no structure that
        gives one).
    form
        ``"biquadratic"`` (only even powers: the derived (16), (17), (24)),
        ``"zero root and cubic"`` (:math:`c_3 = c_0 = 0`: the paper's printed (17)) or
        ``"general"``.
    kinds
        :func:`classify_root` of each root.
    nutation_frequency
        :math:`\\omega_0 = \\max|\\operatorname{Im}\\lambda|`, rad/s.
    nutation_damping
        :math:`p = -\\operatorname{Re}\\lambda` of that root, 1/s (the paper writes the
        nutation pair as :math:`-p \\pm i\\omega_0`).
    """

    coefficients: tuple[float, ...]
    roots: tuple[complex, ...]
    numeric_roots: tuple[complex, ...]
    closed_form_roots: tuple[complex, ...] | None
    form: str
    kinds: tuple[RootKind, ...]
    nutation_frequency: float
    nutation_damping: float

    @property
    def nutation_frequency_hz(self) -> float:
        """:math:`\\omega_0/2\\pi`, Hz."""
        return self.nutation_frequency / (2.0 * math.pi)

    @property
    def slow_roots(self) -> tuple[complex, ...]:
        """The roots other than the nutation pair (the north-seeking or zero roots)."""
        return self.roots[2:]

    @classmethod
    def of(cls, coeffs: Sequence[float], *, structure: str | None = None) -> Characteristic:
        """The roots of the quartic ``coeffs`` (highest first).

        ``structure="biquadratic"`` asserts (from the symbolic form) that the odd
        coefficients vanish; they are then taken as exactly zero.
        """
        cs = [float(x) for x in coeffs]
        while len(cs) < 5:
            cs.insert(0, 0.0)
        if structure == "biquadratic":
            cs[1] = cs[3] = 0.0
        if cs[1] == 0.0 and cs[3] == 0.0 and cs[0] != 0.0:
            form = "biquadratic"
            closed: tuple[complex, ...] | None = _biquadratic_roots(cs[0], cs[2], cs[4])
        elif cs[4] == 0.0 and cs[1] == 0.0 and cs[0] != 0.0:
            form = "zero root and cubic"
            closed = (0j, *_depressed_cubic_roots(cs[0], cs[2], cs[3]))
        else:
            form = "general"
            closed = None
        numeric = _sort_roots(polynomial_roots(cs))
        if closed is not None:
            closed = _sort_roots(closed)
        roots = numeric if closed is None else closed
        scale = max((abs(z) for z in roots), default=0.0)
        kinds = tuple(classify_root(z, scale) for z in roots)
        nut = roots[0] if roots else 0j
        return cls(
            coefficients=tuple(cs),
            roots=roots,
            numeric_roots=numeric,
            closed_form_roots=closed,
            form=form,
            kinds=kinds,
            nutation_frequency=abs(nut.imag),
            nutation_damping=-nut.real,
        )

    def as_pairs(self) -> list[list[float]]:
        """Roots as ``[[re, im], ...]`` (for JSON)."""
        return [[z.real, z.imag] for z in self.roots]


def _sort_roots(roots: Sequence[complex]) -> tuple[complex, ...]:
    """Nutation pair first (largest :math:`|\\operatorname{Im}|`, positive imaginary part
    first), then by decreasing modulus, then by real part (positive first).

    The modulus is compared to 8 significant digits: the two roots of a pair
    :math:`\\pm r` are equal in modulus but for rounding, which must not decide their
    order (an eigenvalue solver gives a slow root to :math:`\\sim\\epsilon\\omega_0`,
    :math:`10^{-8}` of it in the paper's example).
    """

    def key(z: complex) -> tuple[float, float, float, float]:
        return (-round(abs(z.imag), 9), -round(z.imag, 9), -float(f"{abs(z):.8g}"), -z.real)

    return tuple(sorted(roots, key=key))


def quadratic_eigenvalues(
    mass: NDArray[np.float64], velocity: NDArray[np.float64], stiffness: NDArray[np.float64]
) -> tuple[complex, ...]:
    """Roots of :math:`\\det(M\\lambda^2 + C\\lambda + K) = 0` as the eigenvalues of the
    4×4 state matrix (well conditioned for multi-scale roots)."""
    a_mat = np.zeros((4, 4))
    a_mat[0, 2] = a_mat[1, 3] = 1.0
    minv = np.linalg.inv(mass)
    a_mat[2:, :2] = -minv @ stiffness
    a_mat[2:, 2:] = -minv @ velocity
    return _sort_roots([complex(z) for z in np.linalg.eigvals(a_mat)])


def determinant_coefficients(
    mass: NDArray[np.float64], velocity: NDArray[np.float64], stiffness: NDArray[np.float64]
) -> tuple[float, float, float, float, float]:
    """Coefficients of :math:`\\det(M\\lambda^2 + C\\lambda + K)`, highest power first."""
    m, cm, km = mass, velocity, stiffness
    p = [np.poly1d([m[i, j], cm[i, j], km[i, j]]) for i in range(2) for j in range(2)]
    det = p[0] * p[3] - p[1] * p[2]
    cs = list(det.coeffs)
    while len(cs) < 5:
        cs.insert(0, 0.0)
    return tuple(float(x) for x in cs[-5:])  # type: ignore[return-value]


#: Rounding allowance, in units of the machine epsilon, of a computed root or
#: coefficient relative to its scale (a few tens of operations each).
ROUNDING = 64 * float(np.finfo(float).eps)


def zero_to_rounding(roots: Sequence[complex]) -> tuple[complex, ...]:
    """``roots`` with every real or imaginary part within rounding of zero set to 0.

    Notes
    -----
    An eigenvalue solver, or a root finder on the companion matrix, returns the roots to
    a backward error of order :math:`\\epsilon` times the largest root modulus (the norm
    of the matrix): a part below :data:`ROUNDING` times that (:math:`1.4\\cdot10^{-14}`
    of :math:`\\omega_0`, :math:`5\\cdot10^{-11}` 1/s for the paper's example) is not a
    result.  For display: the values themselves are kept as computed.
    """
    scale = max((abs(z) for z in roots), default=0.0)
    tol = ROUNDING * scale

    def clean(x: float) -> float:
        return 0.0 if abs(x) <= tol else x

    return tuple(complex(clean(z.real), clean(z.imag)) for z in roots)


def coefficients_to_rounding(
    coefficients: Sequence[float], roots: Sequence[complex]
) -> tuple[float, ...]:
    """The coefficients of :math:`\\prod(\\lambda - \\lambda_i)` times the leading one,
    highest power first, with those within rounding of zero set to 0.

    Notes
    -----
    The coefficient of :math:`\\lambda^{n-k}` is :math:`\\pm c_0 e_k(\\lambda_1, \\dots)`,
    the elementary symmetric function of the roots; computed from the entries of a
    matrix it carries a rounding error of order :math:`\\epsilon\\,|c_0|\\,e_k(|\\lambda_1|,
    \\dots)`, the same function of the moduli.  A coefficient below :data:`ROUNDING`
    times that is set to 0 (for the paper's example the odd ones, ~1e-21 and ~1e-13,
    against scales ~7e3).
    """
    moduli = np.abs(np.asarray(roots, dtype=complex))
    scales = np.poly(-moduli) * abs(float(coefficients[0]))  # e_k of the moduli
    return tuple(
        0.0 if abs(c) <= ROUNDING * s else float(c)
        for c, s in zip(coefficients, scales, strict=True)
    )
