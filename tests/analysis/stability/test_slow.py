"""The slow analysis of the north-seeking tongues: the reduced model (the precession
equations) against the scaled-inertia extrapolation and an analytic limit, and the
scaled route's verdicts at the tongues' edges."""

from __future__ import annotations

import cmath
import csv
import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from gyrocompass import InputError
from gyrocompass.analysis import modes
from gyrocompass.analysis.stability import (
    Excitation,
    PeriodicSystem,
    SlowFloquetResult,
    largest_floquet_exponent,
    slow_floquet,
    stability_chart,
)
from gyrocompass.analysis.stability.chart import STABLE, UNDECIDED, UNSTABLE
from gyrocompass.analysis.stability.cost import floquet_cost
from gyrocompass.analysis.stability.periodic import ExcitationAxis
from gyrocompass.analysis.stability.slow import SlowAnalysis
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario
from gyrocompass.io.stability import write_chart_csv
from gyrocompass.model import Oscillation, Scenario

PAPER = Path(__file__).resolve().parents[3] / "examples" / "paper.toml"
# The centre of the principal north-seeking tongue by first-order averaging (1 m/s²,
# the same for the three axes: 2 ws less the averaging's shift).
CENTRE = 3.7269e-4


@pytest.fixture(scope="module")
def paper() -> Scenario:
    return load_scenario(PAPER)


@pytest.mark.parametrize("axis", ["heave", "sway", "surge"])
def test_the_reduced_model_agrees_with_the_scaled_extrapolation(
    paper: Scenario, axis: ExcitationAxis
) -> None:
    # Two independent routes to the real instrument's exponent at the tongue's centre:
    # the precession equations (no nutation at all) and the full equations with J_e
    # scaled by 2e4, 4e4, 8e4, extrapolated.  Measured (1/s): heave 6.7815773e-6 against
    # 6.7827020e-6 +- 3.4e-8, sway 5.1895038e-5 against 5.1895125e-5 +- 1.5e-9, surge
    # 3.9457987e-5 against 3.9457685e-5 +- 7.3e-9.  Each must lie within the scaled
    # route's stated error, and the reduced model's own error bar must be far below it
    # (3e-12 to 3e-11 measured: under 1e-6 of the exponent).
    ex = Excitation(axis, 1.0, CENTRE)
    reduced = slow_floquet(paper, ex)
    scaled = slow_floquet(paper, ex, method="scaled")
    assert (reduced.method, scaled.method) == ("reduced", "scaled")
    assert reduced.verdict == scaled.verdict == "unstable"
    assert abs(reduced.largest_exponent - scaled.largest_exponent) < scaled.exponent_error
    assert reduced.exponent_error < 1e-6 * reduced.largest_exponent
    assert reduced.exponent_error < 0.01 * scaled.exponent_error


def test_the_heave_centre_is_the_independent_analysis_and_the_averaging_is_high(
    paper: Scenario,
) -> None:
    # An independent analysis (its own derivation, the J_e -> 0 limit and J_e scaled
    # over separations 500 to 32 000) gives 6.779977e-6 +- 3.8e-8 1/s at the heave
    # centre; a cubic in the scale through four finer scalings 6.781584e-6.  The reduced
    # model's 6.7815773e-6 lies 7e-12 from the cubic; first-order averaging's 6.789063e-6
    # is 0.11 % high (first order in the amplitude).
    lam = slow_floquet(paper, Excitation("heave", 1.0, CENTRE)).largest_exponent
    assert abs(lam - 6.779977e-6) < 3.8e-8
    assert abs(lam - 6.781584e-6) < 1e-10  # the cubic's own spread: 1.6e-9 / 16
    assert 1e-3 < 6.789063e-6 / lam - 1.0 < 1.2e-3


def test_the_reduced_model_precesses_at_the_full_models_slow_frequency(paper: Scenario) -> None:
    # An analytic limit: on the quiet base the reduced model's multipliers are
    # exp(+-i ws T), ws the full equations' north-seeking eigenvalue (modes, from their
    # exact Jacobian).  At nu = 3 ws the angle is 2 pi/3.  Measured: 3.7e-10 relative,
    # the O(eps^2) left by the model's Newton step (the precession rates alone, its
    # J_e -> 0 limit, are 1.5e-7 off); 1e-8 lies between.
    ws = modes(paper).slow_angular_frequency
    res = slow_floquet(paper, Excitation("heave", 0.0, 3.0 * ws))
    assert res.verdict == "stable" and res.largest_exponent == 0.0
    w = abs(cmath.phase(res.multipliers[0])) / res.period
    assert abs(w / ws - 1.0) < 1e-8
    assert res.precession is not None
    w0 = math.acos(np.trace(res.precession.monodromy) / 2.0) / res.period
    assert abs(w0 / ws - 1.0) > 1e-8  # the Newton step matters at this level


def _edge(analysis: SlowAnalysis, ps: PeriodicSystem, lo: float, hi: float) -> float:
    """Where the north-seeking pair leaves the unit circle: |trace| = 2 (a conservative
    instrument's pair multiplies to 1), between ``lo`` and ``hi``."""
    flows = analysis.flows(ps)

    def excess(nu: float) -> float:
        res = analysis.analyse(ps.with_excitation(Excitation(ps.axis, 1.0, nu)), flows)
        return abs(res.trace) - 2.0

    return float(brentq(excess, lo, hi, xtol=1e-12))


def test_the_tongue_edges_agree_within_a_percent_of_the_half_width(paper: Scenario) -> None:
    # The heave tongue at 1 m/s²: edges 3.5883469e-4 and 3.8600095e-4 rad/s by the
    # reduced model (half-width 1.358e-5); the scaled route's lie 1.9e-4 and 1.4e-4 of
    # the half-width from them (and 1.9e-3 at 0.3 m/s², where the half-width is 3.3
    # times smaller); the target is 1 %.  The scaled route before put the upper edge
    # below 3.85e-4, more than 7 % of the half-width too low.
    ps = PeriodicSystem.of(paper, Excitation("heave", 1.0, CENTRE))
    edges = {}
    for method in ("reduced", "scaled"):
        an = SlowAnalysis.of(ps, method)
        edges[method] = (_edge(an, ps, 3.55e-4, 3.62e-4), _edge(an, ps, 3.83e-4, 3.89e-4))
    (r_lo, r_hi), (s_lo, s_hi) = edges["reduced"], edges["scaled"]
    half = 0.5 * (r_hi - r_lo)
    assert r_lo == pytest.approx(3.5883469e-4, abs=1e-11)
    assert r_hi == pytest.approx(3.8600095e-4, abs=1e-11)
    assert abs(s_lo - r_lo) < 0.01 * half and abs(s_hi - r_hi) < 0.01 * half


def test_inside_the_upper_edge_is_unstable_by_both_methods(paper: Scenario) -> None:
    # 3.85e-4 rad/s lies 1.1e-6 inside the upper edge 3.86e-4 (8 % of the half-width).
    # The scaled route called it stable (3.2e-19 +- 7e-20: all three scaled runs lay
    # outside their own shifted tongues); the pair's trace, extrapolated, puts it inside.
    # The reduced model: 2.555775e-6 +- 7.7e-11 1/s; the scaled route 2.558395e-6 +-
    # 7.6e-8, which must cover it.
    ex = Excitation("heave", 1.0, 3.85e-4)
    reduced = slow_floquet(paper, ex)
    scaled = slow_floquet(paper, ex, method="scaled")
    assert reduced.verdict == scaled.verdict == "unstable"
    assert reduced.largest_exponent == pytest.approx(2.555775e-6, abs=1e-11)
    assert abs(scaled.largest_exponent - reduced.largest_exponent) < scaled.exponent_error
    assert scaled.lower_exponent > 0.0


def test_the_command_line_reports_the_real_instruments_exponent(
    capsys: pytest.CaptureFixture[str],
) -> None:
    # The single point's JSON at 3.85e-4 rad/s (inside the tongue): "unstable" by both
    # methods, with the method, the error bar and the real instrument's north-seeking
    # multipliers (ln|mu1|/T is the exponent).  Before, the verdict was "stable", and at
    # the centre largest_exponent_1_s and the multipliers were the scaled instrument's
    # (6.7074e-6 1/s against the extrapolated 6.78e-6).
    for method, centre_error in (("reduced", 1e-10), ("scaled", 4e-8)):
        for nu, verdict in (("3.85e-4", "unstable"), (str(CENTRE), "unstable")):
            code = main(
                [
                    "stability",
                    str(PAPER),
                    "--slow",
                    "--slow-method",
                    method,
                    "--frequency",
                    f"{nu} rad/s",
                    "--amplitude",
                    "1 m/s^2",
                    "--json",
                ]
            )
            data = json.loads(capsys.readouterr().out)
            assert code == 0 and data["verdict"] == verdict and data["slow_method"] == method
            mu = complex(*data["multipliers"][0])
            lam = data["largest_exponent_1_s"]
            assert math.log(abs(mu)) / data["period_s"] == pytest.approx(lam, rel=1e-12)
            if nu == str(CENTRE):  # the reduced model's 6.7815773e-6, within the bar
                assert abs(lam - 6.7815773e-6) < centre_error
                assert data["exponent_error_1_s"] < centre_error


def test_below_the_lower_edge_the_exponent_is_never_negative(
    paper: Scenario, tmp_path: Path
) -> None:
    # 3.65e-4 rad/s at 0.5 m/s² lies just below the lower edge (the reduced model's
    # trace -1.99911, |trace| < 2 by 8.9e-4 against an error 6e-8): stable, and the
    # largest exponent of a conservative instrument is 0, never negative.  The scaled
    # route gave -9.56e-7 +- 4.65e-7 1/s and the CSV put it beside the scaled
    # instrument's rho = 1.0116.  The chart's (and so the CSV's) rho must be
    # exp(lambda T) of the real instrument's exponent, for both methods.
    for method in ("reduced", "scaled"):
        res = slow_floquet(paper, Excitation("heave", 0.5, 3.65e-4), method=method)
        assert res.verdict == "stable" and res.largest_exponent == 0.0
        assert res.lower_exponent == res.upper_exponent == 0.0
        chart = stability_chart(
            paper,
            "heave",
            [3.65e-4, CENTRE],
            [0.4, 0.5],
            workers=1,
            slow=True,
            slow_method=method,
        )
        assert chart.verdicts.tolist() == [[STABLE, UNSTABLE], [STABLE, UNSTABLE]]
        # The arrays the CSV's rows are written from (its number format is its own test's).
        period = 2.0 * math.pi / chart.frequencies[None, :]
        assert np.all(chart.largest_exponent >= 0.0)
        np.testing.assert_allclose(
            chart.spectral_radius, np.exp(chart.largest_exponent * period), rtol=1e-12
        )
        assert np.all(chart.exponent_error >= 0.0)
        path = write_chart_csv(chart, tmp_path / f"{method}.csv")
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        assert len(rows) == 4 and "exponent_error_1_s" in rows[0]
        assert chart.summary()["slow_method"] == method


def test_an_edge_nearer_than_the_error_is_undecided_never_stable(paper: Scenario) -> None:
    # Within 3e-8 rad/s (0.2 % of the half-width) of the upper edge 3.8600095e-4 the
    # scaled route's trace error (1e-4) straddles |trace| = 2: undecided on both sides,
    # where the reduced model (trace error 1.1e-7: 1e-9 rad/s) decides.
    edge = 3.8600095e-4
    for offset, reduced_verdict in ((-1e-8, "unstable"), (1e-8, "stable")):
        ex = Excitation("heave", 1.0, edge + offset)
        assert slow_floquet(paper, ex).verdict == reduced_verdict
        scaled = slow_floquet(paper, ex, method="scaled")
        assert scaled.verdict == "undecided"
        assert scaled.lower_exponent <= 0.0 < scaled.upper_exponent
    chart = stability_chart(
        paper,
        "heave",
        [edge - 1e-8, edge + 1e-8],
        [1.0],
        workers=1,
        slow=True,
        slow_method="scaled",
    )
    assert chart.verdicts.tolist() == [[UNDECIDED, UNDECIDED]]
    assert chart.summary()["cells"]["undecided"] == 2


def test_the_slow_method_is_checked(paper: Scenario, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(InputError, match="slow method must be one of reduced, scaled"):
        slow_floquet(paper, Excitation("heave", 1.0, CENTRE), method="fast")
    with pytest.raises(InputError, match="slow method must be one of reduced, scaled"):
        largest_floquet_exponent(paper, slow_method="fast")
    code = main(
        [
            "stability",
            str(PAPER),
            "--slow-method",
            "scaled",
            "--frequency",
            "3.7e-4 rad/s",
            "--amplitude",
            "1 m/s^2",
        ]
    )
    err = capsys.readouterr().err.strip()
    assert code == 2 and err.splitlines() == [err] and "--slow-method: only with --slow" in err


def test_the_reduced_routes_cost_follows_the_north_seeking_mode(paper: Scenario) -> None:
    # No nutation to follow: the reduced model's steps follow the excitation and the
    # north-seeking mode (10 a period measured at 2 ws, 56 for its two analyses), so its
    # estimate is under a second where the scaled route's is the scaled nutation's.
    ws = modes(paper).slow_angular_frequency
    ex = Excitation("heave", 1.0, 2.0 * ws)
    reduced = floquet_cost(paper, ex, slow=True)
    scaled = floquet_cost(paper, ex, slow=True, slow_method="scaled")
    assert reduced.fastest.what in ("harmonic", "north-seeking mode")
    assert reduced.seconds < 0.1 and 20 < reduced.steps < 200
    assert scaled.fastest.what == "nutation of the scaled instrument"
    assert scaled.seconds > 10.0 * reduced.seconds


def test_the_reduced_model_of_a_damped_instrument_decays_as_its_slow_mode() -> None:
    # A damped instrument (examples/certify.toml) under a weak 10 s roll: the largest
    # exponent is the quiet base's slowest decay (modes' eigenvalues, -1.86e-4 1/s), the
    # roll moving it at second order.  Measured: the reduced model 1.4e-14 1/s from it,
    # stating 1.5e-9 (the Newton step's change of the pair's trace and product, 4.4e-8
    # and 3.0e-8: the precession rates alone damp a little differently); the nutation,
    # damped at -4.2e-2 1/s, is not the largest.
    damped = load_scenario(PAPER.parent / "certify.toml")
    roll = Oscillation("roll", math.radians(0.5), 10.0)
    shaken = replace(damped, base=replace(damped.base, oscillations=(roll,), harmonics=()))
    res = largest_floquet_exponent(shaken)
    assert res.method == "slow" and res.verdict == "stable"
    assert isinstance(res.analysis, SlowFloquetResult) and res.analysis.method == "reduced"
    assert abs(res.exponent - modes(damped).slow_growth) < res.error < 1e-8


def test_near_the_direct_slow_resonance_the_motion_is_continued_and_both_methods_agree(
    paper: Scenario,
) -> None:
    # Surge at 1 m/s² towards the direct resonance at ws (1.86e-4 rad/s): plain Newton from
    # the rest point misses there by 1e1 rad; the shooting's continuation in amplitude
    # finds the periodic motion, inside the wide surge tongue.  The two slow methods share
    # only the equations: the scaled extrapolation must agree within its error bar.
    reduced = slow_floquet(paper, Excitation("surge", 1.0, 2.5e-4))
    scaled = slow_floquet(paper, Excitation("surge", 1.0, 2.5e-4), method="scaled")
    assert reduced.converged and scaled.converged
    assert reduced.verdict == scaled.verdict == "unstable"
    assert abs(reduced.largest_exponent - scaled.largest_exponent) <= 3 * scaled.exponent_error
    assert reduced.exponent_error < 1e-3 * reduced.largest_exponent
