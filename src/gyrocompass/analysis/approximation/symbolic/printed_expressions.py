"""The paper's printed formulas of its analytic method, typed as printed, for comparison.

Levchuk & Tsidylo (2012), eqs. (15)–(17), (21)–(24) and the averaged drift rates.  Every
expression here is the printed text, slips included; none of it is used to compute a
result of the toolkit.  The derived counterparts are in
:mod:`gyrocompass.analysis.approximation.symbolic.expansion`; :func:`compare_coefficients` puts the
two side
by side symbolically.  The numbers of these formulas for a scenario are evaluated by
:mod:`gyrocompass.analysis.approximation.printed_numbers` through the generated module (no SymPy at
run
time).

Notation (the paper's shorthand, eq. 11): :math:`a, b, c, d, k` as symbols
(:data:`gyrocompass.analysis.approximation.a` …), evaluated for a scenario by
:class:`~gyrocompass.analysis.approximation.Shorthand`.

Reading of the printed text where it is ambiguous:

* In the printed equation for :math:`\\langle\\dot\\beta_2\\rangle` a line ends with
  "−" and the next begins with "+"; the "−" is taken, since it is the sign that gives the
  printed numerical coefficient "+4" of the :math:`(3\\dot\\beta_0^2 + \\dot\\alpha_0^2)
  (a_{0x}\\cos\\alpha_0 + a_{0y}\\sin\\alpha_0)\\tan\\beta_0` term.
* The printed :math:`a_{x0}, a_{y0}` in (15) are :math:`a_{0x}, a_{0y}`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Any

import sympy as sp

from gyrocompass.analysis.approximation.first_order import COEFFICIENT_NAMES, Conditions, Shorthand
from gyrocompass.analysis.approximation.symbolic import expansion as ex
from gyrocompass.equations import derivation as dv
from gyrocompass.model import Scenario

a, b, c, d, k = ex.a, ex.b, ex.c, ex.d, ex.k
Je, H, ml, g = dv.Je, dv.H, dv.ml, dv.g
a0x, a0y, a0z = dv.a0x, dv.a0y, dv.a0z
al0, be0 = ex.alpha_0, ex.beta_0
ad0, bd0 = ex.alpha_rate_0, ex.beta_rate_0
lam = ex.lam
sin, cos, tan = sp.sin, sp.cos, sp.tan
HALF = sp.Rational(1, 2)

#: The symbols a printed expression may contain.
SYMBOLS = (a, b, c, d, k, Je, H, ml, g, a0x, a0y, a0z, al0, be0, ad0, bd0)

# ---------------------------------------------------------------------------------------
# Eqs. (15)-(17)
# ---------------------------------------------------------------------------------------

#: The coefficients of (16) as printed after it.
COEFFICIENTS: dict[str, sp.Expr] = {
    "A1": Je * ((b**2 - k**2) * cos(2 * al0) + 2 * b * k * sin(2 * al0)) * cos(be0) ** 2
    + ml * sin(be0) * (a0x * sin(al0) - a0y * cos(al0)),
    "A2": Je * (c + a * sin(2 * be0)),
    "A3": ml * (a0x * cos(al0) + a0y * sin(al0)) * cos(be0),
    "B1": Je * (2 * c * cos(be0) ** 2 - a * sin(2 * be0)),
    "B2": H * d * sin(be0)
    + Je
    * (
        a * d * cos(2 * be0)
        + (HALF * (b**2 - k**2) * sin(2 * al0) - b * k * cos(2 * al0)) * sin(2 * be0)
    )
    + ml * cos(be0) * (a0x * cos(al0) + a0y * sin(al0)),
    "B3": -H * (a * sin(be0) + c * cos(be0))
    + HALF * Je * (a**2 - c**2) * cos(2 * be0)
    + ml * ((a0x * sin(al0) - a0y * cos(al0)) * sin(be0) + (a0z + g) * cos(be0)),
}

A1s, A2s, A3s, B1s, B2s, B3s = sp.symbols("A1 A2 A3 B1 B2 B3", real=True)

#: The determinant (16) as printed, in the symbols A1 ... B3.
DETERMINANT_16 = sp.Matrix(
    [
        [Je * lam**2 * cos(be0) ** 2 + A1s, lam * (H * cos(be0) - B1s) - B2s],
        [lam * (A2s - H * cos(be0)) - A3s, Je * lam**2 + B3s],
    ]
)

#: Eq. (17), the printed spun-up form.
EQUATION_17 = Je**2 * lam**4 * cos(be0) + H**2 * lam**2 * cos(be0) - H**2 * lam * d * sin(be0)

#: The printed discriminant of the cubic (17)/λ.
DISCRIMINANT_17 = (
    -(Je**2) * H**4 * cos(be0) ** 2 * (4 * H**2 * cos(be0) ** 4 + 27 * Je**2 * d**2 * sin(be0) ** 2)
)

# ---------------------------------------------------------------------------------------
# The printed numbers of the example (used only to show whether they are reproduced)
# ---------------------------------------------------------------------------------------

#: The coefficients as printed for the example, functions of (α0, β0).
PRINTED_COEFFICIENTS: dict[str, sp.Expr] = {
    "A1": sp.Float("4.6e-5") * sin(be0) * (sin(al0) - cos(al0)),
    "A2": sp.Float("4.8e-9") - sp.Float("8.3e-9") * sin(2 * be0),
    "A3": sp.Float("4.6e-5") * cos(be0) * (cos(al0) + sin(al0)),
    "B1": sp.Float("9.6e-9") - sp.Float("8.3e-9") * sin(2 * be0),
    "B2": sp.Float("1.73e-6") * sin(be0) + sp.Float("4.6e-5") * (cos(al0) + sin(al0)) * cos(be0),
    "B3": (
        (sp.Float("4.6") * (sin(al0) - cos(al0)) - 3) * sin(be0)
        + (sp.Float("10.8") - sp.Float("1.73")) * cos(be0)
    )
    * sp.Float("1e-5"),
}


# ---------------------------------------------------------------------------------------
# (21), (22)-(23), (24), the averages
# ---------------------------------------------------------------------------------------


def closed_form_21(t: Any) -> dict[str, sp.Expr]:
    """Eq. (21) as printed, in ``t`` and the initial rates."""
    rho = sp.sqrt(ad0**2 + bd0**2)
    phase = 3640 * t + sp.atan(bd0 / ad0)
    r = sp.Float("2.75e-4")
    return {
        "alpha_1": r * (rho * sin(phase) - bd0),
        "alpha_1_dot": rho * cos(phase),
        "beta_1": r * (ad0 - rho * cos(phase)),
        "beta_1_dot": rho * sin(phase),
    }


al1, be1, ald1, bed1, aldd1, bedd1 = ex.SMALL
al2, be2 = sp.symbols("alpha_2 beta_2", real=True)
ald2, bed2, aldd2, bedd2 = sp.symbols("alphadot_2 betadot_2 alphaddot_2 betaddot_2", real=True)

#: Left-hand sides of (22) and (23) as printed, in α2, β2 and their derivatives.
LHS_22_23 = (
    Je * aldd2 * cos(be0) ** 2
    - B1s * bed2
    + H * bed2 * cos(be0)
    + A1s * al2
    + 2 * Je * al2 * b * k * sin(2 * al0) * cos(be0) ** 2
    - (H * sin(be0) + Je * a * cos(2 * be0)) * d * be2,
    Je * bedd2
    + (Je * c - H * cos(be0)) * ald2
    + B3s * be2
    - ml * al2 * (a0x * cos(al0) - a0y * sin(al0)) * cos(be0),
)

#: Right-hand sides of (22) and (23) as printed, in the first-approximation quantities.
RHS_22_23 = (
    Je * (aldd1 * bed1 - ald1 * bed1 - 2 * c * bed1 * be1 - 2 * a * d * be1**2) * sin(2 * be0)
    - 2 * a * Je * bed1 * be1 * cos(2 * be0)
    + H * be1 * (bed1 * sin(be0) + d * be1 * cos(2 * be0))
    + Je
    * (
        (b**2 - k**2)
        * (
            be1**2 * sin(2 * al0) * cos(2 * be0)
            + al1 * be1 * cos(2 * al0) * sin(2 * be0)
            + 2 * al1**2 * sin(2 * al0) * cos(be0) ** 2
        )
        - 2
        * b
        * k
        * (
            be1**2 * cos(2 * al0) * cos(2 * be0)
            - al1 * be1 * sin(2 * al0) * sin(2 * be0)
            + 2 * al1**2 * cos(2 * al0) * cos(be0) ** 2
        )
    )
    - ml
    * be1
    * (al1 * (a0x * sin(al0) - a0y * cos(al0)) + be1 * (a0x * cos(al0) - a0y * sin(al0))),
    H * be1 * (be1 * (a * cos(be0) - c * sin(be0)) - ald1 * sin(be0))
    + Je
    * (
        (a**2 - c**2) * be1**2 * sin(2 * be0)
        - a * ald1 * be1 * cos(2 * be0)
        - HALF * ald1**2 * sin(2 * be0)
    )
    - ml
    * (
        (al1**2 + be1**2) * (a0x * sin(al0) - a0y * cos(al0)) * cos(be0)
        + al1 * be1 * (a0x * cos(al0) + a0y * sin(al0)) * sin(be0)
        - (a0z + g) * be1**2 * sin(be0)
    ),
)

#: The determinant (24) as printed.
DETERMINANT_24 = sp.Matrix(
    [
        [
            Je * lam**2 * cos(be0) ** 2 + A1s + 2 * Je * b * k * sin(2 * al0) * cos(be0) ** 2,
            lam * (H * cos(be0) - B1s) - d * (H * sin(be0) + Je * a * cos(2 * be0)),
        ],
        [
            (Je * c - H * cos(be0)) * lam - ml * (a0x * cos(al0) - a0y * sin(al0)) * cos(be0),
            Je * lam**2 + B3s,
        ],
    ]
)

#: The printed means over the nutation, keyed by the products of ex.SMALL names.
MEANS: dict[str, sp.Expr] = {
    "alpha_1_ddot*beta_1_dot": sp.Integer(0),
    "alpha_1_dot*beta_1_dot": sp.Integer(0),
    "beta_1*beta_1_dot": sp.Integer(0),
    "alpha_1*alpha_1": Je**2 / (2 * H**2) * (3 * bd0**2 + ad0**2),
    "alpha_1_dot*alpha_1_dot": HALF * (ad0**2 + bd0**2),
    "alpha_1*beta_1": -(Je**2) / H**2 * ad0 * bd0,
    "beta_1*alpha_1_dot": -Je / (2 * H) * (ad0**2 + bd0**2),
    "beta_1*beta_1": Je**2 / (2 * H**2) * (3 * ad0**2 + bd0**2),
}

_S2A = (b**2 - k**2) * sin(2 * al0) - 2 * b * k * cos(2 * al0)
_C2A = (b**2 - k**2) * cos(2 * al0) + 2 * b * k * sin(2 * al0)

#: The printed averaged drift rates, solved for ⟨α̇2⟩ and ⟨β̇2⟩ (symbolic form).
DRIFT_BETA = (
    HALF
    * (3 * ad0**2 + bd0**2)
    * (H * d * cos(2 * be0) - 2 * Je * a * d * sin(2 * be0) + Je * _S2A * cos(2 * be0))
    - HALF
    * (3 * bd0**2 + ad0**2)
    * (2 * Je * _S2A * cos(be0) ** 2 - ml * (a0x * cos(al0) + a0y * sin(al0)) * sin(be0))
    - ad0 * bd0 * (Je * _C2A * sin(2 * be0) + ml * (a0x * sin(al0) - a0y * cos(al0)) * cos(be0))
) / (H**2 / Je**2 * (H * cos(be0) - B1s))
DRIFT_ALPHA = (
    -sp.Rational(1, 4) * Je * (ad0**2 + bd0**2) * sin(2 * be0)
    + Je**2
    / (2 * H**2)
    * (3 * ad0**2 + bd0**2)
    * (
        H * (a * cos(be0) - c * sin(be0))
        - Je * (a**2 - c**2) * sin(2 * be0)
        + ml * (a0z + g) * sin(be0)
    )
    + Je / (2 * H) * (ad0**2 + bd0**2) * (H * sin(be0) + Je * a * cos(2 * be0))
    - Je
    / H**2
    * ml
    * (
        (ad0**2 + bd0**2) * (a0x * sin(al0) - a0y * cos(al0)) * cos(be0)
        - ad0 * bd0 * (a0x * cos(al0) + a0y * sin(al0)) * sin(be0)
    )
) / (Je * c - H * cos(be0))

#: The printed numerical drift formulas of the example (rad/s).
PRINTED_DRIFT_BETA = (
    sp.Float("0.15") * (3 * ad0**2 + bd0**2) * cos(2 * be0) / cos(be0)
    + 4 * (3 * bd0**2 + ad0**2) * (a0x * cos(al0) + a0y * sin(al0)) * tan(be0)
    - 8 * ad0 * bd0 * (a0x * sin(al0) - a0y * cos(al0))
) * sp.Float("1e-12")
PRINTED_DRIFT_ALPHA = (
    sp.Float("1.38") * (ad0**2 + bd0**2) * sin(be0)
    + sp.Float("1.37") * (ad0**2 + bd0**2) * tan(be0)
    - sp.Float("8.7e-8")
    * (3 * ad0**2 + bd0**2)
    * (3 + (sp.Float("43.35") + sp.Float("4.6") * a0z) * tan(be0))
    + sp.Float("8e-8")
    * (
        (ad0**2 + bd0**2) * (a0x * sin(al0) - a0y * cos(al0))
        - ad0 * bd0 * (a0x * cos(al0) + a0y * sin(al0)) * tan(be0)
    )
) * sp.Float("1e-4")
PRINTED_DRIFT_ALPHA_0 = (
    -sp.Float("2.6") * (3 * ad0**2 + bd0**2)
    + sp.Float("0.8") * (ad0**2 + bd0**2) * (a0x * sin(al0) - a0y * cos(al0))
) * sp.Float("1e-11")


# ---------------------------------------------------------------------------------------
# Symbolic evaluation and comparison
# ---------------------------------------------------------------------------------------


def values(scenario: Scenario) -> dict[sp.Symbol, float]:
    """The printed formulas' symbols with the scenario's numbers (the shorthand from the
    scenario's base rates, not the printed rounded values)."""
    cond = Conditions.of(scenario)
    sh = Shorthand.of(cond)
    vals = {
        a: sh.a,
        b: sh.b,
        c: sh.c,
        d: sh.d,
        k: sh.k,
        Je: cond.je,
        H: cond.h,
        ml: cond.ml,
        g: cond.g,
        a0x: cond.acceleration[0],
        a0y: cond.acceleration[1],
        a0z: cond.acceleration[2],
        al0: cond.alpha,
        be0: cond.beta,
        ad0: cond.alpha_rate,
        bd0: cond.beta_rate,
    }
    return vals


@dataclass(frozen=True)
class CoefficientComparison:
    """One coefficient of (16), derived and by the printed expression.

    Attributes
    ----------
    name
        ``"A1"`` … ``"B3"``.
    derived, printed
        Values, N·m (N·m·s for A2, B1).
    difference
        ``derived - printed``.
    derived_expression, printed_expression, difference_expression
        In the paper's shorthand (:func:`~gyrocompass.analysis.approximation.in_paper_notation`).
    """

    name: str
    derived: float
    printed: float
    difference: float
    derived_expression: sp.Expr
    printed_expression: sp.Expr
    difference_expression: sp.Expr

    @property
    def agrees(self) -> bool:
        """True if the two values agree to 1e-12 relative (rounding of the evaluation; the
        printed J_e terms differ at 1e-9 relative)."""
        return abs(self.difference) <= 1e-12 * max(abs(self.derived), abs(self.printed), 1e-300)


@cache
def _coefficient_expressions() -> dict[str, tuple[sp.Expr, sp.Expr, sp.Expr]]:
    fe = ex.first_approximation_expressions()
    out = {}
    for n in COEFFICIENT_NAMES:
        der = fe.coefficients[n]
        pr = ex.from_paper_notation(COEFFICIENTS[n])
        out[n] = (
            ex.in_paper_notation(der),
            ex.in_paper_notation(pr),
            ex.in_paper_notation(der - pr),
        )
    return out


def compare_coefficients(scenario: Scenario) -> tuple[CoefficientComparison, ...]:
    """The derived :math:`A_1 \\dots B_3` beside the printed expressions, with their
    symbolic differences."""
    from gyrocompass.analysis.approximation.first_order import first_approximation
    from gyrocompass.analysis.approximation.printed_numbers import printed_coefficients

    der = first_approximation(scenario).coefficients
    pr = printed_coefficients(scenario)
    exprs = _coefficient_expressions()
    out = []
    for n in COEFFICIENT_NAMES:
        x, y = getattr(der, n), getattr(pr, n)
        e = exprs[n]
        out.append(CoefficientComparison(n, x, y, x - y, e[0], e[1], e[2]))
    return tuple(out)
