"""The second approximation (eqs. 22–23) as a solution, and the combination frequencies
of its forcing.  The method is described in
:mod:`gyrocompass.analysis.approximation.averaging`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation.averager import generator, generator_rate
from gyrocompass.model import Scenario


@dataclass(frozen=True)
class CombinationFrequency:
    """One exponent :math:`\\mu = \\lambda_i + \\lambda_j` of the forcing of the second
    approximation (products of two first-approximation modes).

    Attributes
    ----------
    label
        Which modes: ``n`` the nutation root :math:`\\lambda_n`, ``n*`` its conjugate,
        ``s1``, ``s2`` the slow roots.
    exponent
        :math:`\\mu`, 1/s.
    """

    label: str
    exponent: complex

    @property
    def angular_frequency(self) -> float:
        """:math:`|\\operatorname{Im}\\mu|`, rad/s."""
        return abs(self.exponent.imag)


@dataclass(frozen=True, eq=False)
class SecondApproximation:
    """The second approximation of a scenario.

    Attributes
    ----------
    first
        The first approximation it is built on.
    characteristic
        (24) as derived: the characteristic polynomial of the operator of (22)–(23),
        which is that of (15), so its roots are those of (16) (of the operator used).
    combination_frequencies
        The exponents of the forcing: the constant part (:math:`\\lambda_n +
        \\bar\\lambda_n`, slow + slow), the nutation harmonic (nutation + slow, resonant:
        secular growth, a shift of the nutation frequency) and :math:`2\\omega_0`.
    """

    first: ap.FirstApproximation
    characteristic: ap.Characteristic
    combination_frequencies: tuple[CombinationFrequency, ...]

    def evaluate(self, t: ArrayLike) -> ap.ApproximateMotion:
        """:math:`q_0 + \\dot q_r t + q_1(t) + q_2(t)` at times ``t``.

        Notes
        -----
        :math:`q_2` is solved exactly: the products :math:`P = x_1\\otimes x_1` obey the
        linear system :math:`\\dot P = (A\\otimes I + I\\otimes A)P`, and
        :math:`\\dot x_2 = Ax_2 + B\\,f(P)`, so :math:`(P, x_2)` is propagated by one
        20×20 generator :math:`G` (no averaging, no truncation of harmonics).  The
        products are those of the homogeneous first approximation (about the precession,
        the response to the ramp of the reference is first order in the torque and its
        products are left out).

        About the precession the coefficients move with the reference
        :math:`q_0 + \\dot q_rt`: :math:`G(t) = G_0 + G_1t`, :math:`G_1 = (\\dot q_r
        \\cdot\\partial_q)G`.  That is kept to first order in :math:`G_1` exactly by
        the constant system :math:`\\dot Z = G_0Z`, :math:`\\dot W = G_0W + Z`
        (:math:`W = tZ`), :math:`\\dot{\\delta Z} = G_0\\delta Z + G_1W`.  It is not of
        higher order: :math:`G_1` is of the order of the torque, like the β drift where
        its large terms cancel, and it changes the mean β drift by a rate that does not
        grow with :math:`t` (1 % at :math:`\\beta_0 = 0.3` in the paper's example).
        """
        tt = ap.times(t)
        fa = self.first
        lin = fa.linearisation
        g0 = generator(lin)
        n = len(g0)
        big = np.zeros((3 * n, 3 * n))
        for k in range(3):
            big[k * n : (k + 1) * n, k * n : (k + 1) * n] = g0
        big[n : 2 * n, :n] = np.eye(n)
        big[2 * n :, n : 2 * n] = generator_rate(fa)
        x0 = fa.initial_state
        z0 = np.zeros(3 * n)
        z0[:16] = np.kron(x0, x0)
        z = ap.propagate(big, z0, tt)
        x2 = z[:, 16:20] + z[:, 2 * n + 16 : 2 * n + 20]
        first = fa.evaluate(tt)
        return ap.ApproximateMotion(
            t=tt,
            alpha=first.alpha + x2[:, 0],
            beta=first.beta + x2[:, 1],
            alpha_rate=first.alpha_rate + x2[:, 2],
            beta_rate=first.beta_rate + x2[:, 3],
        )


def second_approximation(scenario: Scenario, *, corrected: bool = False) -> SecondApproximation:
    """The second approximation (eqs. 22–24) of ``scenario``.

    Parameters
    ----------
    scenario
        Instrument, base motion (frozen at the start) and initial state.
    corrected
        Expand about the steady precession (True) or, as the paper, about rest.
    """
    fa = ap.first_approximation(scenario, corrected=corrected)
    char = fa.operator_characteristic
    roots = char.roots
    labels = ("n", "n*", "s1", "s2")
    combos = []
    for i in range(4):
        for j in range(i, 4):
            combos.append(CombinationFrequency(f"{labels[i]}+{labels[j]}", roots[i] + roots[j]))
    combos.sort(key=lambda cf: (cf.angular_frequency, cf.label))
    return SecondApproximation(first=fa, characteristic=char, combination_frequencies=tuple(combos))
