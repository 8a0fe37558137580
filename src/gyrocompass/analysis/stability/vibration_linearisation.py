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
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.approximation import _kernels
from gyrocompass.analysis.stability.excitation import rest_point
from gyrocompass.analysis.steady.equilibrium import Equilibrium, equilibrium
from gyrocompass.analysis.steady.linearise import Conditions, Dual, DualMath
from gyrocompass.equations import system
from gyrocompass.model import ComputationError, Harmonic, InputError, Oscillation, Scenario

#: The base quantities the excitation moves, in the order of :func:`_derivatives`.
BASE_QUANTITIES = ("w0x", "w0y", "w0z", "dw0x", "dw0y", "dw0z", "a0x", "a0y", "a0z")
#: Names of the two modes, fastest first.
MODE_NAMES = ("nutation", "slow")


class Jet:
    """A truncated Taylor series :math:`c_0 + c_1t + c_2t^2` in one variable :math:`t`,
    with :math:`c_1, c_2` arrays (one entry per direction of a batch): evaluated along
    :math:`z + tw`, a function's :math:`c_1` and :math:`c_2` are its first derivative
    and half its second derivative in the direction :math:`w`, exactly."""

    __slots__ = ("c0", "c1", "c2")

    def __init__(self, c0: float, c1: NDArray[np.float64], c2: NDArray[np.float64]) -> None:
        self.c0, self.c1, self.c2 = float(c0), c1, c2

    def _lift(self, x: Any) -> Jet:
        return x if isinstance(x, Jet) else Jet(x, 0.0 * self.c1, 0.0 * self.c1)

    def __add__(self, other: Any) -> Jet:
        o = self._lift(other)
        return Jet(self.c0 + o.c0, self.c1 + o.c1, self.c2 + o.c2)

    __radd__ = __add__

    def __sub__(self, other: Any) -> Jet:
        o = self._lift(other)
        return Jet(self.c0 - o.c0, self.c1 - o.c1, self.c2 - o.c2)

    def __rsub__(self, other: Any) -> Jet:
        return self._lift(other) - self

    def __mul__(self, other: Any) -> Jet:
        o = self._lift(other)
        return Jet(
            self.c0 * o.c0,
            self.c0 * o.c1 + self.c1 * o.c0,
            self.c0 * o.c2 + self.c1 * o.c1 + self.c2 * o.c0,
        )

    __rmul__ = __mul__

    def _reciprocal(self) -> Jet:
        r = 1.0 / self.c0
        return Jet(r, -self.c1 * r * r, (self.c1 * self.c1 * r - self.c2) * r * r)

    def __truediv__(self, other: Any) -> Jet:
        return self * self._lift(other)._reciprocal()

    def __rtruediv__(self, other: Any) -> Jet:
        return self._lift(other) * self._reciprocal()

    def __neg__(self) -> Jet:
        return Jet(-self.c0, -self.c1, -self.c2)

    def __pos__(self) -> Jet:
        return self

    def __pow__(self, power: float) -> Jet:
        p, x = float(power), self.c0
        d1, d2 = p * x ** (p - 1.0), 0.5 * p * (p - 1.0) * x ** (p - 2.0)
        return Jet(x**p, d1 * self.c1, d1 * self.c2 + d2 * self.c1 * self.c1)

    def _chain(self, f0: float, d1: float, d2: float) -> Jet:
        """:math:`g(c_0 + u)` with :math:`g(c_0), g'(c_0), g''(c_0)/2`."""
        return Jet(f0, d1 * self.c1, d1 * self.c2 + d2 * self.c1 * self.c1)


class JetMath:
    """The math namespace the generated code calls, for :class:`Jet` arguments."""

    @staticmethod
    def sin(x: Any) -> Any:
        if isinstance(x, Jet):
            s, c = math.sin(x.c0), math.cos(x.c0)
            return x._chain(s, c, -0.5 * s)
        return math.sin(x)

    @staticmethod
    def cos(x: Any) -> Any:
        if isinstance(x, Jet):
            s, c = math.sin(x.c0), math.cos(x.c0)
            return x._chain(c, -s, -0.5 * c)
        return math.cos(x)

    @staticmethod
    def tan(x: Any) -> Any:
        if isinstance(x, Jet):
            t = math.tan(x.c0)
            sec2 = 1.0 + t * t
            return x._chain(t, sec2, t * sec2)
        return math.tan(x)


@dataclass(frozen=True, eq=False)
class Linearisation:
    """The derivatives of :math:`f(y, p)` at the rest point and the steady base.

    Attributes
    ----------
    equilibrium
        The equilibrium, where the base turns horizontally (``None`` on a laboratory
        base, where the azimuth is neutral).
    state
        :math:`y^* = (\\alpha^*, \\beta^*, 0, 0)`: the equilibrium, or on a laboratory
        base the initial azimuth with the tilt that balances the acceleration there.
    conditions
        The steady base and the instrument's constants.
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

    equilibrium: Equilibrium | None
    state: NDArray[np.float64]
    conditions: Conditions
    base: NDArray[np.float64]
    a0: NDArray[np.float64]
    f_p: NDArray[np.float64]
    f_yy: NDArray[np.float64]
    f_yp: NDArray[np.float64]
    f_pp: NDArray[np.float64]

    @property
    def laboratory(self) -> bool:
        """True on a base without a horizontal rotation: the azimuth is neutral."""
        return self.equilibrium is None

    @classmethod
    def of(cls, scenario: Scenario) -> Linearisation:
        cond = Conditions.of(scenario)
        eq = equilibrium(scenario) if math.hypot(*cond.rates[:2]) > 0.0 else None
        state = rest_point(scenario) if eq is None else np.array([eq.alpha, eq.beta, 0.0, 0.0])
        base = np.array([*cond.rates, 0.0, 0.0, 0.0, *cond.acceleration])
        point = (*state, *base)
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
            state=state,
            conditions=cond,
            base=base,
            a0=value[:, :4],
            f_p=value[:, 4:],
            f_yy=second[:, :4, :4],
            f_yp=second[:, :4, 4:],
            f_pp=second[:, 4:, 4:],
        )

    def jacobian_along(
        self, directions: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """:math:`Df_y[w]` and :math:`\\tfrac12 D^2f_y[w, w]` (each ``[k, 4, 4]``) for each
        real direction :math:`w` (the rows of ``directions``, ``[k, 13]``, in
        :math:`z = (y, p)`): the generated Jacobian evaluated along :math:`z^* + tw` in
        :class:`Jet` arithmetic, so the third derivatives of the equations enter
        exactly."""
        w = np.atleast_2d(np.asarray(directions, dtype=float))
        zero = np.zeros(len(w))
        point = (*self.state, *self.base)
        jets = [Jet(v, w[:, i].copy(), zero.copy()) for i, v in enumerate(point)]
        c = self.conditions
        entries = _kernels.jacobian(JetMath)(*jets, c.je, c.h, c.ml, c.g)
        out = [e if isinstance(e, Jet) else Jet(e, zero, zero) for e in entries]
        first = np.array([e.c1 for e in out]).T.reshape(len(w), 4, 13)[:, :, :4]
        second = np.array([e.c2 for e in out]).T.reshape(len(w), 4, 13)[:, :, :4]
        return first, second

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

    def second_forcing(
        self, nu: float, excitation: NDArray[np.complex128]
    ) -> tuple[NDArray[np.float64], NDArray[np.complex128]]:
        """:math:`(\\bar c, \\hat c_2)` per unit ε²: the second-order forcing
        :math:`c(t) = \\tfrac12 f_{zz}[u, u] = \\bar c + \\operatorname{Re}(\\hat c_2
        e^{2i\\nu t})`, :math:`u = (y_1, \\delta p) = \\operatorname{Re}(\\hat w e^{i\\nu t})`,
        :math:`\\hat w = (\\hat y, \\hat p)`: :math:`\\bar c = \\tfrac14\\operatorname{Re}
        f_{zz}[\\hat w, \\bar{\\hat w}]`, :math:`\\hat c_2 = \\tfrac14 f_{zz}[\\hat w, \\hat w]`."""
        y_hat = self.response(nu, excitation)

        def f_zz(u: NDArray[np.complex128], v: NDArray[np.complex128]) -> NDArray[np.complex128]:
            y1, p1, y2, p2 = u[:4], u[4:], v[:4], v[4:]
            return np.asarray(
                np.einsum("rab,a,b->r", self.f_yy, y1, y2)
                + np.einsum("rak,a,k->r", self.f_yp, y1, p2)
                + np.einsum("rak,a,k->r", self.f_yp, y2, p1)
                + np.einsum("rkl,k,l->r", self.f_pp, p1, p2),
                dtype=complex,
            )

        w = np.concatenate([y_hat, excitation])
        return 0.25 * f_zz(w, w.conj()).real, 0.25 * f_zz(w, w)

    def mean_response(self, mean_forcing: NDArray[np.float64]) -> NDArray[np.float64]:
        """:math:`\\bar y_2` with :math:`A_0\\bar y_2 + \\bar c = 0`: the shift of the mean
        position.  On a laboratory base the azimuth is neutral (:math:`A_0e_\\alpha = 0`):
        a mean torque may make it drift at a constant rate :math:`\\kappa` instead,
        :math:`A_0\\bar y_2 + \\bar c = \\kappa e_\\alpha` with :math:`\\bar y_{2,\\alpha} =
        0`, and the coefficients, independent of the azimuth, do not see the drift.

        Raises
        ------
        ComputationError
            On a laboratory base whose mean torque has no such steady answer (the tilt
            drifts too): the motion is not periodic to second order.
        """
        if not self.laboratory:
            return np.asarray(-np.linalg.solve(self.a0, mean_forcing), dtype=float)
        unit = np.eye(4)[0]
        m = np.hstack([self.a0, -unit[:, None]])
        x = np.linalg.lstsq(m, -mean_forcing, rcond=None)[0]
        scale = float(np.max(np.abs(self.a0)) * np.max(np.abs(x)) + np.max(np.abs(mean_forcing)))
        if np.max(np.abs(m @ x + mean_forcing)) > 1e-9 * scale:
            raise ComputationError(
                "on this laboratory base the rectified torque of the excitation makes the "
                "tilt drift: there is no periodic motion to second order in the amplitude"
            )
        out = np.asarray(x[:4], dtype=float)
        out[0] = 0.0  # the azimuth itself is free; its rate kappa is out[-1]
        return out

    def second_modulation(
        self, nu: float, excitation: NDArray[np.complex128]
    ) -> dict[int, NDArray[np.complex128]]:
        """The coefficients' part of second order, per unit ε²,
        :math:`A_2(t) = Df_y[(y_2, 0)] + \\tfrac12 D^2f_y[u, u] = A_2^{(0)} +
        \\operatorname{Re}(\\hat A_2 e^{2i\\nu t})`, as ``{0: A_2^(0), 2: Â_2 / 2}``:
        with :math:`y_2 = \\bar y_2 + \\operatorname{Re}(\\hat y_2 e^{2i\\nu t})`,
        :math:`\\hat y_2 = (2i\\nu - A_0)^{-1}\\hat c_2`, and :math:`\\hat w = r + is`,
        :math:`A_2^{(0)} = Df_y[\\bar y_2] + \\tfrac14(D^2f_y[r, r] + D^2f_y[s, s])`,
        :math:`\\hat A_2 = Df_y[\\hat y_2] + \\tfrac14 D^2f_y[\\hat w, \\hat w]`."""
        c_mean, c_2 = self.second_forcing(nu, excitation)
        y_mean = self.mean_response(c_mean)
        y_2 = np.linalg.solve(2j * nu * np.eye(4) - self.a0, c_2)
        w = np.concatenate([self.response(nu, excitation), excitation])
        r, s = w.real, w.imag
        pad = np.zeros(len(w) - 4)
        directions = np.array(
            [np.r_[y_mean, pad], np.r_[y_2.real, pad], np.r_[y_2.imag, pad], r, s, r + s]
        )
        first, half = self.jacobian_along(directions)
        d_rr, d_ss, d_sum = 2.0 * half[3], 2.0 * half[4], 2.0 * half[5]
        d_rs = 0.5 * (d_sum - d_rr - d_ss)
        mean = first[0] + 0.25 * (d_rr + d_ss)
        second = first[1] + 1j * first[2] + 0.25 * (d_rr - d_ss + 2j * d_rs)
        return {0: mean.astype(complex), 2: 0.5 * second}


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
