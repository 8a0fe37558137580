"""The steady position of the spin axis on a steadily moving base.

The equilibrium is found from the full nonlinear equations of motion (the generated
:func:`gyrocompass.equations._generated.accelerations`), not from an approximation:
:math:`\\dot\\alpha = \\dot\\beta = 0` and :math:`\\ddot\\alpha = \\ddot\\beta = 0`
with the base rates :math:`\\boldsymbol\\omega_0` and acceleration :math:`\\mathbf a`
held at their values at the start of the voyage.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from gyrocompass.analysis.steady.linearise import Conditions, rest_accelerations
from gyrocompass.model import ComputationError, InputError, Scenario
from gyrocompass.model.scenario import MAX_TILT

# Newton polishing steps after SciPy's root finder: each one squares the error, and two
# reach rounding from the ~1e-10 a hybrid step leaves.
_POLISH = 3


class EquilibriumError(ComputationError):
    """No steady position was found: the root finder's search from the classical guess
    did not reach one with :math:`|\\beta| < 80^\\circ` (the scenario itself is valid)."""


@dataclass(frozen=True)
class Equilibrium:
    """The steady position :math:`(\\alpha^*, \\beta^*)` of the spin axis.

    Attributes
    ----------
    alpha
        :math:`\\alpha^*`, azimuth of the spin axis from the meridian, rad (positive west).
    beta
        :math:`\\beta^*`, elevation of the spin axis above the horizon, rad.
    classical_speed_error
        :math:`\\delta`, rad, from
        :math:`\\tan\\delta = v\\cos K/(R\\omega\\cos\\varphi + v\\sin K)`.
    difference
        :math:`\\alpha^* - \\delta` (for :math:`H < 0`, :math:`\\alpha^* - \\delta - \\pi`,
        wrapped to :math:`(-\\pi, \\pi]`), rad.
    residual
        :math:`\\max(|\\ddot\\alpha|, |\\ddot\\beta|)` of the full equations at the result,
        rad/s² (rounding level when converged).
    tilt_estimate
        :math:`\\beta` of the pendulous balance without the :math:`J_e` terms, eq. (E3)
        below with :math:`H_e = H`, evaluated at :math:`\\alpha^*`, rad.
    steady
        True if the voyage is steady; otherwise this is the equilibrium for the conditions
        at the start of the voyage (turns, speed changes and a following latitude change
        them later).
    rates
        :math:`\\boldsymbol\\omega_0` (east, north, up) used, rad/s.
    acceleration
        :math:`\\mathbf a` (east, north, up) used, m/s² (harmonics left out: their mean is
        zero).
    iterations
        Evaluations of the equations taken by the root finder.
    """

    alpha: float
    beta: float
    classical_speed_error: float
    difference: float
    residual: float
    tilt_estimate: float
    steady: bool
    rates: tuple[float, float, float]
    acceleration: tuple[float, float, float]
    iterations: int

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for JSON: radians, and degrees under ``*_deg`` keys."""
        return {
            "alpha_rad": self.alpha,
            "beta_rad": self.beta,
            "alpha_deg": math.degrees(self.alpha),
            "beta_deg": math.degrees(self.beta),
            "classical_speed_error_rad": self.classical_speed_error,
            "classical_speed_error_deg": math.degrees(self.classical_speed_error),
            "difference_rad": self.difference,
            "difference_deg": math.degrees(self.difference),
            "tilt_estimate_rad": self.tilt_estimate,
            "tilt_estimate_deg": math.degrees(self.tilt_estimate),
            "residual_rad_s2": self.residual,
            "steady": self.steady,
            "rates_rad_s": list(self.rates),
            "acceleration_m_s2": list(self.acceleration),
            "iterations": self.iterations,
        }


def _wrap(angle: float) -> float:
    """``angle`` wrapped to (-π, π]."""
    return -math.remainder(-angle, 2.0 * math.pi)


def classical_speed_error(rates: tuple[float, float, float]) -> float:
    """:math:`\\delta = \\operatorname{atan2}(-\\omega_{0x}, \\omega_{0y})`, rad.

    With eq. (1), :math:`-\\omega_{0x} = v\\cos K/R` and
    :math:`\\omega_{0y} = \\omega\\cos\\varphi + v\\sin K/R`, this is the classical
    :math:`\\tan\\delta = v\\cos K/(R\\omega\\cos\\varphi + v\\sin K)`.
    """
    return math.atan2(-rates[0], rates[1])


def tilt_balance(cond: Conditions, alpha: float, effective_momentum: float) -> float:
    """:math:`\\beta` solving eq. (E3) at azimuth ``alpha`` for a given :math:`H_e`, rad.

    (E3) gives :math:`\\tan\\beta`: of its two roots, :math:`\\beta` and
    :math:`\\beta \\pm \\pi`, the one within :math:`\\pm 90^\\circ` of the horizon.  The
    denominator is negative for a top-heavy rotor (:math:`m l < 0`), whose steady position
    is near the horizon too, tilted the other way (and unstable).  A liquid ballistic
    enters as the negative pendulosity :math:`-k_b/g` of its settled liquid (exact to
    :math:`O(\\beta^2)`).
    """
    wx, wy, wz = cond.rates
    ax, ay, az = cond.acceleration
    s = wx * math.sin(alpha) - wy * math.cos(alpha)
    a2 = ax * math.sin(alpha) - ay * math.cos(alpha)
    ml = cond.control_pendulosity
    num = effective_momentum * wz + ml * a2
    den = ml * (cond.g + az) - effective_momentum * s
    return math.atan(num / den) if den != 0.0 else math.copysign(math.pi / 2, num)


def equilibrium(scenario: Scenario) -> Equilibrium:
    """Steady position of the spin axis, from the full nonlinear equations.

    Parameters
    ----------
    scenario
        Instrument, Earth and base motion.  The base rates and acceleration are those at
        the start of the voyage (:func:`gyrocompass.equations.base_kinematics`), without
        harmonic vibration, held constant.

    Returns
    -------
    Equilibrium
        :math:`(\\alpha^*, \\beta^*)` to rounding, the classical speed error and the
        residual.

    Raises
    ------
    InputError
        On a base with no horizontal rotation (a laboratory base at rest): nothing
        points north, so the steady azimuth is undefined.
    InputError
        If ``scenario`` is not a :class:`~gyrocompass.model.Scenario`.
    EquilibriumError
        If no equilibrium with :math:`|\\beta| < 80^\\circ` is found near the classical
        guess (for instance a free gyroscope at a high latitude, whose axis would point
        along the Earth's); the command line exits with 1, a computation that failed.

    Notes
    -----
    Write :math:`\\omega_h = \\sqrt{\\omega_{0x}^2 + \\omega_{0y}^2}`,
    :math:`u = \\omega_{0x}\\cos\\alpha + \\omega_{0y}\\sin\\alpha
    = \\omega_h\\sin(\\alpha-\\delta)`,
    :math:`s = \\omega_{0x}\\sin\\alpha - \\omega_{0y}\\cos\\alpha
    = -\\omega_h\\cos(\\alpha-\\delta)` (the paper's :math:`d` and :math:`-c`),
    :math:`a_1 = a_{0x}\\cos\\alpha + a_{0y}\\sin\\alpha`,
    :math:`a_2 = a_{0x}\\sin\\alpha - a_{0y}\\cos\\alpha`.  At rest, with
    :math:`\\dot{\\boldsymbol\\omega}_0 = 0`, the derived equations reduce exactly to

    .. math::

        u\\cos\\beta\\,H_e = m l\\,a_1\\sin\\beta, \\qquad               (E1)

        (s\\sin\\beta + \\omega_{0z}\\cos\\beta)\\,H_e
            = m l\\,[(g + a_{0z})\\sin\\beta - a_2\\cos\\beta],         (E2)

    with :math:`H_e = H - J_e(\\omega_{0z}\\sin\\beta - s\\cos\\beta)`: the kinetic moment
    less :math:`J_e` times the frame's rate about the spin axis.  Hence

    .. math::

        \\tan\\beta^* = \\frac{H_e\\,\\omega_{0z} + m l\\,a_2}
                            {m l\\,(g + a_{0z}) - H_e\\,s},                (E3)

        \\sin(\\alpha^* - \\delta) = \\frac{m l\\,a_1\\tan\\beta^*}{\\omega_h H_e}.   (E4)

    *Why* :math:`\\beta^* \\neq 0`: to stay in the meridian the spin axis must turn about
    the vertical with the frame, at :math:`\\omega_{0z}`; that precession needs the moment
    :math:`H\\omega_{0z}\\cos\\beta` about :math:`x_1`, and only the pendulum supplies it,
    :math:`m l g\\sin\\beta`, when the axis is raised (north end up for :math:`H > 0`).
    So :math:`\\beta^* \\approx H\\omega_{0z}/(m l g + H\\omega_h)`, positive in these
    conventions; for the paper's weakly pendulous instrument (:math:`m l g =
    4.5\\cdot10^{-4}` N·m against :math:`H\\omega_{0z} = 2.9\\cdot10^{-5}` N·m) that is
    about 3.5°.  The :math:`H\\omega_h` in the denominator is the gyroscopic stiffness of
    the horizontal rate (a 4 % correction there).

    The classical result :math:`\\alpha^* = \\delta` follows from (E1) when
    :math:`a_1 = 0`, and then it is *exact*: the :math:`J_e` terms of the azimuth
    equation all carry the factor :math:`u`, so neither :math:`J_e` nor :math:`\\beta^*`
    corrects it.  The correction comes from the horizontal acceleration across the spin
    axis, :math:`a_1` (for instance the Coriolis acceleration of the moving base), which
    tilts the apparent vertical by :math:`a_1/g`:
    :math:`\\alpha^* - \\delta \\approx (a_1/g)\\,\\omega_{0z}/\\omega_h`.  The
    :math:`J_e` terms change :math:`\\beta^*` by the relative amount
    :math:`J_e(\\omega_{0z}\\sin\\beta + \\omega_h\\cos\\beta)/H` (about :math:`10^{-8}`);
    ``tilt_estimate`` is (E3) without them.

    The root is found by SciPy's hybrid method with the exact Jacobian (automatic
    differentiation of the generated equations), from the classical guess
    :math:`\\alpha = \\delta` (:math:`\\delta + \\pi` when :math:`H < 0`: the end of the
    axis along :math:`\\mathbf H` seeks north) and :math:`\\beta` from (E3) with
    :math:`H_e = H`, then polished by Newton steps.
    """
    cond = Conditions.of(scenario)
    if math.hypot(cond.rates[0], cond.rates[1]) == 0.0:
        raise InputError(
            "the steady position (and the speed error) is undefined: the base has no "
            "horizontal rotation to point north (earth.rate = 0 with the ship at rest, "
            f"rates {cond.rates} rad/s); simulate it or analyse its stability instead"
        )
    delta = classical_speed_error(cond.rates)
    alpha0 = delta if cond.h > 0.0 else _wrap(delta + math.pi)
    beta0 = tilt_balance(cond, alpha0, cond.h)

    def fun(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return rest_accelerations(cond, q)

    # SciPy's optimisers take a few tenths of a second to import: loaded only when an
    # equilibrium is sought, not with the package (the approximations never need one).
    from scipy.optimize import root

    sol = root(fun, np.array([alpha0, beta0]), jac=True, method="hybr", options={"xtol": 1e-14})
    q = np.asarray(sol.x, dtype=float)
    for _ in range(_POLISH):
        f, jac = fun(q)
        try:
            q = q - np.linalg.solve(jac, f)
        except np.linalg.LinAlgError:
            break
    f, _ = fun(q)
    residual = float(np.max(np.abs(f)))
    control = abs(cond.ml) + abs(cond.ml - cond.control_pendulosity)  # pendulum and liquid
    scale = abs(cond.h) * math.hypot(*cond.rates) / cond.je + control * cond.g / cond.je
    if not (np.all(np.isfinite(q)) and residual <= 1e-9 * scale and abs(q[1]) < MAX_TILT):
        raise EquilibriumError(
            "no equilibrium with |beta| < 80 deg found near the classical guess "
            f"(alpha = {math.degrees(alpha0):.6g} deg, beta = {math.degrees(beta0):.6g} deg); "
            f"the root finder reached alpha = {math.degrees(q[0]):.6g} deg, "
            f"beta = {math.degrees(q[1]):.6g} deg with residual {residual:.3g} rad/s^2. "
            "Check that the horizontal base rate (Earth rate and ship speed) does not vanish"
        )
    alpha, beta = _wrap(float(q[0])), float(q[1])
    return Equilibrium(
        alpha=alpha,
        beta=beta,
        classical_speed_error=delta,
        difference=_wrap(alpha - alpha0),
        residual=residual,
        tilt_estimate=tilt_balance(cond, alpha, cond.h),
        steady=cond.steady,
        rates=cond.rates,
        acceleration=cond.acceleration,
        iterations=int(sol.nfev) + _POLISH,
    )
