"""The reproduction: recomputed values against independent facts, and the exact column."""

import math

import pytest

from gyrocompass.paper.example import paper_scenario
from gyrocompass.paper.reproduce import Reproduction, reproduce_paper


@pytest.fixture(scope="module")
def reproduction() -> Reproduction:
    return reproduce_paper()


def test_every_row_has_a_verdict_and_an_explanation_when_it_differs(
    reproduction: Reproduction,
) -> None:
    for row in reproduction.rows:
        assert row.verdict in {"agrees", "differs within rounding", "differs", "not printed"}
        if row.verdict == "differs":
            assert len(row.note) > 20, row.quantity


def test_nutation_frequency_exact_matches_recomputed(reproduction: Reproduction) -> None:
    row = reproduction.row("ω0, nutation angular frequency")
    assert row.exact is not None and row.recomputed is not None
    # H/Je neglects the base rates (~1e-4 rad/s) against H/Je ~ 3.6e3 rad/s; relative
    # corrections are ~ (Je*omega0/H)^2 and the pendulous stiffness m*g*l/H^2 * Je ~ 3e-8.
    assert row.exact == pytest.approx(row.recomputed, rel=1e-6)


def test_amplitude_constant_exact_matches_je_over_h(reproduction: Reproduction) -> None:
    row = reproduction.row("Je/H, amplitude of α1 per unit initial rate")
    assert row.exact is not None and row.recomputed is not None
    # The first approximation is linear in the rate (0.01 rad/s); the next term is
    # smaller by ~ the nutation amplitude (Je/H*0.01 ~ 3e-6 rad).
    assert row.exact == pytest.approx(row.recomputed, rel=1e-5)


def test_sign_slip_of_k_is_reported(reproduction: Reproduction) -> None:
    # Purpose: show that the paper's printed k = -4e-6 rad/s is not reproduced (its sign).
    row = reproduction.row("k = −ω0x")
    sc = paper_scenario()
    expected = sc.base.speed / sc.earth.radius * math.cos(sc.base.course)
    assert row.recomputed == pytest.approx(expected, rel=1e-12)
    assert row.verdict == "differs"
