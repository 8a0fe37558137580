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


def test_the_readme_slips_are_found_against_independent_formulas(
    reproduction: Reproduction,
) -> None:
    # The README's smaller slips, each recomputed here from the cylinder's dimensions
    # (r = 3 cm, h = 2 cm, steel at 7850 kg/m^3, 20000 rpm) and set beside the row.
    r, h, spin = 0.03, 0.02, 20000 * 2 * math.pi / 60
    inst = paper_scenario().instrument
    je = inst.mass * (r * r + h * h / 3) / 4
    mass = reproduction.row("m, rotor mass")
    assert mass.recomputed == pytest.approx(7850 * math.pi * r * r * h, rel=1e-12)
    assert mass.verdict == "differs"  # the printed 0.46 kg is not steel
    rim = reproduction.row("rim speed")
    assert rim.recomputed == pytest.approx(spin * r, rel=1e-12)  # 62.8 m/s
    assert rim.paper == pytest.approx(spin * 2 * r, rel=0.05) and rim.verdict == "differs"
    # (16)'s lambda^4 coefficient is J_e^2 at beta0 = 0; the printed one is ten times it.
    quartic = reproduction.row("(16) coefficient of λ⁴")
    assert quartic.recomputed == pytest.approx(je * je, rel=1e-12)
    assert quartic.paper is not None
    assert quartic.paper / quartic.recomputed == pytest.approx(10.0, rel=0.01)
    # The nutation: H/J_e = J0 w/J_e exactly 3648.3 rad/s against the printed 3640.
    nutation = reproduction.row("ω0, nutation angular frequency")
    assert nutation.recomputed == pytest.approx(0.5 * inst.mass * r * r * spin / je, rel=1e-12)
    assert nutation.recomputed == pytest.approx(3648.3, abs=0.05) and nutation.paper == 3640.0
    # The printed eq. (11)'s sign of H(a cos b - c sin b) carries into B3.
    assert reproduction.row("B3").verdict == "differs"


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


def test_corrected_precession_matches_the_exact_drift_from_rest(
    reproduction: Reproduction,
) -> None:
    # The zeroth-order torque's precession against the exact zero-rate run's slope over
    # 0.5 s; the first approximation neglects terms of relative order J_e*omega0/H ~ 1e-8
    # and the slope is measured to ~1e-7 relative (its quoted uncertainty).
    row = reproduction.row("precession from the zeroth-order torque")
    assert row.exact is not None and row.recomputed is not None
    assert row.exact == pytest.approx(row.recomputed, rel=1e-5)
    # The paper's homogeneous first approximation has no such drift.
    assert reproduction.row("C_α1, drift of the first approximation").recomputed == 0.0


@pytest.mark.parametrize(
    "quantity",
    ["⟨α̇2⟩ / α̇0², complete second order", "⟨α̇2⟩ / β̇0², complete second order"],
)
def test_complete_averaged_drift_matches_the_exact_drift(
    reproduction: Reproduction, quantity: str
) -> None:
    row = reproduction.row(quantity)
    assert row.exact is not None and row.recomputed is not None
    runs = reproduction.runs
    drift = runs.drift_alpha if "α̇0²" in quantity else runs.drift_beta
    sigma = drift.alpha_even.uncertainty / 0.01**2
    # The averaged drift neglects terms of relative order (J_e/H * rate)^2 ~ 1e-11 and
    # ~1e-4 from the slow change of the nutation centre over the window (measured);
    # allow that plus three measured standard deviations.
    assert abs(row.recomputed - row.exact) < 3 * sigma + 1e-3 * abs(row.exact)


def test_printed_drift_formula_is_not_reproduced(reproduction: Reproduction) -> None:
    # Purpose: show that the paper's printed <alpha_2 dot> at beta0 = 0 is not the drift
    # of the exact solution (it is several times larger).
    row = reproduction.row("⟨α̇2⟩ / α̇0², paper's rule")
    assert row.paper is not None and row.exact is not None
    assert abs(row.paper / row.exact) > 2


def test_report_is_written(reproduction: Reproduction, tmp_path) -> None:  # type: ignore[no-untyped-def]
    from gyrocompass.paper import write_report

    files = write_report(reproduction, tmp_path)
    text = files.markdown.read_text(encoding="utf-8")
    assert "| quantity | eq. | paper |" in text
    for fig in files.figures:
        assert fig.stat().st_size > 10_000
    assert len(files.figures) == 3


@pytest.mark.parametrize(("label", "which"), [("α̇0", "alpha"), ("β̇0", "beta")])
def test_complete_tilt_drift_matches_the_exact_rate_at_the_start(
    reproduction: Reproduction, label: str, which: str
) -> None:
    # The tilt drift changes within the window (its 0.5 s slope differs from its 1 s
    # slope by several percent), and the prediction is the rate at t = 0.  A slope over
    # [0, T] of r0*t + c*t^2 is r0 + c*T, so two windows give r0; allow three of its
    # standard deviations.
    runs = reproduction.runs
    full = getattr(runs, f"drift_{which}").beta_even
    half = getattr(runs, f"drift_{which}_half").beta_even
    start = 2 * half.slope - full.slope
    sigma = math.hypot(2 * half.uncertainty, full.uncertainty)
    row = reproduction.row(f"⟨β̇2⟩ / {label}², complete second order")
    assert row.recomputed is not None
    assert abs(row.recomputed * 0.01**2 - start) < 3 * sigma
