"""The sum combination tongue of the paper's example under sway, located three ways:
first-order averaging about the rest point, averaging about the forced response
(harmonic balance and the Hill matrix of the linearisation about it) and the Floquet
analysis of the converged periodic motion (shooting and heyoka's variational
equations); and the exact solution's growth inside and outside it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from gyrocompass import ComputationError, InitialState, SimulationSettings, simulate
from gyrocompass.analysis.stability import Excitation, floquet
from gyrocompass.analysis.stability.combination import combination_tongue
from gyrocompass.paper.example import paper_scenario


@pytest.mark.parametrize(
    ("amplitude", "displacement", "growth"),
    [(1e-4, 44.6, 4.2e-9), (1e-3, 346.0, 4.62e-8)],
)
def test_the_tongue_is_where_averaging_about_the_forced_response_puts_it(
    amplitude: float, displacement: float, growth: float
) -> None:
    ct = combination_tongue(paper_scenario(), "sway", amplitude)
    first, predicted, exact = ct.first_order, ct.predicted, ct.floquet
    assert first is not None
    # First-order averaging about the rest point has the strength (4.12e-9 and 4.12e-8
    # 1/s) but not the place: the Floquet tongue lies 44.6 and 346 of its widths higher
    # (measured; 1 % covers the edges' noise, the exponents' 2e-10 1/s next to the
    # direct resonance).
    assert ct.displacement == pytest.approx(displacement, rel=0.01)
    assert first.growth_rate == pytest.approx(4.1245e-9 * amplitude / 1e-4, rel=1e-3)
    # Averaging about the forced response puts the centre within a quarter of the
    # Floquet tongue's width of it (measured 0.04 and 0.08).  The growths are the
    # largest of scans whose noise (2e-10 1/s for Floquet, more for the harmonic
    # balance's rounding) lifts them at 1e-4: measured 4.39e-9 and 4.88e-9 there, 4.62e-8
    # and 4.63e-8 at 1e-3.
    assert abs(ct.prediction_error) < 0.25
    assert exact.growth_rate == pytest.approx(growth, rel=0.1 if amplitude < 1e-3 else 0.03)
    small = amplitude < 1e-3
    assert predicted.growth_rate == pytest.approx(exact.growth_rate, rel=0.2 if small else 0.03)
    # Why: about the response the nutation is faster by 7.4e-7 rad/s at 1e-4 and 5.5e-5
    # at 1e-3 (the slow mode's frequency moves by 6e-11 and 4e-9), and the combination
    # omega_n' + omega_s' is 44.6 and 334 widths above the first-order centre: the
    # mean linearisation alone explains the displacement to 0.01 and 12 widths (3.6 %).
    shift = ct.nutation_frequency + ct.slow_frequency - first.centre
    assert shift / first.width == pytest.approx(displacement, rel=0.05)


def test_no_tongue_on_the_small_response_at_a_hundredth() -> None:
    # At 0.01 m/s^2 the modes about the small response never meet within 3 omega_s of
    # the nominal frequency: no sum combination tongue on that branch.
    with pytest.raises(ComputationError, match="never meet"):
        combination_tongue(paper_scenario(), "sway", 0.01)


def _disturbance_rate(nu: float, seconds: float) -> tuple[float, float]:
    """The exact solution's growth of a 3e-8 disturbance along the worst Floquet mode
    (the rates over the nutation frequency, so that the modes are well conditioned),
    from its component on that mode's left eigenvector, once a period; and the
    Floquet exponent."""
    sc = paper_scenario()
    ex = Excitation("sway", 1e-3, nu)
    res = floquet(sc, ex)
    assert res.converged
    d = np.array([1.0, 1.0, nu, nu])
    w, right = np.linalg.eig(res.monodromy / d[:, None] * d[None, :])
    k = int(np.argmax(np.abs(w)))
    left = np.linalg.inv(right)[k]
    vec = np.real(right[:, k]) / np.linalg.norm(np.real(right[:, k])) * d
    runs = []
    for y in (res.orbit_start, res.orbit_start + 3e-8 * vec):
        shaken = replace(
            sc,
            base=replace(sc.base, harmonics=(ex.base_term(),)),
            initial=InitialState(*y),
            simulation=SimulationSettings(
                duration=int(seconds / ex.period) * ex.period,
                output_step=ex.period,
                tolerance=1e-15,
            ),
        )
        runs.append(simulate(shaken))
    base, moved = runs
    diff = np.array(
        [
            moved.alpha - base.alpha,
            moved.beta - base.beta,
            (moved.alpha_rate - base.alpha_rate) / nu,
            (moved.beta_rate - base.beta_rate) / nu,
        ]
    )
    rate = float(np.polyfit(base.t, np.log(np.abs(left @ diff)), 1)[0])
    return rate, res.largest_exponent


CENTRE_1E3 = 3648.301878502145  # the Floquet centre at 1e-3 m/s^2 (test above)


def test_the_exact_solution_grows_inside_the_located_tongue() -> None:
    # 200 s is 1.2e5 periods: the disturbance grows by 0.9e-5 of itself.  Measured
    # 4.536e-8 against the Floquet 4.624e-8: 2 % low, from the disturbance's own
    # nonlinearity (4.22e-8 with 1e-7, 4.45e-8 with 1e-8, whose noise is larger).
    rate, exponent = _disturbance_rate(CENTRE_1E3, 200.0)
    assert exponent == pytest.approx(4.62e-8, rel=0.01)
    assert rate == pytest.approx(exponent, rel=0.05)


def test_the_exact_solution_does_not_grow_outside_it() -> None:
    # Two widths above the centre (2.1e-7 rad/s): the Floquet exponent is 4e-11 and the
    # exact solution's rate -2e-9 (measured over 100 s): no growth to 5 % of the
    # tongue's.
    rate, exponent = _disturbance_rate(CENTRE_1E3 + 2.1e-7, 100.0)
    assert abs(exponent) < 1e-10
    assert abs(rate) < 0.05 * 4.62e-8
