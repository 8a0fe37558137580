"""What an examiner files: the report and the JSON hold the readings behind each verdict,
the instrument with units, the corrector and the run's provenance; a failure stands
out; the figures mark what the verdict rests on."""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gyrocompass.analysis.marine.clauses import ClauseResult
from gyrocompass.cli.main import main
from gyrocompass.plots.certification import _inline, clause_figure

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _certify(out: Path, *extra: str) -> dict[str, Any]:
    scenario = EXAMPLES / "certify-small.toml"
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        code = main(
            [
                "certify",
                str(scenario),
                "--report",
                str(out / "report"),
                "--json",
                "--corrector",
                "manufacturer",
                *extra,
            ]
        )
    return {
        "code": code,
        "json": json.loads(buffer.getvalue()),
        "md": (out / "report" / "report.md").read_text(encoding="utf-8"),
        "html": (out / "report" / "report.html").read_text(encoding="utf-8"),
        "sha": hashlib.sha256(scenario.read_bytes()).hexdigest(),
    }


@pytest.fixture(scope="module")
def certified(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """A quick run: each clause at one point, its readings in the report."""
    return _certify(tmp_path_factory.mktemp("cert"), "--quick")


@pytest.fixture(scope="module")
def enveloped(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """The certification over the envelope."""
    return _certify(tmp_path_factory.mktemp("envelope"))


def test_the_envelope_report_holds_every_case_and_the_quick_one_says_it_is_not_one(
    certified: dict[str, Any], enveloped: dict[str, Any]
) -> None:
    md = enveloped["md"]
    assert "judged at its worst case over the standard's envelope: latitudes 0, 10" in md
    assert "## The envelope" in md and "QUICK RUN" not in md
    tables = enveloped["json"]["envelope"]["clauses"]
    cases = sum(len(t["cases"]) for t in tables)
    rows = [line for line in md.splitlines() if line.startswith("| ") and " deg" in line]
    assert cases > 100 and sum("(worst)" in row for row in rows) == len(tables)
    assert md.count("\n### ") == len(tables) and "<h3>" in enveloped["html"]
    assert (
        "**QUICK RUN: each clause at one point of its envelope; this is not a " in (certified["md"])
    )
    assert "## The envelope" not in certified["md"]


def test_the_json_holds_the_provenance_and_the_instrument(certified: dict[str, Any]) -> None:
    prov = certified["json"]["provenance"]
    assert (
        prov["corrector"] == "manufacturer"
        and "Kc the compass heading" in (prov["corrector_formula"])
    )
    assert prov["scenario_sha256"] == certified["sha"]
    assert prov["version"] and prov["solver"] == "taylor" and prov["tolerance"] == 1e-14
    assert prov["scenario_file"].endswith("certify-small.toml")
    earth = {p["name"]: (p["value"], p["unit"]) for p in prov["earth"]}
    assert earth["rate"] == (7.292115e-05, "rad/s")
    inst = {p["name"]: (p["value"], p["unit"]) for p in prov["instrument"]}
    assert inst["angular momentum H"][1] == "N m s"
    assert inst["damping in tilt c_t"][1] == "N m/rad"
    assert inst["inner gimbal viscous damping"] == (5e-05, "N m s/rad")


def test_the_json_holds_the_readings_behind_the_static_verdicts(
    certified: dict[str, Any],
) -> None:
    clauses = {c["key"]: c for c in certified["json"]["clauses"]}
    details = clauses["settling"]["details"]
    assert len(details["settling_readings"]) == 3 and len(details["readings"]) == 10
    values = np.array([r["error_deg"] for r in details["readings"]])
    # The settle point clause is the mean of these readings (the same floats).
    assert abs(values.mean()) == pytest.approx(clauses["settle_point"]["measured"], rel=1e-12)
    assert details["readings_rms_deg"] == pytest.approx(clauses["settle_rms"]["measured"])
    rolling = clauses["rolling"]["details"]
    assert {r["period_s"] for r in rolling["runs"]} >= {6.0, 15.0}
    for run in rolling["runs"]:
        assert run["height_m"] > 0 and all("roll_phase_deg" in r for r in run["readings"])


def test_the_report_holds_readings_provenance_and_the_instrument_with_units(
    certified: dict[str, Any],
) -> None:
    md = certified["md"]
    assert "Damping(" not in md  # no Python repr
    assert "- damping in tilt c_t = 3.73618e-06 N m/rad" in md
    assert "Speed corrector: manufacturer: sin d = v cos Kc/(R W cos phi)" in md
    assert f"SHA-256 {certified['sha']}" in md
    assert "Exact model: solver taylor, relative tolerance 1e-14." in md
    assert "| settling 3 |" in md and "| 10 |" in md and "Mean of the ten readings" in md
    assert "roll phase (deg)" in md and "compass 1.626 m above the roll centre" in md
    assert "the project's reading of the clause" in md
    assert "## The standard's conditions" in md and "(4.2.1)" in md
    assert "azimuth error of 5 deg (heading error +6.97 deg at switch-on" in md


def test_a_failure_is_bold_and_red_in_the_html() -> None:
    assert _inline("verdict **FAIL**") == 'verdict <strong class="fail">FAIL</strong>'
    assert _inline("a **PASS** b") == "a <strong>PASS</strong> b"
    assert _inline("x < 2") == "x &lt; 2"


def _clause(**kw: Any) -> ClauseResult:
    base: dict[str, Any] = {
        "key": "rolling",
        "title": "settling while rolling and pitching",
        "source": "IMO A.821(19) 4.2.1",
        "confirmed": True,
        "source_note": "",
        "conditions": "",
        "limit": 6.0,
        "measured": 1.35,
        "margin": 4.65,
        "unit": "h",
        "verdict": "fail",
        "note": "",
        "t": np.arange(0.0, 8 * 3600.0, 60.0),
        "error": np.zeros(480),
        "band": 2.19,
        "marker": 3600.0,
        "wall_time": 0.0,
    }
    base.update(kw)
    return ClauseResult(**base)


def test_the_figures_mark_the_triple_the_readings_and_the_one_that_left_the_band() -> None:
    readings = {
        "settling_readings": [{"time_h": h, "error_deg": 0.1} for h in (0.0, 0.5, 1.0)],
        "readings": [
            {"time_h": 1.0 + n / 3, "error_deg": 3.35 if n == 2 else 1.8} for n in range(10)
        ],
    }
    fig = clause_figure(_clause(details={"runs": [readings], "plotted_run": 0}))
    assert fig is not None
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "0.7 deg settling band" in labels and "ten 20-min readings" in labels
    assert "left the band: +3.35 deg" in labels and "settled" in labels
    assert fig.axes[0].get_title() == "settling while rolling and pitching: FAIL"
    turn = clause_figure(
        _clause(
            key="course_change",
            title="turn",
            unit="deg",
            marker=9.0,
            details=None,
            t=np.arange(0.0, 600.0, 1.0),
            error=np.linspace(0.0, -1.15, 600),
        )
    )
    assert turn is not None
    labels = [t.get_text() for t in turn.axes[0].get_legend().get_texts()]
    assert "turn: 0 to 9 s" in labels and "largest -1.15 deg" in labels
