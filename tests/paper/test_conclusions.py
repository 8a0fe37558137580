"""The paper's claims with evidence and verdicts, and the rows for the printed (22)-(23)
term by term and A1...B3 at beta0 != 0."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from gyrocompass.analysis import modes
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.analysis.steady.linearise import Conditions
from gyrocompass.cli.main import main
from gyrocompass.cli.paper import REPORT_FILES
from gyrocompass.equations import _generated as gen
from gyrocompass.io import to_json
from gyrocompass.paper import conclusions, reproduce_paper, started_conclusions
from gyrocompass.paper.conclusions import NOTICEABLE, Claim
from gyrocompass.paper.example import paper_scenario
from gyrocompass.paper.reproduce import Reproduction
from gyrocompass.paper.terms import TERM_POINT, coefficient_rows_beta0, second_approximation_rows


@pytest.fixture(scope="module")
def reproduction() -> Reproduction:
    return reproduce_paper()


@pytest.fixture(scope="module")
def claims(reproduction: Reproduction) -> dict[str, Claim]:
    return {c.claim: c for c in conclusions(reproduction)}


def claim(claims: dict[str, Claim], start: str) -> Claim:
    return next(c for text, c in claims.items() if text.startswith(start))


@pytest.mark.slow
def test_every_claim_has_evidence_and_a_verdict(claims: dict[str, Claim]) -> None:
    # The claims, in order, are the rows of docs/stability.md's table (place and claim).
    text = (Path(__file__).resolve().parents[2] / "docs" / "stability.md").read_text("utf-8")
    section = text.split("## What the paper's claims turn out to be")[1]
    rows = [line.split("|") for line in section.splitlines() if line.startswith("| ")][1:]
    assert [c.place for c in claims.values()] == [cells[1].strip() for cells in rows]
    assert len(claims) == len(rows) == 13
    for c in claims.values():
        assert c.verdict in {"holds", "holds in part", "does not hold"}
        # Every number behind a verdict is a finite number.
        assert c.evidence, c.claim
        for e in c.evidence:
            values = [v for v in (e.approximate, e.exact) if v is not None]
            assert values and all(math.isfinite(v) for v in values), (c.claim, e.quantity)
    # The JSON carries the same numbers.
    printed = json.loads(to_json([c.to_dict() for c in claims.values()]))
    for c, d in zip(claims.values(), printed, strict=True):
        assert d["verdict"] == c.verdict
        assert [(e["approximate"], e["exact"]) for e in d["evidence"]] == [
            (e.approximate, e.exact) for e in c.evidence
        ]


@pytest.mark.slow
def test_claims_judged_against_the_exact_solution(
    reproduction: Reproduction, claims: dict[str, Claim]
) -> None:
    # C_alpha1 = 0 is what (15) gives, but the exact solution drifts from rest.
    row = reproduction.row("C_α1, drift of the first approximation")
    assert (row.method_verdict, row.verdict) == ("agrees", "differs")
    c = claim(claims, "if the base moves")
    assert c.verdict == "does not hold"
    sc = paper_scenario()
    fixed = equilibrium(replace(sc, base=replace(sc.base, speed=0.0, acceleration=(0, 0, 0))))
    # The steady elevation moves by more than NOTICEABLE between a fixed and the moving base.
    shift = next(e for e in c.evidence if e.quantity.startswith("steady elevation"))
    assert shift.exact == pytest.approx(equilibrium(sc).beta - fixed.beta, rel=1e-9)
    assert abs(shift.exact) > NOTICEABLE  # type: ignore[arg-type]


@pytest.mark.slow
def test_principal_tongues_confirmed_by_the_exact_exponents(claims: dict[str, Claim]) -> None:
    # Each principal tongue's growth at its centre, predicted by averaging, is set beside
    # the exact exponent (Floquet over one period at 2 w_n; the reduced analysis at 2 w_s):
    # within 10 % (measured: 1e-8 at 2 w_n, 2e-4 to 5e-2 at 2 w_s on the three axes).
    c = claim(claims, "the base motion can make the gyrocompass lose stability")
    checked = [e for e in c.evidence if "growth at the centre of principal" in e.quantity]
    assert len(checked) == 6  # nutation and north-seeking, heave, sway and surge
    for e in checked:
        assert e.exact is not None and e.approximate is not None
        assert e.exact == pytest.approx(e.approximate, rel=0.1)
    assert "confirms the principal tongues (nutation and north-seeking)" in c.note


@pytest.mark.slow
def test_combination_frequencies_are_those_of_the_modes(claims: dict[str, Claim]) -> None:
    c = claim(claims, "the example's combination frequencies")
    m = modes(paper_scenario())
    slow = next(e for e in c.evidence if e.quantity.startswith("slow root"))
    assert slow.exact == pytest.approx(m.slow_angular_frequency, rel=1e-12)
    assert c.verdict == "does not hold"  # 1.9e-4 rad/s, not the printed 677 rad/s


@pytest.mark.slow
def test_drift_claims_follow_from_the_exact_drift(claims: dict[str, Claim]) -> None:
    c = claim(claims, "the mean drift of the outer frame")
    exact = [e.exact for e in c.evidence]
    approx = [e.approximate for e in c.evidence]
    assert all(x is not None for x in exact + approx)
    ratios = [abs(exact[0] / exact[1]), abs(exact[2] / exact[3])]  # type: ignore[operator]
    averaged = [abs(approx[0] / approx[1]), abs(approx[2] / approx[3])]  # type: ignore[operator]
    # Measured on the exact solution: 142 after alpha_0 and 64.9 after beta_0 (the docs'
    # table); the complete second-order average gives 139 and 64.8.  They differ by the
    # 2.4 % by which the tilt drift's slope over the window exceeds its rate at t = 0
    # (test_reproduce.py), so 5 %; both far exceed a factor of 10.
    assert ratios == [pytest.approx(142.3, rel=5e-3), pytest.approx(64.9, rel=5e-3)]
    assert ratios == [pytest.approx(a, rel=0.05) for a in averaged]
    assert c.verdict == "holds"
    c = claim(claims, "the constant part")
    assert c.verdict == "does not hold"
    # (24) has its roots on the imaginary axis: real parts zero to the rounding of roots
    # of 3.6e3 rad/s (~1e-12 1/s).
    assert abs(c.evidence[0].approximate) < 1e-9  # type: ignore[arg-type]


def second_derivative(i: int, a: int, b: int, point: tuple[float, float]) -> float:
    """d²r_i/dy_a dy_b of the generated residuals by central differences (h = 1e-4;
    error ~ h² r'''' relative, ~1e-8)."""
    cond = Conditions.of(paper_scenario())
    y0 = np.array([point[0], point[1], 0.0, 0.0, 0.0, 0.0])

    def r(y: np.ndarray) -> float:
        args = (*y, *cond.rates, 0.0, 0.0, 0.0, *cond.acceleration, cond.je, cond.h)
        return float(gen.residuals(math, *args, cond.ml, cond.g)[i])

    h = 1e-4
    ea, eb = np.eye(6)[a] * h, np.eye(6)[b] * h
    return (r(y0 + ea + eb) - r(y0 + ea - eb) - r(y0 - ea + eb) + r(y0 - ea - eb)) / (4 * h * h)


def test_term_by_term_rows_against_finite_differences() -> None:
    rows = {r.quantity: r for r in second_approximation_rows(paper_scenario())}
    # The right side is -N2: the coefficient of y_a*y_b (a != b) is -d²r/dy_a dy_b.
    row = rows["(22) right side: coefficient of α̇1·β̇1"]
    expected = -second_derivative(0, 2, 3, TERM_POINT)
    assert row.recomputed == pytest.approx(expected, rel=1e-6)
    assert row.verdict == "differs"  # the printed sign is the opposite
    row = rows["(23) right side: coefficient of α̇1²"]
    assert row.recomputed == pytest.approx(-0.5 * second_derivative(1, 2, 2, TERM_POINT), rel=1e-6)
    assert row.verdict == "agrees"
    # The operator of (22)-(23) is that of (15): its gyroscopic terms agree with print.
    assert rows["(22) left side: coefficient of β̇2"].verdict == "agrees"


def test_coefficients_at_a_tilted_start() -> None:
    rows = {r.quantity.split()[0]: r for r in coefficient_rows_beta0(paper_scenario())}
    # A conservative system: the derived stiffness and gyroscopic matrices are symmetric
    # and skew, A3 = B2 and A2 = B1, at any beta0.
    assert rows["A3"].recomputed == pytest.approx(rows["B2"].recomputed, rel=1e-12)
    assert rows["A2"].recomputed == pytest.approx(rows["B1"].recomputed, rel=1e-12)
    assert rows["B3"].verdict == "differs"


@pytest.mark.slow
def test_docs_table_of_claims_matches_the_verdicts(claims: dict[str, Claim]) -> None:
    text = (Path(__file__).resolve().parents[2] / "docs" / "stability.md").read_text("utf-8")
    section = text.split("## What the paper's claims turn out to be")[1]
    rows = [line.split("|") for line in section.splitlines() if line.startswith("| ")]
    verdicts = [cells[3].strip() for cells in rows[1:]]  # the header row first
    assert verdicts == [c.verdict for c in claims.values()]


def test_started_conclusions_are_those_of_the_reproduction_given() -> None:
    # The analyses start on one scenario; the claims are made from the reproduction of
    # that scenario only.
    sc = paper_scenario()
    other = SimpleNamespace(scenario=replace(sc, name="another"))
    with (
        pytest.raises(ValueError, match="the reproduction is of the scenario 'another'"),
        started_conclusions(sc, exact=False) as claims_of,
    ):
        claims_of(other)  # type: ignore[arg-type]


@pytest.mark.slow
def test_paper_command_reports_the_claims_of_the_api(
    tmp_path: Path, claims: dict[str, Claim], capsys: pytest.CaptureFixture[str]
) -> None:
    # The command overlaps the reproduction, the claims' checks and the figures in
    # threads; what it prints and writes is what the API computes one step at a time.
    assert main(["paper", "--json", "--report", str(tmp_path)]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed["claims"] == json.loads(to_json([c.to_dict() for c in claims.values()]))
    names = sorted(p.name for p in tmp_path.iterdir() if not p.name.startswith("."))
    assert names == sorted(REPORT_FILES)
    report = (tmp_path / "report.md").read_text(encoding="utf-8")
    for name in REPORT_FILES[1:]:
        assert f"]({name})" in report
        assert (tmp_path / name).read_bytes().startswith(b"\x89PNG")
