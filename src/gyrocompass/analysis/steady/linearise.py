"""Frozen base conditions and the exact Jacobian of the generated equations of motion.

The Jacobian is taken by forward-mode automatic differentiation through the generated
:func:`gyrocompass.equations._generated.accelerations`, the same text the integrators
run: every arithmetic operation carries its exact derivative, so the result is exact to
rounding (no step size, unlike a finite difference) and no SymPy is needed at run time.
The test suite checks it against the symbolic Jacobian of
:func:`gyrocompass.equations.derivation.derive` and against finite differences.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import KW_ONLY, dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.equations import base_kinematics
from gyrocompass.equations.system import (
    InstrumentKind,
    gyro_accelerations,
    gyro_rates,
    instrument_kind,
    instrument_parameters,
    is_steady,
)
from gyrocompass.model import InputError, Scenario


class Dual:
    """A number with its gradient, :math:`x + \\nabla x\\,\\varepsilon` with
    :math:`\\varepsilon^2 = 0`."""

    __slots__ = ("grad", "value")

    def __init__(self, value: float, grad: NDArray[np.float64]) -> None:
        self.value = float(value)
        self.grad = grad

    @staticmethod
    def _lift(x: Any, n: int) -> Dual:
        return x if isinstance(x, Dual) else Dual(float(x), np.zeros(n))

    def __add__(self, other: Any) -> Dual:
        o = Dual._lift(other, len(self.grad))
        return Dual(self.value + o.value, self.grad + o.grad)

    __radd__ = __add__

    def __sub__(self, other: Any) -> Dual:
        o = Dual._lift(other, len(self.grad))
        return Dual(self.value - o.value, self.grad - o.grad)

    def __rsub__(self, other: Any) -> Dual:
        return Dual._lift(other, len(self.grad)) - self

    def __mul__(self, other: Any) -> Dual:
        o = Dual._lift(other, len(self.grad))
        return Dual(self.value * o.value, self.grad * o.value + o.grad * self.value)

    __rmul__ = __mul__

    def __truediv__(self, other: Any) -> Dual:
        o = Dual._lift(other, len(self.grad))
        return Dual(
            self.value / o.value, (self.grad * o.value - o.grad * self.value) / (o.value**2)
        )

    def __rtruediv__(self, other: Any) -> Dual:
        return Dual._lift(other, len(self.grad)) / self

    def __neg__(self) -> Dual:
        return Dual(-self.value, -self.grad)

    def __pos__(self) -> Dual:
        return self

    def __pow__(self, power: int | float) -> Dual:
        return Dual(self.value**power, power * self.value ** (power - 1) * self.grad)


class DualMath:
    """The math namespace the generated code calls (``m.sin``, ``m.cos``, ``m.tan``)."""

    @staticmethod
    def sin(x: Any) -> Any:
        if isinstance(x, Dual):
            return Dual(math.sin(x.value), math.cos(x.value) * x.grad)
        return math.sin(x)

    @staticmethod
    def cos(x: Any) -> Any:
        if isinstance(x, Dual):
            return Dual(math.cos(x.value), -math.sin(x.value) * x.grad)
        return math.cos(x)

    @staticmethod
    def tan(x: Any) -> Any:
        if isinstance(x, Dual):
            return Dual(math.tan(x.value), x.grad / math.cos(x.value) ** 2)
        return math.tan(x)

    @staticmethod
    def tanh(x: Any) -> Any:
        if isinstance(x, Dual):
            th = math.tanh(x.value)
            return Dual(th, (1.0 - th * th) * x.grad)
        return math.tanh(x)


@dataclass(frozen=True)
class Conditions:
    """Base rates and acceleration frozen at one instant, with the instrument's constants.

    Attributes
    ----------
    rates
        :math:`\\boldsymbol\\omega_0` (east, north, up), rad/s.
    acceleration
        :math:`\\mathbf a` of the suspension point (east, north, up), m/s².
    je, h, ml, g
        :math:`J_e` (kg·m²), :math:`H` (N·m·s), :math:`m l` (kg·m), :math:`g` (m/s²).
    steady
        True when the scenario's base motion is steady, so the frozen conditions hold for
        the whole voyage; False when they are only those at the start.
    instrument, options
        Which generated accelerations the instrument needs and its damping and parts
        parameters (:func:`gyrocompass.equations.system.instrument_parameters`).
    liquid
        True when the instrument has a liquid ballistic: the state then has a fifth
        component, the liquid's imbalance.
    """

    rates: tuple[float, float, float]
    acceleration: tuple[float, float, float]
    je: float
    h: float
    ml: float
    g: float
    steady: bool
    _: KW_ONLY
    instrument: InstrumentKind = "plain"
    options: tuple[float, ...] = ()
    liquid: bool = False

    @classmethod
    def of(cls, scenario: Scenario) -> Conditions:
        """The conditions at the start of ``scenario``'s voyage.

        Harmonic accelerations are left out: they average to zero, and the steady position
        is the one they vibrate about.  The rate derivative :math:`\\dot{\\boldsymbol\\omega}_0`
        of a turn or speed change is not used: with the conditions frozen it is zero.
        """
        if not isinstance(scenario, Scenario):
            raise InputError(
                f"scenario must be a gyrocompass.Scenario; got {type(scenario).__name__}"
            )
        quiet = replace(scenario, base=replace(scenario.base, harmonics=()))
        kin = base_kinematics(quiet)
        inst = scenario.instrument
        return cls(
            rates=kin.rates,
            acceleration=kin.acceleration,
            je=inst.equatorial_inertia,
            h=inst.angular_momentum,
            ml=inst.pendulosity,
            g=scenario.earth.gravity,
            steady=is_steady(scenario),
            instrument=instrument_kind(inst),
            options=tuple(instrument_parameters(inst, scenario.earth.gravity)),
            liquid=inst.damping.has_ballistic,
        )

    @property
    def control_pendulosity(self) -> float:
        """:math:`m l` less a liquid ballistic's :math:`k_b/g` (its settled liquid acts as
        a negative pendulosity), kg·m."""
        return self.ml - self.options[10] if self.liquid else self.ml

    def accelerations(self, m: Any, y: Sequence[Any]) -> tuple[Any, Any]:
        """:math:`(\\ddot\\alpha, \\ddot\\beta)` at the state ``y`` = (α, β, α̇, β̇)."""
        still = (0.0, 0.0, 0.0)  # frozen conditions: no rate of change of w0
        args = (*y, *self.rates, *still, *self.acceleration, self.je, self.h, self.ml, self.g)
        return gyro_accelerations(m, self.instrument, args, self.options)

    def derivatives(self, m: Any, y: Sequence[Any]) -> list[Any]:
        """:math:`(\\ddot\\alpha, \\ddot\\beta)` and, with a liquid ballistic, the
        imbalance's rate, at ``y`` = (α, β, α̇, β̇) followed by the imbalance."""
        still = (0.0, 0.0, 0.0)
        args = (*y[:4], *self.rates, *still, *self.acceleration)
        args = (*args, self.je, self.h, self.ml, self.g)
        liquid = y[4] if self.liquid else None
        return gyro_rates(m, self.instrument, args, self.options, liquid)


def refuse_liquid(scenario: Scenario, analysis: str) -> None:
    """Raise :class:`InputError` if the instrument has a liquid ballistic, whose
    imbalance ``analysis`` does not carry as a state."""
    k_b = scenario.instrument.damping.ballistic
    if k_b != 0.0:
        raise InputError(
            f"{analysis} does not model the liquid ballistic's state (damping.ballistic = "
            f"{k_b:g} N m/rad); simulate it, or use modes and settle_point"
        )


def _grad(x: Any, n: int) -> NDArray[np.float64]:
    return x.grad if isinstance(x, Dual) else np.zeros(n)


def _value(x: Any) -> float:
    return x.value if isinstance(x, Dual) else float(x)


def settled_liquid(cond: Conditions, q: Sequence[Any]) -> Any:
    """The liquid ballistic's imbalance at rest at ``q`` = (α, β):
    :math:`x^* = \\mathbf G\\cdot\\mathbf y_1/\\mathbf G\\cdot\\mathbf z_1`, the zero of its
    rate, which is affine in :math:`x` (so two evaluations give it exactly; ``q`` may
    be :class:`Dual`)."""
    level = cond.derivatives(DualMath, [q[0], q[1], 0.0, 0.0, 0.0])[2]
    full = cond.derivatives(DualMath, [q[0], q[1], 0.0, 0.0, 1.0])[2]
    return level / (level - full)


def rest_accelerations(
    cond: Conditions, q: Sequence[float] | NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Accelerations at rest (α̇ = β̇ = 0, a liquid ballistic settled) at ``q`` = (α, β)
    and their 2×2 Jacobian."""
    y: list[Any] = [Dual(q[0], np.array([1.0, 0.0])), Dual(q[1], np.array([0.0, 1.0])), 0.0, 0.0]
    if cond.liquid:
        y.append(settled_liquid(cond, y))
    out = cond.derivatives(DualMath, y)[:2]
    values = np.array([_value(v) for v in out])
    jac = np.array([_grad(v, 2) for v in out])
    return values, jac


def state_matrix(cond: Conditions, y: Sequence[float] | NDArray[np.float64]) -> NDArray[np.float64]:
    """:math:`A = \\partial f/\\partial y` of :math:`\\dot y = f(y)`, y = (α, β, α̇, β̇)
    and, with a liquid ballistic, its imbalance (5×5)."""
    n = 4 + cond.liquid
    eye = np.eye(n)
    yd = [Dual(y[i], eye[i].copy()) for i in range(n)]
    out = cond.derivatives(DualMath, yd)
    a = np.zeros((n, n))
    a[0, 2] = a[1, 3] = 1.0
    for i, rate in enumerate(out):
        a[2 + i] = _grad(rate, n)
    return a
