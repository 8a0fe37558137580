"""The verdict rule of the reproduction table."""

import pytest

from gyrocompass.paper.table import Row, significant_digits, within_rounding


@pytest.mark.parametrize(
    ("printed", "digits"),
    [("3640", 3), ("4.6e-5", 2), ("0.433", 3), ("2094", 4), ("7e-5", 1), ("13400", 3)],
)
def test_significant_digits(printed: str, digits: int) -> None:
    assert significant_digits(printed) == digits


def test_within_rounding_is_half_a_unit_in_the_last_place() -> None:
    assert within_rounding(6.70e-5, "7e-5")
    assert within_rounding(7.49e-5, "7e-5")
    assert not within_rounding(7.51e-5, "7e-5")
    assert not within_rounding(3648.3, "3640")  # 3648 rounds to 3650
    assert within_rounding(3644.9, "3640")


def test_verdicts() -> None:
    assert Row("x", "(1)", "2.07e-4", 2.07e-4, None, "").verdict == "agrees"
    assert Row("x", "(1)", "7e-5", 6.7e-5, None, "").verdict == "differs within rounding"
    assert Row("x", "(1)", "-4e-6", 3.8e-6, None, "").verdict == "differs"
    assert Row("x", "(1)", None, 3.8e-6, None, "").verdict == "not printed"
    row = Row("x", "(1)", "130", 62.8, None, "m/s")
    assert row.relative_difference == pytest.approx(62.8 / 130 - 1)
    assert row.to_dict()["verdict"] == "differs"
