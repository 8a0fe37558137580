"""The gyrocompass's equations linearised about its equilibrium on a steady base, in the
state and in the base quantities, and a harmonic excitation of the base as the complex
amplitudes of those quantities: what :mod:`gyrocompass.analysis.stability.vibration`
averages.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.approximation import _kernels
from gyrocompass.analysis.steady.equilibrium import Equilibrium, equilibrium
from gyrocompass.analysis.steady.linearise import Conditions, Dual, DualMath
from gyrocompass.equations import system
from gyrocompass.model import Harmonic, InputError, Oscillation, Scenario

#: The base quantities the excitation moves, in the order of :func:`_derivatives`.
BASE_QUANTITIES = ("w0x", "w0y", "w0z", "dw0x", "dw0y", "dw0z", "a0x", "a0y", "a0z")
#: Names of the two modes, fastest first.
MODE_NAMES = ("nutation", "slow")


@dataclass(frozen=True, eq=False)
class Linearisation:
    """The derivatives of :math:`f(y, p)` at the equilibrium and the steady base.

    Attributes
    ----------
    equilibrium
        :math:`y^* = (\\alpha^*, \\beta^*, 0, 0)`.
    base
        :math:`p^*` (see :data:`BASE_QUANTITIES`).
    a0
        :math:`A_0 = f_y` (4×4).
    f_p
        :math:`f_p` (4×9).
    f_yy, f_yp, f_pp
        :math:`\\partial^2 f_r/\\partial y_a\\partial y_b` as ``[r, a, b]`` (4×4×4),
        :math:`\\partial^2 f_r/\\partial y_a\\partial p_k` (4×4×9),
        :math:`\\partial^2 f_r/\\partial p_k\\partial p_l` (4×9×9).
    """

    equilibrium: Equilibrium
    base: NDArray[np.float64]
    a0: NDArray[np.float64]
    f_p: NDArray[np.float64]
    f_yy: NDArray[np.float64]
    f_yp: NDArray[np.float64]
    f_pp: NDArray[np.float64]

    @classmethod
    def of(cls, scenario: Scenario) -> Linearisation:
        eq = equilibrium(scenario)
        cond = Conditions.of(scenario)
        base = np.array([*cond.rates, 0.0, 0.0, 0.0, *cond.acceleration])
        point = (eq.alpha, eq.beta, 0.0, 0.0, *base)
        eye = np.eye(len(point))
        duals = [Dual(v, eye[i].copy()) for i, v in enumerate(point)]
        # The Jacobian generated ahead of time from the accelerations the integrators
        # run, evaluated at dual numbers: its own derivatives, the second ones, exactly.
        entries = _kernels.jacobian(DualMath)(*duals, cond.je, cond.h, cond.ml, cond.g)
        duals_out = [e if isinstance(e, Dual) else Dual(e, np.zeros(len(point))) for e in entries]
        value = np.array([e.value for e in duals_out]).reshape(4, 13)
        # second[r, i, j] = d2 f_r / dz_i dz_j with z = (y, p).
        second = np.array([e.grad for e in duals_out]).reshape(4, 13, 13)
        return cls(
            equilibrium=eq,
            base=base,
            a0=value[:, :4],
            f_p=value[:, 4:],
            f_yy=second[:, :4, :4],
            f_yp=second[:, :4, 4:],
            f_pp=second[:, 4:, 4:],
        )

    def response(self, nu: float, excitation: NDArray[np.complex128]) -> NDArray[np.complex128]:
        """:math:`\\hat y = (i\\nu I - A_0)^{-1}f_p\\hat p`, per unit ε."""
        out = np.linalg.solve(1j * nu * np.eye(4) - self.a0, self.f_p @ excitation)
        return np.asarray(out, dtype=complex)

    def modulation(
        self, nu: float, excitation: NDArray[np.complex128], *, response: bool = True
    ) -> NDArray[np.complex128]:
        """:math:`\\hat A` (4×4) per unit ε; ``response=False`` keeps the direct term only."""
        a_hat = np.einsum("rak,k->ra", self.f_yp, excitation)
        if response:
            a_hat = a_hat + np.einsum("rab,b->ra", self.f_yy, self.response(nu, excitation))
        return a_hat


def harmonic_excitation(scenario: Scenario, harmonic: Harmonic) -> NDArray[np.complex128]:
    """:math:`\\hat p` of a translational harmonic of the base, per unit amplitude
    (m/s²): :math:`A\\sin(\\nu t + \\psi) = A\\operatorname{Re}(-ie^{i\\psi}e^{i\\nu t})`
    along the ship's axis at the course :math:`K` (surge along the track, sway to
    starboard, heave up), as in :mod:`gyrocompass.equations.system`."""
    k = scenario.base.course
    direction = {
        "surge": (math.sin(k), math.cos(k), 0.0),
        "sway": (math.cos(k), -math.sin(k), 0.0),
        "heave": (0.0, 0.0, 1.0),
    }[harmonic.axis]
    out = np.zeros(len(BASE_QUANTITIES), dtype=complex)
    out[6:9] = -1j * cmath.exp(1j * harmonic.phase) * np.array(direction)
    return out


#: The excitation :math:`\hat p(\nu)` per unit amplitude at excitation frequency ν.
Excitation = Callable[[float], NDArray[np.complex128]]

#: Amplitude (rad) of the small oscillations whose response gives :math:`\hat p` of a
#: rolling, pitching or yawing deck: the map from angle to base quantities is smooth, and
#: a central difference in ±this amplitude leaves an error of its square, 1e-12.
_SMALL_ANGLE = 1e-6
#: Samples per period for the first harmonic of an oscillation's base quantities.
_SAMPLES = 16


def _deck_quantities(scenario: Scenario, t: float) -> NDArray[np.float64]:
    """The base quantities of :data:`BASE_QUANTITIES` the periodic system feeds the
    equations at time ``t`` for a deck that only oscillates (as
    :func:`gyrocompass.equations.system.rhs_periodic`)."""
    base = scenario.base
    layout = system.HarmonicLayout.of_base(base)
    p = system.periodic_parameters(scenario)
    n0 = len(system.PERIODIC_PARAMETERS)
    k = n0 + system.OSCILLATION_PARAMETERS * layout.n_oscillations
    lever = p[k : k + 3] if layout.lever else None
    w, dw, a = system.deck_motion(
        math, t, p[n0 - 2], p[n0 - 1], None, p[4:7], None, p[7:10], p[3], p[n0:], lever, layout
    )
    return np.array([*w, *dw, *a], dtype=float)


def _oscillation_first_harmonic(scenario: Scenario, axis: str, nu: float) -> NDArray[np.complex128]:
    """:math:`\\hat p` per radian of a deck oscillation :math:`A\\sin\\nu t` at ν, by the first
    Fourier coefficient of the base quantities over one period (exact for a trigonometric
    polynomial of degree below half the samples), differenced in ±A."""
    period = 2.0 * math.pi / nu
    times = np.arange(_SAMPLES) * period / _SAMPLES
    out = np.zeros(len(BASE_QUANTITIES), dtype=complex)
    for sign in (1.0, -1.0):
        osc = Oscillation(axis, sign * _SMALL_ANGLE, period)  # type: ignore[arg-type]
        sc = replace(scenario, base=replace(scenario.base, oscillations=(osc,)))
        samples = np.array([_deck_quantities(sc, float(t)) for t in times])
        # p(t) = p* + Re(c e^{i nu t}) + ...: c = (2/N) sum p_k e^{-i nu t_k}.
        coeff = 2.0 / _SAMPLES * (np.exp(-1j * nu * times) @ samples)
        out += sign * coeff
    return np.asarray(out / (2.0 * _SMALL_ANGLE), dtype=complex)


def oscillation_excitation(scenario: Scenario, axis: str) -> Excitation:
    """:math:`\\hat p(\\nu)` per radian of roll, pitch or yaw of the deck,
    :math:`A\\sin\\nu t`, with the scenario's lever arm.

    To first order in the amplitude the base quantities are a polynomial of degree two in
    ν (the attitude itself: gravity's tilt, the Earth rate turned; its rate: the deck's
    rate; its acceleration: the rate derivative, the tangential acceleration of the lever
    arm), so three frequencies fix it.
    """
    samples = [_oscillation_first_harmonic(scenario, axis, nu) for nu in (1.0, 2.0, 3.0)]
    # Newton's divided differences through nu = 1, 2, 3.
    c2 = 0.5 * (samples[2] - 2.0 * samples[1] + samples[0])
    c1 = samples[1] - samples[0] - 3.0 * c2
    c0 = samples[0] - c1 - c2

    def excitation(nu: float) -> NDArray[np.complex128]:
        return c0 + c1 * nu + c2 * nu * nu

    return excitation


def _unit_excitation(scenario: Scenario, axis: str) -> Excitation:
    if axis in ("surge", "sway", "heave"):
        p_hat = harmonic_excitation(scenario, Harmonic(axis, 1.0, 1.0))  # type: ignore[arg-type]
        return lambda nu: p_hat
    if axis in ("roll", "pitch", "yaw"):
        return oscillation_excitation(scenario, axis)
    raise InputError(f"axis must be one of surge, sway, heave, roll, pitch, yaw; got {axis!r}")
