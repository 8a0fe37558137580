"""``certify`` checks the instrument's linear stability before its clauses: damping in
tilt without a nutation damper makes the nutation grow, which is reported, and the
clauses then run the exact model."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from gyrocompass.analysis.marine.certification import Options, certify, stability, standard
from gyrocompass.analysis.steady.modes import modes
from gyrocompass.cli.main import main
from gyrocompass.model import InputError
from gyrocompass.plots.certification import markdown
from small_instruments import at_rest, damped

A821 = standard("a821")


def test_tilt_damping_without_a_nutation_damper_is_flagged_at_both_latitudes() -> None:
    sc = at_rest(damped(nutation_damper=0.0))
    checks = stability(sc, A821, Options())
    # The run-ups' latitude (70 deg) and the manoeuvres' (the scenario's 45 deg).
    assert [round(math.degrees(c.latitude), 9) for c in checks] == [70.0, 45.0]
    for c in checks:
        assert not c.stable
        # c_t/2H = 1.86e-4 1/s to leading order: the slow mode decays as fast.
        assert c.nutation_growth == pytest.approx(1.86e-4, rel=2e-3)
        assert c.nutation_growth == pytest.approx(-c.slow_growth, rel=1e-6)
        assert c.line().startswith("UNSTABLE at latitude")
        assert "the nutation grows" in c.line() and "exact model" in c.line()
    # The same figures as gyrocompass modes at 45 deg (same function, same point; the
    # eigenvalues come from LAPACK, so to rounding of the 10 rad/s nutation, ~1e-15).
    assert checks[1].nutation_growth == pytest.approx(modes(sc).nutation_growth, abs=1e-13)


def test_the_example_instrument_with_its_nutation_damper_is_not_flagged() -> None:
    checks = stability(at_rest(damped()), A821, Options())
    assert all(c.stable for c in checks)
    assert all(c.nutation_growth < -0.02 and c.slow_growth < 0.0 for c in checks)
    assert checks[0].line().startswith("stable at latitude 70 deg")
    # A latitude option equal to the top latitude is checked once.
    assert len(stability(at_rest(damped()), A821, Options(latitude=math.radians(70.0)))) == 1


def test_model_averaged_refuses_an_instrument_whose_nutation_grows() -> None:
    with pytest.raises(InputError, match=r"^--model averaged cannot certify an instrument whose"):
        certify(at_rest(damped(nutation_damper=0.0)), "a821", options=Options(model="averaged"))


def test_stability_is_in_the_json_and_the_report_of_an_interrupted_suite() -> None:
    def progress(key: str):  # type: ignore[no-untyped-def]
        def callback(t: float, t_end: float) -> None:
            raise KeyboardInterrupt

        return callback

    cert = certify(at_rest(damped(nutation_damper=0.0)), "a821", progress=progress)
    assert "interrupted" in cert.stopped and len(cert.unstable) == 2
    out = cert.to_dict()
    assert out["stable"] is False
    assert out["stability"][0]["nutation_growth_1_s"] == cert.stability[0].nutation_growth
    assert "**Linear stability: UNSTABLE at latitude 70 deg" in markdown(cert, {})


@pytest.mark.slow
def test_an_unstable_instrument_is_reported_and_certified_with_the_exact_model(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # examples/certify-small.toml without its nutation damper: every simulated clause
    # runs the exact model (the nutation grows by 0.67 over each hour-long stretch, far
    # beyond the rule's 1e-3), about 12 s for the suite.
    root = Path(__file__).resolve().parents[3] / "examples"
    text = (root / "certify-small.toml").read_text(encoding="utf-8")
    path = tmp_path / "tilt-only.toml"
    path.write_text(text.replace('inner_viscous = "5e-5 N*m*s/rad"', ""), encoding="utf-8")
    main(["certify", str(path), "--quick", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert out["stable"] is False
    assert [s["stable"] for s in out["stability"]] == [False, False]
    models = {c["key"]: c["model"] for c in out["clauses"]}
    assert models.pop("residual") == "equilibrium"
    assert set(models.values()) == {"exact"}, models
