"""The stability claim's combination check: the sum combination tongue located about the
forced response and confirmed by Floquet on converged periodic motions, and the verdict
when a check is undecided."""

from __future__ import annotations

import pytest

from gyrocompass.paper.claims import COMBINATION_CHECK, Evidence
from gyrocompass.paper.example import paper_scenario
from gyrocompass.paper.stability_claims import (
    _AxisCheck,
    _combination_check,
    _CombinationCheck,
    _stability,
)


def test_the_combination_tongue_is_confirmed_where_it_lies() -> None:
    # The old check took the exponent at first-order averaging's centre at 0.01 m/s^2
    # (2.7e-9 1/s) from a shooting that had not converged.  At 1e-3 m/s^2 the tongue is
    # located 346 first-order widths higher and grows at 4.62e-8 1/s (Floquet; averaging
    # about the forced response 4.63e-8), which the exact solution confirms
    # (tests/analysis/stability/test_combination.py).
    assert COMBINATION_CHECK == 1e-3
    check = _combination_check(paper_scenario())
    assert check.confirmed is True
    growth, centre, first = check.evidence
    assert growth.exact == pytest.approx(4.62e-8, rel=0.03)
    assert growth.approximate == pytest.approx(growth.exact, rel=0.05)
    # The located centre (Floquet) within a quarter of the tongue's 1.04e-7 rad/s width
    # of the averaged one, and 5.7e-5 rad/s above the first order's.
    assert centre.approximate is not None and centre.exact is not None
    assert abs(centre.approximate - centre.exact) < 0.25 * 1.04e-7
    assert first.approximate is not None and first.exact is not None
    assert first.exact - first.approximate == pytest.approx(5.71e-5, rel=0.02)
    assert "346 first-order widths above" in check.note


def _axes(exact: tuple[bool | None, ...]) -> list[_AxisCheck]:
    return [
        _AxisCheck(
            (Evidence("growth", 1.0, 1.0, "1/s"),),
            (True,) * len(exact),
            exact,
            frozenset({"principal 2ω[nutation]"}),
            frozenset(),
        )
    ]


@pytest.mark.parametrize(
    ("principal", "combination", "verdict", "fragment"),
    [
        ((True, True), True, "holds", "confirms the sum"),
        ((True, True), None, "holds in part", "undecided"),
        ((True, None), True, "holds in part", "leaves undecided the principal"),
        ((False, False), False, "does not hold", "does not confirm the principal"),
    ],
)
def test_an_undecided_check_neither_confirms_nor_refutes(
    principal: tuple[bool | None, ...], combination: bool | None, verdict: str, fragment: str
) -> None:
    note = {True: "confirms the sum", False: "does not confirm the sum", None: "undecided"}
    check = _CombinationCheck(
        (Evidence("growth", 1.0, None, "1/s"),), combination, note[combination]
    )
    claim = _stability(_axes(principal), check, exact=True)
    assert claim.verdict == verdict
    assert fragment in claim.note
