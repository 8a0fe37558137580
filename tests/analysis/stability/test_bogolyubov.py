"""First- and second-order averaging against the Mathieu equation's exact transition
curves (``scipy.special.mathieu_a``/``mathieu_b``) and its Floquet exponent."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.special import mathieu_a, mathieu_b

from gyrocompass.analysis.stability import bogolyubov as bg
from gyrocompass.model import InputError

# x'' + (a - 2q cos 2t) x = 0 in the time s = sqrt(a) t: x'' + (1 - 2(q/a) cos(nu s)) x = 0
# with nu = 2/sqrt(a): A0 has the eigenvalues ±i, eps = q/a, A1(s) = [[0, 0], [2cos nu s, 0]].
A0 = np.array([[0.0, 1.0], [-1.0, 0.0]])


def mathieu_harmonics(nu: float) -> dict[int, np.ndarray]:
    return {1: np.array([[0.0, 0.0], [1.0, 0.0]], dtype=complex)}


RESONANCES = bg.resonances(A0, mathieu_harmonics, mode_names=["x"])


def boundary(n: int, q: float, order: int, edge: str) -> float | None:
    """The Mathieu characteristic value a on one edge of the n-th tongue, by averaging:
    a = (2/nu)^2 with nu an edge at eps = q/a (a fixed point, contracting for small q)."""
    res = next(r for r in RESONANCES if r.harmonic == n)
    a = float(n * n)
    for _ in range(80):
        tongue = res.tongue(q / a, order)
        if tongue is None:
            return None
        nu = tongue.upper if edge == "low" else tongue.lower
        a = (2.0 / nu) ** 2
    return a


def test_the_resonances_of_the_mathieu_equation() -> None:
    assert [(r.kind, r.harmonic, r.frequency) for r in RESONANCES] == [
        ("principal", 1, 2.0),
        ("principal", 2, 1.0),
    ]
    assert RESONANCES[0].label == "principal 2ω[x]"


@pytest.mark.parametrize("q", [0.02, 0.05, 0.1])
def test_first_order_tongue_is_one_minus_q_to_one_plus_q(q: float) -> None:
    lo, hi = boundary(1, q, 1, "low"), boundary(1, q, 1, "high")
    assert lo is not None and hi is not None
    # b1 = 1 - q - q²/8 + ..., a1 = 1 + q - q²/8 + ...: the first approximation is
    # 1 ∓ q and misses the -q²/8 (the error is of second order, coefficient -1/8).
    assert lo - mathieu_b(1, q) == pytest.approx(-(q**2) / 8, abs=0.05 * q**2)
    assert hi - mathieu_a(1, q) == pytest.approx(-(q**2) / 8, abs=0.05 * q**2)


def test_second_order_error_is_third_order() -> None:
    # Halving q divides the second approximation's error by 2^3 (within 25 %: the
    # next term is relatively O(q)).
    err = {q: boundary(1, q, 2, "low") - mathieu_b(1, q) for q in (0.1, 0.05, 0.025)}  # type: ignore[operator]
    for q in (0.1, 0.05):
        assert err[q] / err[q / 2] == pytest.approx(8.0, rel=0.25)
    assert abs(err[0.05]) < 2e-5  # against the first approximation's q²/8 = 3e-4


@pytest.mark.parametrize("q", [0.05, 0.1])
def test_second_tongue_opens_only_in_the_second_approximation(q: float) -> None:
    assert boundary(2, q, 1, "low") is None
    lo, hi = boundary(2, q, 2, "low"), boundary(2, q, 2, "high")
    assert lo is not None and hi is not None
    # b2 = 4 - q²/12 + O(q⁴), a2 = 4 + 5q²/12 + O(q⁴): the second approximation gets
    # the q² terms; what is left is O(q⁴) (coefficient 763/13824 ≈ 0.055 in a2).
    assert lo == pytest.approx(mathieu_b(2, q), abs=0.1 * q**4)
    assert hi == pytest.approx(mathieu_a(2, q), abs=0.1 * q**4)


def mathieu_exponent(a: float, q: float) -> float:
    """Largest Floquet exponent of the Mathieu equation from its monodromy over π."""

    def flow(t: float, z: np.ndarray) -> np.ndarray:
        x = z.reshape(2, 2)
        k = a - 2.0 * q * math.cos(2.0 * t)
        return (np.array([[0.0, 1.0], [-k, 0.0]]) @ x).ravel()

    sol = solve_ivp(flow, (0.0, math.pi), np.eye(2).ravel(), rtol=1e-12, atol=1e-14)
    mult = np.linalg.eigvals(sol.y[:, -1].reshape(2, 2))
    return float(np.max(np.log(np.abs(mult)))) / math.pi


@pytest.mark.parametrize("q", [0.02, 0.05])
def test_growth_rate_at_the_centre_against_floquet(q: float) -> None:
    # At a = 1 (nu = 2, eps = q) the averaged growth is eps*sqrt(p) = q/2 per unit s
    # (= t at a = 1); the exact exponent differs at second order (relative O(q)).
    res = RESONANCES[0]
    predicted = res.growth_rate(2.0, q)
    assert predicted == pytest.approx(q / 2, rel=1e-12)
    assert mathieu_exponent(1.0, q) == pytest.approx(predicted, rel=q)


def test_stable_outside_the_tongue() -> None:
    res = RESONANCES[0]
    tongue = res.tongue(0.05)
    assert tongue is not None
    assert res.growth_rate(tongue.upper + 0.01, 0.05) == 0.0
    assert res.growth_rate(tongue.lower - 0.01, 0.05) == 0.0
    assert res.growth_rate(tongue.centre, 0.05) == pytest.approx(tongue.growth_rate)


def test_combination_resonances_of_two_oscillators() -> None:
    # Two oscillators (frequencies 3 and 1) coupled by k(t) = 2 cos(nu t) in x1'' + 9 x1 = -k x2,
    # x2'' + x2 = -k x1: a symmetric (potential) coupling opens the sum tongue nu ≈ 4 and
    # keeps the difference nu ≈ 2 closed; with p = 1/(4 w1 w2) the sum tongue's full
    # width is 4 eps sqrt(p) = 2 eps / sqrt(3).
    a0 = np.zeros((4, 4))
    a0[0, 2] = a0[1, 3] = 1.0
    a0[2, 0], a0[3, 1] = -9.0, -1.0
    a1 = np.zeros((4, 4), dtype=complex)
    a1[2, 1] = a1[3, 0] = -1.0
    res = bg.resonances(a0, lambda nu: {1: a1}, mode_names=["fast", "slow"], max_harmonic=1)
    # Two principal resonances (2 w1 = 6 and 2 w2 = 2) and one of each combination: the
    # labels tell them apart (the slow principal and the difference share nu = 2).
    by_label = {r.label: r for r in res}
    assert len(by_label) == len(res) == 4
    assert [(r.kind, r.frequency) for r in res] == [
        ("principal", pytest.approx(6.0)),
        ("combination (sum)", pytest.approx(4.0)),
        ("combination (difference)", pytest.approx(2.0)),
        ("principal", pytest.approx(2.0)),
    ]
    assert by_label["combination (ω[fast] − ω[slow])"].tongue(0.01) is None
    tongue = by_label["combination (ω[fast] + ω[slow])"].tongue(0.01)
    assert tongue is not None
    assert tongue.width == pytest.approx(2 * 0.01 / math.sqrt(3), rel=1e-9)
    # The principal tongues need a diagonal coupling, which this one has not: neither opens.
    for label in ("principal 2ω[fast]", "principal 2ω[slow]"):
        assert by_label[label].tongue(0.01) is None


def test_bad_inputs_are_named() -> None:
    with pytest.raises(InputError, match="imaginary eigenvalues"):
        bg.ModalBasis.of(np.array([[0.0, 1.0], [1.0, 0.0]]))
    with pytest.raises(InputError, match="square matrix"):
        bg.ModalBasis.of(np.zeros((3, 3)))
    with pytest.raises(InputError, match="amplitude must be a positive number"):
        RESONANCES[0].tongue(-0.1)
    with pytest.raises(InputError, match="order must be 1 or 2; got 3"):
        RESONANCES[0].coefficients(2.0, 0.1, order=3)
    with pytest.raises(InputError, match="max_harmonic"):
        bg.resonances(A0, mathieu_harmonics, max_harmonic=0)
