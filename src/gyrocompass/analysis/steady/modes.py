"""Small oscillations about the steady position: nutation and the north-seeking mode."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.steady.equilibrium import Equilibrium, equilibrium
from gyrocompass.analysis.steady.linearise import Conditions, settled_liquid, state_matrix
from gyrocompass.model import Scenario


@dataclass(frozen=True, eq=False)
class Modes:
    """Eigen-analysis of the equations linearised at the equilibrium.

    Attributes
    ----------
    equilibrium
        The steady position linearised about.
    state_matrix
        :math:`A = \\partial f/\\partial y` (4×4) for :math:`y = (\\alpha, \\beta,
        \\dot\\alpha, \\dot\\beta)`, exact (automatic differentiation of the generated
        equations); 5×5 with a liquid ballistic, whose imbalance is the fifth state.
    eigenvalues
        The four eigenvalues of :math:`A`, 1/s: the nutation pair first, then the slow
        pair, each with the positive imaginary part first; with a liquid ballistic a
        fifth, the liquid's (real) root.
    characteristic_polynomial
        Coefficients :math:`(1, c_1, c_2, c_3, c_4)` of
        :math:`\\det(\\lambda I - A) = \\lambda^4 + c_1\\lambda^3 + c_2\\lambda^2
        + c_3\\lambda + c_4`, from the entries of :math:`A` (not from the eigenvalues);
        six coefficients with a liquid ballistic.
    nutation_angular_frequency, nutation_frequency
        :math:`|\\operatorname{Im}\\lambda|` of the nutation pair, rad/s, and in Hz.
    slow_angular_frequency
        :math:`|\\operatorname{Im}\\lambda|` of the slow (north-seeking) pair, rad/s; 0 if
        that pair is real (the position is then unstable or neutral).
    slow_period
        :math:`2\\pi/\\omega_s`, s (``math.inf`` when :math:`\\omega_s = 0`).
    nutation_growth, slow_growth
        Largest real part in each pair, 1/s: positive grows, negative decays.  Without
        damping the model is conservative, so they are zero to rounding when the position
        is stable; the instrument's damping (:class:`~gyrocompass.model.Damping`) makes
        them negative.
    stable
        True if no eigenvalue has a real part above the rounding level of :math:`A`.
    """

    equilibrium: Equilibrium
    state_matrix: NDArray[np.float64]
    eigenvalues: tuple[complex, ...]
    characteristic_polynomial: tuple[float, ...]
    nutation_angular_frequency: float
    nutation_frequency: float
    slow_angular_frequency: float
    slow_period: float
    nutation_growth: float
    slow_growth: float
    stable: bool

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for JSON (``slow_period_s`` is null when there is no slow
        oscillation)."""
        period = self.slow_period if math.isfinite(self.slow_period) else None
        return {
            "nutation_rad_s": self.nutation_angular_frequency,
            "nutation_hz": self.nutation_frequency,
            "slow_rad_s": self.slow_angular_frequency,
            "slow_period_s": period,
            "slow_period_min": None if period is None else period / 60.0,
            "nutation_growth_1_s": self.nutation_growth,
            "slow_growth_1_s": self.slow_growth,
            "stable": self.stable,
            "eigenvalues": [[lam.real, lam.imag] for lam in self.eigenvalues],
            "characteristic_polynomial": list(self.characteristic_polynomial),
            "equilibrium": self.equilibrium.to_dict(),
        }


def characteristic_polynomial(a: NDArray[np.float64]) -> tuple[float, ...]:
    """Coefficients of :math:`\\det(\\lambda I - A)` for the state matrix of a 2-DOF system
    (and, for the 5×5 matrix of an instrument with a liquid ballistic, by the
    Faddeev–LeVerrier recursion :math:`M_k = AM_{k-1} + c_{k-1}I`,
    :math:`c_k = -\\operatorname{tr}(AM_k)/k`, again from the entries).

    Notes
    -----
    With :math:`A = \\begin{pmatrix}0 & I\\\\ K & D\\end{pmatrix}`,
    :math:`\\det(\\lambda I - A) = \\det(\\lambda^2 I - \\lambda D - K)`, i.e.

    .. math::

        \\lambda^4 - (d_{11}+d_{22})\\lambda^3
        + (d_{11}d_{22} - d_{12}d_{21} - k_{11} - k_{22})\\lambda^2
        + (d_{11}k_{22} + d_{22}k_{11} - d_{12}k_{21} - d_{21}k_{12})\\lambda
        + (k_{11}k_{22} - k_{12}k_{21}).
    """
    if len(a) != 4:
        return _faddeev_leverrier(a)
    k, d = a[2:, :2], a[2:, 2:]
    return (
        1.0,
        float(-(d[0, 0] + d[1, 1])),
        float(d[0, 0] * d[1, 1] - d[0, 1] * d[1, 0] - k[0, 0] - k[1, 1]),
        float(d[0, 0] * k[1, 1] + d[1, 1] * k[0, 0] - d[0, 1] * k[1, 0] - d[1, 0] * k[0, 1]),
        float(k[0, 0] * k[1, 1] - k[0, 1] * k[1, 0]),
    )


def _faddeev_leverrier(a: NDArray[np.float64]) -> tuple[float, ...]:
    n = len(a)
    coefficients = [1.0]
    m = np.zeros_like(a)
    for k in range(1, n + 1):
        m = a @ m + coefficients[-1] * np.eye(n)
        coefficients.append(float(-np.trace(a @ m) / k))
    return tuple(coefficients)


def _pair(values: list[complex]) -> tuple[complex, complex]:
    """A pair of eigenvalues ordered positive imaginary part (or larger real part) first."""
    v = sorted(values, key=lambda z: (z.imag, z.real), reverse=True)
    return v[0], v[1]


def modes(scenario: Scenario) -> Modes:
    """Nutation and north-seeking oscillation of the linearised full equations.

    Parameters
    ----------
    scenario
        Instrument, Earth and base motion; linearised about :func:`equilibrium` for the
        conditions at the start of the voyage.

    Returns
    -------
    Modes
        Eigenvalues, frequencies, growth rates and the characteristic polynomial.

    Raises
    ------
    InputError, EquilibriumError
        As :func:`equilibrium`.

    Notes
    -----
    The state matrix is the exact Jacobian of :math:`\\dot y = f(y)` at the equilibrium.
    Its four eigenvalues split by size into the nutation pair (the largest,
    :math:`\\approx \\pm i H/J_e`) and the slow north-seeking pair (the smallest).  When
    :math:`\\mathbf a = 0`, the linearised equations are exactly

    .. math::

        J_e\\cos^2\\beta^*\\,\\ddot\\alpha + (H - 2J_eP)\\cos\\beta^*\\,\\dot\\beta
            + \\omega_h\\cos\\beta^*(H - J_eP)\\,\\Delta\\alpha = 0,

        J_e\\ddot\\beta - (H - 2J_eP)\\cos\\beta^*\\,\\dot\\alpha
            + [HP + m l g\\cos\\beta^* - J_e(P^2 - \\Omega_z^2)]\\,\\Delta\\beta = 0,

    with :math:`P = \\omega_{0z}\\sin\\beta^* + \\omega_h\\cos\\beta^*` and
    :math:`\\Omega_z = \\omega_{0z}\\cos\\beta^* - \\omega_h\\sin\\beta^*` the frame's
    rates about :math:`y_1` and :math:`z_1`.  To leading order in :math:`J_e\\omega/H`,

    .. math::

        \\omega_n \\approx H/J_e - 2P, \\qquad
        \\omega_s^2 \\approx \\frac{\\omega_h}{H}\\,(m l g + H\\omega_h
            + H\\omega_{0z}\\tan\\beta^*),

    so the classical :math:`\\omega_s = \\sqrt{m l g\\,\\omega_h/H}` (with
    :math:`\\omega_h = \\omega\\cos\\varphi` at rest) is low by the relative amount
    :math:`\\tfrac12 H\\omega_h/(m l g)` plus :math:`\\tfrac12\\tan^2\\beta^*`.  For a free
    gyroscope (:math:`l = 0`, :math:`\\omega \\to 0`) :math:`\\omega_n = H/J_e` at any
    :math:`\\beta`.  Without damping the model is conservative (Routhian with a
    potential), so the spectrum is symmetric under :math:`\\lambda \\to -\\lambda` and
    the real parts vanish when the position is stable.
    """
    eq = equilibrium(scenario)
    cond = Conditions.of(scenario)
    y = [eq.alpha, eq.beta, 0.0, 0.0]
    if cond.liquid:
        y.append(settled_liquid(cond, y))
    a = state_matrix(cond, y)
    lam = [complex(z) for z in np.linalg.eigvals(a)]
    lam.sort(key=abs, reverse=True)
    # With a liquid ballistic, the slow pair are the two of the three slow roots with
    # the largest imaginary parts (a conjugate pair); the third is the liquid's.
    rest = sorted(lam[2:], key=lambda z: abs(z.imag), reverse=True)
    nut, slow = _pair(lam[:2]), _pair(rest[:2])
    # Real parts below this are rounding of the eigen-solver (backward error ~ eps*|A|).
    noise = 64.0 * np.finfo(float).eps * float(np.linalg.norm(a, 2))
    w_n = abs(nut[0].imag)
    w_s = abs(slow[0].imag)
    return Modes(
        equilibrium=eq,
        state_matrix=a,
        eigenvalues=(nut[0], nut[1], slow[0], slow[1], *rest[2:]),
        characteristic_polynomial=characteristic_polynomial(a),
        nutation_angular_frequency=w_n,
        nutation_frequency=w_n / (2.0 * math.pi),
        slow_angular_frequency=w_s,
        slow_period=2.0 * math.pi / w_s if w_s > 0.0 else math.inf,
        nutation_growth=max(z.real for z in nut),
        slow_growth=max(z.real for z in slow),
        stable=all(z.real <= noise for z in lam),
    )
