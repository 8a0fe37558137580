"""``gyrocompass equilibrium``, ``modes`` and ``equations``: JSON and text on stdout,
the same numbers as the API, one-line errors."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from gyrocompass.analysis import equilibrium, modes
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario

# The paper's example with the Coriolis term, so that alpha* differs from delta.
TOML = """
name = "cli-test"

[earth]
preset = "paper"

[rotor]
radius = "3 cm"
height = "2 cm"
mass = "0.46 kg"
spin = "20000 rpm"

[pendulum]
offset = "0.1 mm"

[base]
latitude = "60 deg"
course = "30 deg"
speed = "100 km/h"
coriolis = true
"""


@pytest.fixture()
def scenario_file(tmp_path: Path) -> Path:
    path = tmp_path / "cli-test.toml"
    path.write_text(TOML, encoding="utf-8")
    return path


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_equilibrium_json_is_the_api_result(
    scenario_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, "equilibrium", str(scenario_file), "--json")
    assert code == 0, err
    data = json.loads(out)  # stdout is the JSON document and nothing else
    eq = equilibrium(load_scenario(scenario_file))
    assert data["scenario"] == "cli-test"
    assert data["alpha_deg"] == math.degrees(eq.alpha)
    assert data["beta_deg"] == math.degrees(eq.beta)
    assert data["classical_speed_error_deg"] == math.degrees(eq.classical_speed_error)
    assert data["difference_rad"] == eq.difference != 0.0


def test_equilibrium_text_in_degrees_and_arcmin(
    scenario_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, _ = run(capsys, "equilibrium", str(scenario_file))
    assert code == 0
    eq = equilibrium(load_scenario(scenario_file))
    assert f"{math.degrees(eq.beta) * 60:.6g} arcmin" in out
    assert "speed error" in out and "steady base motion" in out


def test_modes_json_and_text(scenario_file: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "modes", str(scenario_file), "--json")
    assert code == 0, err
    data = json.loads(out)
    mo = modes(load_scenario(scenario_file))
    assert data["nutation_rad_s"] == mo.nutation_angular_frequency
    assert data["nutation_hz"] == mo.nutation_frequency
    assert data["slow_rad_s"] == mo.slow_angular_frequency
    assert data["slow_period_s"] == mo.slow_period
    assert [complex(*z) for z in data["eigenvalues"]] == list(mo.eigenvalues)
    code, out, _ = run(capsys, "modes", str(scenario_file))
    assert code == 0
    assert f"{mo.nutation_frequency:.8g} Hz" in out and "stable" in out


def test_bad_scenario_file_is_one_line_on_stderr(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text(TOML.replace('speed = "100 km/h"', 'speed = "100 kg"'), encoding="utf-8")
    for command in ("equilibrium", "modes"):
        code, out, err = run(capsys, command, str(bad))
        assert code == 2 and out == ""
        assert err.count("\n") == 1 and "base.speed" in err


def test_equations_text_and_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "equations")
    assert code == 0
    assert "M(q) =" in out and "F_alpha =" in out and "F_beta =" in out
    code, out, _ = run(capsys, "equations", "--json")
    data = json.loads(out)
    assert data["mass_matrix"][0][0] == "J_e*cos(beta)**2"
    assert data["mass_matrix"][1][1] == "J_e"


def test_equations_compare_paper(capsys: pytest.CaptureFixture[str]) -> None:
    from gyrocompass.equations.paper import compare_with_paper

    code, out, _ = run(capsys, "equations", "--compare-paper", "--json")
    assert code == 0
    data = json.loads(out)
    assert data == json.loads(json.dumps(compare_with_paper().to_dict()))
    code, out, _ = run(capsys, "equations", "--compare-paper")
    assert code == 0
    assert "(9),(11) beta" in out and "dropped" in out and "sign" in out
