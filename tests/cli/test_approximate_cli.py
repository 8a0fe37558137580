"""``gyrocompass approximate``: the JSON keys, the same numbers as the API, text output and
one-line errors."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path
from typing import Any

import pytest

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.analysis.approximation import printed_numbers as pf
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario

PAPER = Path(__file__).resolve().parents[2] / "examples" / "paper.toml"
# The rates large enough for the second-order drift to stand well above the noise.
TOML = (
    PAPER.read_text(encoding="utf-8")
    .replace('alpha_rate = "0.01 rad/s"', 'alpha_rate = "0.5 rad/s"')
    .replace('beta_rate = "0 rad/s"', 'beta_rate = "-0.2 rad/s"')
)


@cache
def _run_json(path: str) -> dict[str, Any]:
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["approximate", path, "--json", "--duration", "0.2 s"])
    assert code == 0
    data: dict[str, Any] = json.loads(out.getvalue())
    return data


@pytest.fixture(scope="module")
def scenario_file(tmp_path_factory: pytest.TempPathFactory) -> str:
    path = tmp_path_factory.mktemp("approximate") / "paper-rates.toml"
    path.write_text(TOML, encoding="utf-8")
    return str(path)


def test_json_has_the_documented_keys_and_the_api_numbers(scenario_file: str) -> None:
    data = _run_json(scenario_file)
    s = load_scenario(scenario_file)
    fa = ap.first_approximation(s)
    for name, value in fa.coefficients.as_dict().items():
        assert data[name] == value
    printed = pf.printed_coefficients(s)
    # A printed value appears only where it differs from the derived one: at
    # alpha0 = beta0 = 0 the printed B1 and B2 are the derived ones, A3 lacks J_e a d.
    assert data["A2_paper"] == printed.A2 and data["B3_paper"] == printed.B3
    assert data["A3_paper"] == printed.A3
    assert "B1_paper" not in data and "B2_paper" not in data
    assert data["roots_first"] == fa.characteristic.as_pairs()
    assert len(data["roots_second"]) == 4 and len(data["roots_second_paper"]) == 4
    assert data["roots_first_paper"] == pf.printed_characteristics(s).first.as_pairs()
    avg = av.averaged_drift(s)
    assert data["drift_alpha_predicted_rad_s"] == avg.alpha_rate
    assert data["drift_beta_predicted_rad_s"] == avg.beta_rate
    for q in ("alpha", "beta"):
        for key in ("exact", "nutation", "even", "odd", "zero_rate"):
            assert data[f"drift_{q}_{key}_uncertainty_rad_s"] > 0.0
    assert data["exact_duration_s"] == 0.2


def test_json_drift_is_consistent(scenario_file: str) -> None:
    data = _run_json(scenario_file)
    for q in ("alpha", "beta"):
        ex = data[f"drift_{q}_even_rad_s"]
        unc = data[f"drift_{q}_even_uncertainty_rad_s"]
        sec = data[f"drift_{q}_even_second_approximation_rad_s"]
        # beta0 = 0: the second approximation matches the exact even part to its
        # uncertainty plus 1e-3 (see the averaging tests).
        assert abs(ex - sec) <= 4 * unc + 1e-3 * abs(ex)
        nut = data[f"drift_{q}_nutation_rad_s"]
        assert nut == pytest.approx(
            data[f"drift_{q}_exact_rad_s"] - data[f"drift_{q}_zero_rate_rad_s"],
            abs=4 * data[f"drift_{q}_exact_uncertainty_rad_s"],
        )


def test_text_output(scenario_file: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["approximate", scenario_file, "--no-exact"]) == 0
    out = capsys.readouterr().out
    assert "roots of (16), derived" in out and "roots of (24), printed" in out
    assert "second order, complete" in out and "exact run" not in out


def test_no_exact_json_omits_the_measurement(
    scenario_file: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["approximate", scenario_file, "--json", "--no-exact", "--paper-expansion"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert "drift_alpha_exact_rad_s" not in data
    assert data["expansion"] == "rest (paper)"
    rest = av.averaged_drift(load_scenario(scenario_file), corrected=False)
    assert data["drift_alpha_predicted_rad_s"] == rest.alpha_rate


def test_bad_tolerance_is_a_one_line_error(
    scenario_file: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["approximate", scenario_file, "--tolerance", "1e-20"]) == 2
    err = capsys.readouterr().err
    assert (
        err.strip()
        == "gyrocompass approximate: error: --tolerance must lie in [1e-16, 1e-3]; got 1e-20"
    )


@pytest.mark.parametrize(
    ("duration", "rule"),
    [
        ("-1 s", "duration must be a positive number of seconds"),
        ("1e-9 s", "duration must span at least 16 nutation periods"),
        ("1e9 s", "drift window needs 9.29e+12 samples per run"),
    ],
)
def test_a_bad_drift_window_names_the_option(
    duration: str, rule: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["approximate", str(PAPER), "--duration", duration]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert err.startswith(f"gyrocompass approximate: error: --duration: {rule}")
