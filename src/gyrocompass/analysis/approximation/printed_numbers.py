"""The paper's printed formulas of its analytic method evaluated for a scenario.

Levchuk & Tsidylo (2012), eqs. (15)–(17), (21)–(24) and the averaged drift rates.  The
formulas are typed as printed, slips included, in
:mod:`gyrocompass.analysis.approximation.symbolic.printed_expressions`; none of it is used to
compute a result
of the toolkit.  Their numbers are evaluated here by the generated functions of
:mod:`gyrocompass.analysis.approximation._kernels` (no SymPy at run time), beside the derived
counterparts of :mod:`gyrocompass.analysis.approximation` and
:mod:`gyrocompass.analysis.approximation.averaging`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from gyrocompass.analysis.approximation._kernels import kernels
from gyrocompass.analysis.approximation.first_order import Coefficients, Conditions, Shorthand
from gyrocompass.analysis.approximation.roots import Characteristic
from gyrocompass.model import Scenario

# ---------------------------------------------------------------------------------------
# The printed numbers of the example (used only to show whether they are reproduced)
# ---------------------------------------------------------------------------------------

#: The printed characteristic equation of the example at α0 = β0 = 0: 14e-8 λ⁴ + 1.88 λ².
PRINTED_POLYNOMIAL_16 = (14e-8, 0.0, 1.88, 0.0, 0.0)
#: Its printed nutation frequency: ω0 = 3640 rad/s, 580 Hz.
PRINTED_NUTATION_FREQUENCY = 3640.0
PRINTED_NUTATION_HZ = 580.0

#: The printed characteristic equation (24) of the example: 14e-8 λ⁴ + 1.88 λ² − 2e-4 λ + 2e-8.
PRINTED_POLYNOMIAL_24 = (14e-8, 0.0, 1.88, -2e-4, 2e-8)

# ---------------------------------------------------------------------------------------
# Evaluation for a scenario
# ---------------------------------------------------------------------------------------


def _arguments(scenario: Scenario) -> tuple[float, ...]:
    """The numbers of
    :data:`~gyrocompass.analysis.approximation.symbolic.printed_expressions.SYMBOLS` for a
    scenario (the shorthand from its base rates, not the printed rounded values)."""
    cond = Conditions.of(scenario)
    sh = Shorthand.of(cond)
    return (
        sh.a,
        sh.b,
        sh.c,
        sh.d,
        sh.k,
        cond.je,
        cond.h,
        cond.ml,
        cond.g,
        *cond.acceleration,
        cond.alpha,
        cond.beta,
        cond.alpha_rate,
        cond.beta_rate,
    )


def printed_coefficients(scenario: Scenario) -> Coefficients:
    """:math:`A_1 \\dots B_3` by the printed expressions with the scenario's numbers."""
    return Coefficients(*(float(x) for x in kernels().printed_coefficients(*_arguments(scenario))))


def printed_example_coefficients(alpha0: float, beta0: float) -> Coefficients:
    """The printed numerical :math:`A_1 \\dots B_3` of the example at (α0, β0)."""
    return Coefficients(*(float(x) for x in kernels().printed_example_coefficients(alpha0, beta0)))


@dataclass(frozen=True)
class PrintedCharacteristics:
    """The paper's characteristic equations evaluated for a scenario.

    Attributes
    ----------
    first
        (16) with the printed coefficient expressions.
    spun_up
        The printed (17).
    second
        (24) with the printed expressions.
    discriminant_printed, discriminant
        The printed discriminant of (17)/λ and the discriminant of that cubic computed
        from its coefficients.
    """

    first: Characteristic
    spun_up: Characteristic
    second: Characteristic
    discriminant_printed: float
    discriminant: float


def printed_characteristics(scenario: Scenario) -> PrintedCharacteristics:
    """(16), (17), (24) as printed, with the scenario's numbers."""
    num = kernels()
    args = _arguments(scenario)
    coeffs = tuple(kernels().printed_coefficients(*args))
    return PrintedCharacteristics(
        first=Characteristic.of(num.printed_16(*args, *coeffs)),
        spun_up=Characteristic.of(num.printed_17(*args)),
        second=Characteristic.of(num.printed_24(*args, *coeffs)),
        discriminant_printed=float(num.printed_discriminant(*args)[0]),
        discriminant=float(num.cubic_discriminant(*args)[0]),
    )


@dataclass(frozen=True)
class PrintedDrift:
    """The printed averaged drift rates for a scenario, rad/s.

    Attributes
    ----------
    alpha_rate, beta_rate
        By the printed symbolic equations with the scenario's numbers.
    alpha_rate_numeric, beta_rate_numeric
        By the printed numerical formulas (valid only for the paper's instrument and
        base; evaluated with the scenario's angles, rates and acceleration).
    """

    alpha_rate: float
    beta_rate: float
    alpha_rate_numeric: float
    beta_rate_numeric: float


def printed_drift(scenario: Scenario) -> PrintedDrift:
    """The paper's averaged drift rates evaluated for ``scenario``."""
    num = kernels()
    args = _arguments(scenario)
    b1 = printed_coefficients(scenario).B1
    alpha, beta = num.printed_drift(*args, b1)
    alpha_n, beta_n = num.printed_drift_numeric(*args)
    return PrintedDrift(
        alpha_rate=float(alpha),
        beta_rate=float(beta),
        alpha_rate_numeric=float(alpha_n),
        beta_rate_numeric=float(beta_n),
    )


def printed_roots(polynomial: tuple[float, ...]) -> Characteristic:
    """Roots of one of the printed numerical polynomials (:data:`PRINTED_POLYNOMIAL_16`,
    :data:`PRINTED_POLYNOMIAL_24`)."""
    return Characteristic.of(polynomial)


def nutation_hz(omega: float) -> float:
    """:math:`\\omega/2\\pi`, Hz (the paper's 3640 rad/s ↔ 580 Hz)."""
    return omega / (2.0 * math.pi)
