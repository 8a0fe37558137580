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


def test_the_verdict_judges_against_the_exact_value_where_there_is_one() -> None:
    # The printed C_alpha1 = 0 is what the homogeneous (15) gives, but the exact
    # solution precesses: the printed number is contradicted, the method reproduces it.
    row = Row("C_α1", "(21)", "0", 0.0, 3.9e-5, "rad/s")
    assert row.method_verdict == "agrees"
    assert row.verdict == "differs"
    assert row.reference == 3.9e-5
    # Without an exact value the recomputation is the reference, as before.
    assert Row("x", "(1)", "7e-5", 6.7e-5, None, "").verdict == "differs within rounding"
    # An exact value that rounds to the printed digits.
    assert Row("x", "(1)", "580", 570.0, 580.4, "Hz").verdict == "agrees"
