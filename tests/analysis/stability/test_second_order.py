"""The second approximation of the gyrocompass's principal nutation tongue against the
exact (Floquet) edges, on the paper's example and on a vibration table; the third
derivatives it rests on; the neutral block of a laboratory base."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.analysis.stability import bogolyubov as bg
from gyrocompass.analysis.stability.vibration import (
    edge_errors,
    floquet_edges,
    vibration_analysis,
)
from gyrocompass.io import load_scenario
from gyrocompass.paper.example import paper_scenario

PRINCIPAL = "principal 2ω[nutation]"
TABLE = Path(__file__).resolve().parents[3] / "examples" / "vibration-table.toml"


def _slope(amplitudes: list[float], errors: list[float]) -> float:
    return float(np.polyfit(np.log(amplitudes), np.log(errors), 1)[0])


def test_the_third_derivatives_against_finite_differences() -> None:
    # Jet arithmetic through the generated Jacobian gives Df_y[w] and D²f_y[w, w]/2
    # exactly: Df_y[w] equals the dual numbers' second derivatives contracted with w to
    # rounding, and central differences of it (h = 1e-4 along w) give D²f_y[w, w] to
    # h² f'''' ~ 1e-9 relative (measured 9e-11 to 7e-10).
    lin = vibration_analysis(paper_scenario(), "heave").linearisation
    rng = np.random.default_rng(1)
    w = rng.normal(size=(3, 13)) * np.array([1e-3] * 4 + [1e-5] * 6 + [1.0] * 3)
    first, half = lin.jacobian_along(w)
    exact = np.einsum("rab,kb->kra", lin.f_yy, w[:, :4]) + np.einsum(
        "rak,nk->nra", lin.f_yp, w[:, 4:]
    )
    assert np.max(np.abs(first - exact)) < 1e-14 * np.max(np.abs(exact))
    h = 1e-4
    for k in range(3):
        up = replace(lin, state=lin.state + h * w[k, :4], base=lin.base + h * w[k, 4:])
        down = replace(lin, state=lin.state - h * w[k, :4], base=lin.base - h * w[k, 4:])
        fd = (up.jacobian_along(w[k])[0] - down.jacobian_along(w[k])[0])[0] / (2 * h)
        assert np.max(np.abs(fd - 2.0 * half[k])) < 1e-8 * np.max(np.abs(half[k]))


def test_a_neutral_block_gives_what_the_full_diagonalisation_gives() -> None:
    # Two oscillators (frequencies 1 and 0.3) coupled by a periodic part: the tongue at
    # nu = 2 of the fast one, to second order, is the same whether the slow pair is
    # diagonalised or kept as a block (the resolvent of the block replaces the sum over
    # its eigenvalues): equal to rounding.
    a0 = np.zeros((4, 4))
    a0[0, 1], a0[1, 0], a0[2, 3], a0[3, 2] = 1.0, -1.0, 0.3, -0.3
    coupling = np.array(
        [[0, 0, 0, 0], [1.0, 0, 0.4, 0], [0, 0, 0, 0], [0.7, 0, 0.2, 0]], dtype=complex
    )

    def harmonics(nu: float) -> dict[int, np.ndarray]:
        return {1: coupling}

    full = bg.resonances(a0, harmonics, mode_names=["fast", "slow"])
    block = bg.resonances(a0, harmonics, mode_names=["fast"], neutral=2)
    t_full = next(r for r in full if r.label == "principal 2ω[fast]" and r.harmonic == 1)
    t_block = next(r for r in block if r.label == "principal 2ω[fast]" and r.harmonic == 1)
    a, b = t_full.tongue(0.05, order=2), t_block.tongue(0.05, order=2)
    assert a is not None and b is not None
    assert b.lower == pytest.approx(a.lower, abs=1e-13)
    assert b.upper == pytest.approx(a.upper, abs=1e-13)
    # The second order moved the edges (so the block's terms were needed to agree).
    first = t_full.tongue(0.05, order=1)
    assert first is not None and abs(first.lower - a.lower) > 1e-5


def test_second_order_error_is_third_order_on_the_paper_example() -> None:
    # Heave at 2 omega_n.  The exact edges by det(M + I) = 0 are found to brentq's 7e-12
    # rad/s (rounding of nu ~ 7296 is 9e-13).  Measured edge errors (rad/s), first
    # order: 1.99e-8, 4.63e-9, 1.12e-9 at 400, 200, 100 m/s²; second order: 2.81e-9,
    # 3.53e-10, 4.91e-11 — the first falls as eps² (fitted slope 2.08), the second as
    # eps³ (2.92); the derivation predicts 2 and 3.  The tolerances allow the eps⁴ term
    # and the edges' rounding (the second-order error at 100 m/s² is ~60 ulp of nu).
    sc = paper_scenario()
    amps = [400.0, 200.0, 100.0]
    rows = edge_errors(sc, vibration_analysis(sc, "heave"), PRINCIPAL, amps)
    first = [r.first_error for r in rows]
    second = [r.second_error for r in rows]
    assert _slope(amps, first) == pytest.approx(2.0, abs=0.1)
    assert _slope(amps, second) == pytest.approx(3.0, abs=0.25)
    assert all(s < 0.2 * f for f, s in zip(first, second, strict=True))
    # What the second order adds is the eps² shift of the centre: both edges move alike,
    # -1.07e-9 rad/s at 100 m/s² (times 4 at 200).
    lo, hi = rows[-1].shift
    assert lo == pytest.approx(hi, rel=1e-3)
    assert lo == pytest.approx(-1.07e-9, rel=0.02)


def test_sway_the_second_order_fixes_the_centre_not_the_width() -> None:
    # Sway: the first order's eps² error is the shift of the centre (-7.9e-9 rad/s at
    # 100 m/s²), which the second order removes; what remains is an eps³ error of the
    # width (the edges 3.70e-7 rad/s too far in at 100 m/s², 2.96e-6 at 200), equal in
    # both orders and beyond the second approximation.  Measured centre errors: first
    # order 7.9e-9, 3.16e-8 at 100, 200 m/s² (eps²), second order below 1e-10.
    sc = paper_scenario()
    amps = [200.0, 100.0]
    rows = edge_errors(sc, vibration_analysis(sc, "sway"), PRINCIPAL, amps)

    def centre_error(t: bg.Tongue, r: object) -> float:
        exact = 0.5 * (r.exact_lower + r.exact_upper)  # type: ignore[attr-defined]
        return abs(t.centre - exact)

    first = [centre_error(r.first, r) for r in rows]
    second = [centre_error(r.second, r) for r in rows]
    assert _slope(amps, first) == pytest.approx(2.0, abs=0.1)
    assert all(s < 0.05 * f for f, s in zip(first, second, strict=True))
    width_first = [abs(r.first.width - (r.exact_upper - r.exact_lower)) for r in rows]
    assert _slope(amps, width_first) == pytest.approx(3.0, abs=0.1)


def test_the_laboratory_base_is_averaged_and_its_second_order_is_exact_to_rounding() -> None:
    # On a vibration table (earth.rate = 0) the rest point is beta = 0 with a neutral
    # azimuth; the averaging refused it ("the steady position is undefined").  Now the
    # first order's edges err as eps² (6.17e-8, 1.54e-8, 3.86e-9 rad/s at 800, 400,
    # 200 m/s²) and the second order's stay at the rounding of the exact edges (measured
    # at most 1.8e-12 rad/s, 2 ulp of nu; brentq stops within 7e-12): the eps³ term
    # vanishes at the level rest point.
    sc = load_scenario(TABLE)
    assert sc.earth.rate == 0.0
    va = vibration_analysis(sc, "heave")
    assert va.slow_frequency == 0.0 and [r.label for r in va.first_order()] == [PRINCIPAL]
    amps = [800.0, 400.0, 200.0]
    rows = edge_errors(sc, va, PRINCIPAL, amps)
    assert _slope(amps, [r.first_error for r in rows]) == pytest.approx(2.0, abs=0.05)
    assert max(r.second_error for r in rows) < 2e-11
    assert rows[-1].first_error > 100 * 2e-11


def test_exact_edges_only_for_a_principal_tongue() -> None:
    sc = paper_scenario()
    va = vibration_analysis(sc, "heave")
    from gyrocompass.model import InputError

    with pytest.raises(InputError, match="needs a principal tongue"):
        floquet_edges(sc, va, "combination (ω[nutation] + ω[slow])", 1.0)
    edges = floquet_edges(sc, va, PRINCIPAL, 100.0)
    t = va.resonance(PRINCIPAL).tongue(100.0, order=2)
    assert t is not None
    # The second-order edges lie within 1e-10 rad/s of the exact ones at 100 m/s².
    assert abs(edges.lower - t.lower) < 1e-10 and abs(edges.upper - t.upper) < 1e-10
