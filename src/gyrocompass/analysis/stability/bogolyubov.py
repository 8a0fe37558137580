"""Boundaries of dynamic instability by averaging (Krylov–Bogolyubov, Bogolyubov's
second theorem) for a linear system with a small periodic part.

The system is

.. math::

    \\dot x = \\bigl(A_0 + \\varepsilon A_1(t)\\bigr)x, \\qquad
    A_1(t) = \\sum_m A_1^{(m)} e^{i m\\nu t}, \\quad A_1^{(-m)} = \\overline{A_1^{(m)}},

with :math:`A_0` diagonalisable and its eigenvalues :math:`\\lambda_j = i\\Omega_j` on
the imaginary axis (a conservative system at a stable position).  In the modal
coordinates :math:`x = Vz` of :math:`A_0` the periodic part is
:math:`B(t) = V^{-1}A_1(t)V`, with the Fourier components :math:`B^{(m)}`.

A *resonance* is a pair of modal coordinates :math:`(j, l)` and a harmonic :math:`m > 0`
with :math:`\\Omega_j - \\Omega_l \\approx m\\nu`: the principal resonance of a mode
(:math:`\\lambda_l = \\bar\\lambda_j`, :math:`\\nu \\approx 2\\omega/m`), the combination
resonances of two modes (:math:`\\nu \\approx (\\omega_i \\pm \\omega_k)/m`).  In the
frame turning with the two coordinates, :math:`z_j = u_j e^{i(\\Omega_j - \\sigma/2)t}`,
:math:`z_l = u_l e^{i(\\Omega_l + \\sigma/2)t}` with the detuning
:math:`\\sigma = \\Omega_j - \\Omega_l - m\\nu`, the averaged equations are

.. math::

    \\dot u = \\begin{pmatrix} i\\sigma/2 + D_{jj} & P_{jl} \\\\
                              P_{lj} & -i\\sigma/2 + D_{ll} \\end{pmatrix} u,

to first order :math:`D_{jj} = \\varepsilon B^{(0)}_{jj}`,
:math:`P_{jl} = \\varepsilon B^{(m)}_{jl}`, :math:`P_{lj} = \\varepsilon B^{(-m)}_{lj}`.
The second approximation adds the products of two non-resonant terms whose
frequencies cancel (the near-identity change of variables
:math:`u = (I + \\varepsilon W)v`, :math:`\\dot W = ` the non-resonant part):

.. math::

    S_{ab} = \\sum_{r}\\sum_{m_2} \\frac{B^{(m_{ab} - m_2)}_{ar} B^{(m_2)}_{rb}}
        {i m_2\\nu + \\lambda_b - \\lambda_r},

over the non-resonant terms :math:`(r, b, m_2)`, with :math:`m_{jj} = m_{ll} = 0`,
:math:`m_{jl} = m`, :math:`m_{lj} = -m`.  The exponents of the averaged system are

.. math::

    \\mu = \\tfrac12(D_{jj} + D_{ll}) \\pm
        \\sqrt{\\tfrac14\\bigl(i\\sigma + D_{jj} - D_{ll}\\bigr)^2 + P_{jl}P_{lj}},

and for a conservative system (imaginary :math:`D`, real :math:`P_{jl}P_{lj}`) the
coordinates grow where :math:`(\\sigma + \\delta)^2 < 4\\,P_{jl}P_{lj}`,
:math:`\\delta = \\operatorname{Im}(D_{jj} - D_{ll})`: a tongue about
:math:`m\\nu = \\Omega_j - \\Omega_l + \\delta` of full width
:math:`4\\sqrt{P_{jl}P_{lj}}/m` in :math:`\\nu`, with the growth rate
:math:`\\operatorname{Re}\\mu` inside, largest (:math:`\\sqrt{P_{jl}P_{lj}}`) at its
centre.  Where :math:`P_{jl}P_{lj} < 0` (a difference resonance of modes of the same
sign of energy) there is no tongue.  The product is independent of how the
eigenvectors are scaled.

The coefficients may carry a part of order :math:`\\varepsilon^2` too,
:math:`\\dot x = (A_0 + \\varepsilon A_1(t) + \\varepsilon^2 A_2(t))x` (the variational
equations about a forced periodic motion, whose second-order response modulates them):
its resonant Fourier components add :math:`\\varepsilon^2 B_2^{(0)}` to :math:`D` and
:math:`\\varepsilon^2 B_2^{(\\pm m)}` to :math:`P` in the second approximation.

:math:`A_0` may also have a block of modes that take no part in the resonances, e.g. the
double zero eigenvalue of the neutral azimuth on a laboratory base (a Jordan block, which
has no eigenvector basis).  Only the resonant modes are then diagonalised; the others
keep their block :math:`A_C` in a basis of their invariant subspace, and their terms of
the second approximation are :math:`B_{aC}(im_2\\nu + \\lambda_b - A_C)^{-1}B_{Cb}`.

When the periodic part depends on the frequency (a base vibration whose forced response
enters the coefficients), :math:`A_1^{(m)}` is a function of :math:`\\nu` and the
boundaries are the roots of :math:`4P_{jl}P_{lj} - (\\sigma + \\delta)^2` in
:math:`\\nu`, found by bracketing from the centre.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from gyrocompass.model import InputError

#: Harmonics of the periodic part, per unit ε: ``{m: A1^(m)}`` for ``m >= 0`` (the
#: negative ones are the complex conjugates), as a function of the excitation frequency.
Harmonics = Callable[[float], Mapping[int, NDArray[np.complex128]]]
ResonanceKind = Literal["principal", "combination (sum)", "combination (difference)"]

# Eigenvalues whose real part exceeds this fraction of their size are not on the
# imaginary axis: the averaging formulas for a conservative system do not apply.
_IMAGINARY_AXIS = 1e-7


@dataclass(frozen=True, eq=False)
class ModalBasis:
    """Eigen-decomposition :math:`A_0 = V\\operatorname{diag}(\\Lambda, A_C)V^{-1}`.

    Attributes
    ----------
    eigenvalues
        :math:`\\lambda_j = i\\Omega_j` of the modes, 1/s.
    vectors, inverse
        :math:`V` (the modes' eigenvectors as its first columns, then a basis of the
        neutral block's invariant subspace) and :math:`V^{-1}`.
    labels
        A name for each eigenvalue (``"nutation+"``, ``"slow-"``, …).
    block
        :math:`A_C`, the neutral block in that basis (empty without one).
    """

    eigenvalues: NDArray[np.complex128]
    vectors: NDArray[np.complex128]
    inverse: NDArray[np.complex128]
    labels: tuple[str, ...]
    block: NDArray[np.complex128]

    @classmethod
    def of(
        cls, a0: ArrayLike, mode_names: Sequence[str] | None = None, *, neutral: int = 0
    ) -> ModalBasis:
        """Diagonalise ``a0``; modes (conjugate pairs) are named by ``mode_names`` in
        decreasing order of frequency (default ``mode0``, ``mode1``, …).  The ``neutral``
        eigenvalues smallest in size (an even number) are kept as a block, not
        diagonalised."""
        a = np.asarray(a0, dtype=float)
        if a.ndim != 2 or a.shape[0] != a.shape[1] or a.shape[0] % 2:
            raise InputError(f"a0 must be a square matrix of even size; got shape {a.shape}")
        if not (isinstance(neutral, int) and 0 <= neutral < len(a) and neutral % 2 == 0):
            raise InputError(
                f"neutral must be an even number of eigenvalues below {len(a)}; got {neutral!r}"
            )
        lam, vec = np.linalg.eig(a)
        order = np.lexsort((-lam.imag, -np.abs(lam)))
        kept = len(a) - neutral
        lam, vec = lam[order][:kept], vec[:, order][:, :kept]
        scale = float(np.max(np.abs(lam)))
        if np.any(np.abs(lam.real) > _IMAGINARY_AXIS * max(scale, 1e-300)) or np.any(
            np.abs(lam.imag) <= 0.0
        ):
            raise InputError(
                "a0 must have distinct nonzero imaginary eigenvalues (a stable conservative "
                f"position) for averaging; got {', '.join(f'{z:.4g}' for z in lam)}"
            )
        n_modes = len(lam) // 2
        names = list(mode_names or [f"mode{i}" for i in range(n_modes)])
        if len(names) != n_modes:
            raise InputError(f"mode_names must name {n_modes} modes; got {len(names)}")
        labels = tuple(f"{names[i // 2]}{'+' if i % 2 == 0 else '-'}" for i in range(len(lam)))
        if neutral:
            # The other eigenvalues' invariant subspace is the range of the product of
            # (A0 - lambda I) over the modes' eigenvalues, which annihilates the modes.
            prod = np.eye(len(a), dtype=complex)
            for z in lam:
                prod = prod @ (a - z * np.eye(len(a))) / scale
            u = np.linalg.svd(prod.real)[0][:, :neutral]
            vec = np.hstack([vec, u])
        inverse = np.linalg.inv(vec)
        block = (inverse @ a @ vec)[kept:, kept:]
        return cls(lam.astype(complex), vec.astype(complex), inverse, labels, block.astype(complex))

    def frequency(self, index: int) -> float:
        """:math:`\\Omega_j = \\operatorname{Im}\\lambda_j`."""
        return float(self.eigenvalues[index].imag)

    def modal(self, matrix: NDArray[np.complex128]) -> NDArray[np.complex128]:
        """:math:`V^{-1} M V`."""
        return self.inverse @ np.asarray(matrix, dtype=complex) @ self.vectors


def _modal_harmonics(
    basis: ModalBasis, harmonics: Mapping[int, NDArray[np.complex128]]
) -> dict[int, NDArray[np.complex128]]:
    out: dict[int, NDArray[np.complex128]] = {}
    for m, mat in harmonics.items():
        if m < 0:
            raise InputError(f"harmonics are given for m >= 0 only; got m = {m}")
        b = basis.modal(mat)
        out[m] = b
        if m > 0:
            out[-m] = basis.modal(np.conj(np.asarray(mat, dtype=complex)))
    return out


@dataclass(frozen=True)
class AveragedCoefficients:
    """The averaged two-coordinate system of one resonance at one (ν, ε).

    Attributes
    ----------
    detuning
        :math:`\\sigma = \\Omega_j - \\Omega_l - m\\nu`, rad/s.
    d_jj, d_ll, p_jl, p_lj
        :math:`D_{jj}, D_{ll}, P_{jl}, P_{lj}` (1/s), to the order asked.
    exponents
        The two exponents :math:`\\mu` of the averaged system, 1/s.
    """

    detuning: float
    d_jj: complex
    d_ll: complex
    p_jl: complex
    p_lj: complex
    exponents: tuple[complex, complex]

    @property
    def growth_rate(self) -> float:
        """:math:`\\max\\operatorname{Re}\\mu`, 1/s (the largest Floquet exponent's real
        part, to the order of the averaging)."""
        return max(z.real for z in self.exponents)

    @property
    def coupling(self) -> float:
        """:math:`\\operatorname{Re}(P_{jl}P_{lj})`, 1/s²: positive where a tongue opens."""
        return (self.p_jl * self.p_lj).real

    @property
    def shift(self) -> float:
        """:math:`\\delta = \\operatorname{Im}(D_{jj} - D_{ll})`, rad/s."""
        return (self.d_jj - self.d_ll).imag

    @property
    def margin(self) -> float:
        """:math:`4P_{jl}P_{lj} - (\\sigma + \\delta)^2`: positive inside the tongue."""
        return 4.0 * self.coupling - (self.detuning + self.shift) ** 2


@dataclass(frozen=True)
class Tongue:
    """One instability region in frequency at a given amplitude.

    Attributes
    ----------
    amplitude
        :math:`\\varepsilon`.
    lower, upper
        Boundary frequencies :math:`\\nu_-(\\varepsilon) < \\nu_+(\\varepsilon)`, rad/s.
    centre
        Where the averaged growth rate is largest, rad/s.
    growth_rate
        That largest growth rate, 1/s.
    """

    amplitude: float
    lower: float
    upper: float
    centre: float
    growth_rate: float

    @property
    def width(self) -> float:
        """:math:`\\nu_+ - \\nu_-`, rad/s."""
        return self.upper - self.lower


@dataclass(frozen=True, eq=False)
class Resonance:
    """One resonance :math:`\\Omega_j - \\Omega_l \\approx m\\nu` of a periodic system.

    Attributes
    ----------
    kind
        ``"principal"``, ``"combination (sum)"`` or ``"combination (difference)"``.
    modes
        The labels of :math:`\\lambda_j` and :math:`\\lambda_l`.
    j, l
        Their indices in the modal basis.
    harmonic
        :math:`m` (the paper's :math:`n`: :math:`\\nu \\approx (\\Omega_j - \\Omega_l)/n`).
    frequency
        :math:`(\\Omega_j - \\Omega_l)/m`, rad/s: where the tongue grows from.
    basis
        The modal basis of :math:`A_0`.
    harmonics
        :math:`A_1^{(m)}(\\nu)` per unit :math:`\\varepsilon`.
    max_order
        The highest order of averaging the harmonics support: 2 when :math:`A_1` (with
        ``second``) is the whole periodic part to order :math:`\\varepsilon^2`, 1 when
        terms of order :math:`\\varepsilon^2` in the coefficients are missing.
    second
        :math:`A_2^{(m)}(\\nu)` per unit :math:`\\varepsilon^2` (``m >= 0``), the
        coefficients' part of second order; ``None`` where there is none.
    """

    kind: ResonanceKind
    modes: tuple[str, str]
    j: int
    l: int
    harmonic: int
    frequency: float
    basis: ModalBasis
    harmonics: Harmonics
    max_order: int = 2
    second: Harmonics | None = None

    @property
    def label(self) -> str:
        n = "" if self.harmonic == 1 else f"/{self.harmonic}"
        a, b = (s.rstrip("+-") for s in self.modes)
        if self.kind == "principal":
            return f"principal 2ω[{a}]{n}"
        sign = "+" if self.kind == "combination (sum)" else "−"
        return f"combination (ω[{a}] {sign} ω[{b}]){n}"

    def coefficients(self, nu: float, amplitude: float, order: int = 1) -> AveragedCoefficients:
        """The averaged system at excitation frequency ``nu`` and amplitude ε, to first
        (``order=1``) or second (``order=2``) order in ε."""
        if order not in (1, 2):
            raise InputError(f"order must be 1 or 2; got {order}")
        if order > self.max_order:
            raise InputError(
                f"order {order} needs the coefficients to order ε^{order}; this periodic "
                f"system has them to order ε^{self.max_order} only"
            )
        lam = self.basis.eigenvalues
        b = _modal_harmonics(self.basis, self.harmonics(nu))
        j, l, m = self.j, self.l, self.harmonic
        eps = amplitude
        n = len(self.basis.vectors)
        zero = np.zeros((n, n), dtype=complex)
        d = {a: eps * b.get(0, zero)[a, a] for a in (j, l)}
        p_jl = eps * b.get(m, zero)[j, l]
        p_lj = eps * b.get(-m, zero)[l, j]
        if order == 2:
            s = _second_order(self.basis, b, nu, j, l, m)
            if self.second is not None:
                b2 = _modal_harmonics(self.basis, self.second(nu))
                for a, c, mm in ((j, j, 0), (l, l, 0), (j, l, m), (l, j, -m)):
                    s[(a, c)] += b2.get(mm, zero)[a, c]
            d = {a: d[a] + eps**2 * s[(a, a)] for a in (j, l)}
            p_jl += eps**2 * s[(j, l)]
            p_lj += eps**2 * s[(l, j)]
        sigma = float(lam[j].imag - lam[l].imag - m * nu)
        half = 0.5 * (d[j] + d[l])
        root = np.sqrt(0.25 * (1j * sigma + d[j] - d[l]) ** 2 + p_jl * p_lj + 0j)
        return AveragedCoefficients(
            sigma, complex(d[j]), complex(d[l]), complex(p_jl), complex(p_lj),
            (complex(half + root), complex(half - root)),
        )  # fmt: skip

    def growth_rate(self, nu: float, amplitude: float, order: int = 1) -> float:
        """Largest real part of the averaged exponents, 1/s."""
        return self.coefficients(nu, amplitude, order).growth_rate

    def tongue(self, amplitude: float, order: int = 1) -> Tongue | None:
        """The boundaries :math:`\\nu_\\pm(\\varepsilon)` at amplitude ε, or ``None`` where
        the averaged system is stable at every frequency near the resonance (a
        difference resonance of modes of the same energy sign, or a vanishing
        coupling)."""
        if not (math.isfinite(amplitude) and amplitude > 0.0):
            raise InputError(f"amplitude must be a positive number; got {amplitude!r}")
        m = self.harmonic
        c0 = self.coefficients(self.frequency, amplitude, order)
        if c0.coupling <= 0.0:
            return None
        centre = self.frequency + c0.shift / m
        half = 2.0 * math.sqrt(c0.coupling) / m

        def margin(nu: float) -> float:
            return self.coefficients(nu, amplitude, order).margin

        if margin(centre) <= 0.0:
            return None
        edges = []
        for sign in (-1.0, 1.0):
            step = half
            far = centre + sign * step
            for _ in range(60):
                if margin(far) < 0.0:
                    break
                step *= 2.0
                far = centre + sign * step
            else:
                return None
            lo, hi = sorted((centre, far))
            edges.append(brentq(margin, lo, hi, xtol=1e-15 * abs(centre), rtol=1e-15))
        return Tongue(
            amplitude=amplitude,
            lower=float(edges[0]),
            upper=float(edges[1]),
            centre=centre,
            growth_rate=self.growth_rate(centre, amplitude, order),
        )


def _second_order(
    basis: ModalBasis,
    b: Mapping[int, NDArray[np.complex128]],
    nu: float,
    j: int,
    l: int,
    m: int,
) -> dict[tuple[int, int], complex]:
    """:math:`S_{ab}` for :math:`a, b \\in \\{j, l\\}` (see the module notes)."""
    lam = basis.eigenvalues
    resonant = {(j, j, 0), (l, l, 0), (j, l, m), (l, j, -m)}
    target = {(j, j): 0, (l, l): 0, (j, l): m, (l, j): -m}
    n = len(lam)
    eye = np.eye(len(basis.block))
    out: dict[tuple[int, int], complex] = {}
    for (a, c), m_ab in target.items():
        total = 0j
        for m2, b2 in b.items():
            if (m_ab - m2) not in b:
                continue
            for r in range(n):
                if (r, c, m2) in resonant:
                    continue
                den = 1j * m2 * nu + lam[c] - lam[r]
                total += b[m_ab - m2][a, r] * b2[r, c] / den
            if len(eye):
                w = np.linalg.solve((1j * m2 * nu + lam[c]) * eye - basis.block, b2[n:, c])
                total += complex(b[m_ab - m2][a, n:] @ w)
        out[(a, c)] = complex(total)
    return out


def resonances(
    a0: ArrayLike,
    harmonics: Harmonics,
    *,
    mode_names: Sequence[str] | None = None,
    max_harmonic: int = 2,
    max_order: int = 2,
    second: Harmonics | None = None,
    neutral: int = 0,
) -> tuple[Resonance, ...]:
    """Every resonance of :math:`\\dot x = (A_0 + \\varepsilon A_1(t))x` up to the
    harmonic ``max_harmonic``, one per pair of modal coordinates up to complex
    conjugation, in decreasing order of frequency.

    Parameters
    ----------
    a0
        :math:`A_0`, real, with imaginary eigenvalues.
    harmonics
        :math:`\\nu \\mapsto \\{m: A_1^{(m)}\\}` per unit ε (``m >= 0``).
    mode_names
        Names of the modes, highest frequency first.
    max_harmonic
        Largest :math:`m` (the paper's :math:`n`) listed.
    max_order, second
        See :class:`Resonance`.
    neutral
        How many eigenvalues of :math:`A_0`, the smallest, form a block that takes no
        part in the resonances (see :meth:`ModalBasis.of`).

    Returns
    -------
    tuple of Resonance
    """
    if not (isinstance(max_harmonic, int) and max_harmonic >= 1):
        raise InputError(f"max_harmonic must be an integer >= 1; got {max_harmonic!r}")
    basis = ModalBasis.of(a0, mode_names, neutral=neutral)
    lam = basis.eigenvalues
    # Conjugation maps the pair (j, l) to (conj l, conj j): index k and k^1 are a pair.
    seen: set[tuple[int, int]] = set()
    out: list[Resonance] = []
    for j in range(len(lam)):
        for l in range(len(lam)):
            split = lam[j].imag - lam[l].imag
            if split <= 0.0 or (j, l) in seen:
                continue
            seen.update({(j, l), (l ^ 1, j ^ 1)})
            if l == j ^ 1:
                kind: ResonanceKind = "principal"
            elif lam[j].imag * lam[l].imag < 0.0:
                kind = "combination (sum)"
            else:
                kind = "combination (difference)"
            for mh in range(1, max_harmonic + 1):
                out.append(
                    Resonance(
                        kind, (basis.labels[j], basis.labels[l]), j, l, mh,
                        float(split / mh), basis, harmonics, max_order, second,
                    )
                )  # fmt: skip
    out.sort(key=lambda r: -r.frequency)
    return tuple(out)
