"""Rows of the reproduction table and the verdict rule."""

from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import Decimal
from typing import Any, Literal

Verdict = Literal["agrees", "differs within rounding", "differs", "not printed"]

#: Relative difference below which a recomputed value "agrees" with a printed one.
AGREEMENT = 1e-3


def significant_digits(printed: str) -> int:
    """Number of significant digits of a printed number such as ``"4.6e-5"`` or ``"3640"``.

    Trailing zeros of an integer without a decimal point are not significant
    (``"3640"`` has three), as is usual for a printed figure.
    """
    mantissa = printed.lower().split("e")[0].lstrip("+-")
    digits = mantissa.replace(".", "").lstrip("0")
    if "." not in mantissa:
        digits = digits.rstrip("0")
    return max(len(digits), 1)


def within_rounding(value: float, printed: str) -> bool:
    """True if ``value`` rounded to the printed number of significant digits gives
    the printed number (half a unit in the last printed place either side)."""
    p = float(printed)
    if p == 0.0:
        return value == 0.0
    exponent = Decimal(printed).adjusted()
    half_unit = 0.5 * 10.0 ** (exponent - significant_digits(printed) + 1)
    return abs(value - p) <= half_unit * (1 + 1e-9)


@dataclass(frozen=True)
class Row:
    """One printed number of the paper beside its recomputation.

    Attributes
    ----------
    quantity
        What it is.
    equation
        The paper's equation number or place (e.g. ``"(16)"``, ``"example"``).
    printed
        The number as printed (a string, so its precision is kept); ``None`` for a row
        the paper does not print (a corrected quantity shown beside it).
    recomputed
        The value by the paper's own method from the paper's inputs, computed here.
    exact
        The value from the exact numerical solution, where one applies.
    unit
        SI unit of the values.
    note
        One line: how it was computed, and why it differs where it does.
    """

    quantity: str
    equation: str
    printed: str | None
    recomputed: float | None
    exact: float | None
    unit: str
    note: str = ""

    @property
    def paper(self) -> float | None:
        return None if self.printed is None else float(self.printed)

    @property
    def reference(self) -> float | None:
        """What the printed number is judged against: the exact value where there is
        one (the paper claims the true value), otherwise the recomputed one."""
        return self.exact if self.exact is not None else self.recomputed

    @property
    def relative_difference(self) -> float | None:
        """``(recomputed − printed) / |printed|``, or ``None`` where either is missing."""
        return _relative(self.recomputed, self.paper)

    @property
    def verdict(self) -> Verdict:
        """The printed number against :attr:`reference` (the exact value where one
        exists): a printed number that the paper's own method reproduces but the exact
        solution contradicts *differs*."""
        return _verdict(self.reference, self.printed)

    @property
    def method_verdict(self) -> Verdict:
        """The printed number against the recomputation by the paper's own method."""
        return _verdict(self.recomputed, self.printed)

    def to_dict(self) -> dict[str, Any]:
        return {
            "quantity": self.quantity,
            "equation": self.equation,
            "paper": self.paper,
            "printed": self.printed,
            "recomputed": self.recomputed,
            "exact": self.exact,
            "unit": self.unit,
            "relative_difference": self.relative_difference,
            "verdict": self.verdict,
            "method_verdict": self.method_verdict,
            "note": self.note,
        }


def _relative(value: float | None, printed: float | None) -> float | None:
    if printed is None or value is None:
        return None
    if printed == 0.0:
        return 0.0 if value == 0.0 else math.inf
    return (value - printed) / abs(printed)


def _verdict(value: float | None, printed: str | None) -> Verdict:
    rel = _relative(value, None if printed is None else float(printed))
    if rel is None or printed is None or value is None:
        return "not printed"
    if abs(rel) <= AGREEMENT:
        return "agrees"
    if within_rounding(value, printed):
        return "differs within rounding"
    return "differs"
