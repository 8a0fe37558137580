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
    def relative_difference(self) -> float | None:
        """(recomputed − printed)/|printed|, or ``None`` where either is missing."""
        if self.paper is None or self.recomputed is None:
            return None
        if self.paper == 0.0:
            return 0.0 if self.recomputed == 0.0 else math.inf
        return (self.recomputed - self.paper) / abs(self.paper)

    @property
    def verdict(self) -> Verdict:
        rel = self.relative_difference
        if rel is None or self.printed is None or self.recomputed is None:
            return "not printed"
        if abs(rel) <= AGREEMENT:
            return "agrees"
        if within_rounding(self.recomputed, self.printed):
            return "differs within rounding"
        return "differs"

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
            "note": self.note,
        }
