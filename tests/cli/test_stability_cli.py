"""``gyrocompass stability``: one point prints its multipliers, a chart writes its files,
bad inputs give one error line before any work."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.analysis import modes
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario

PAPER = Path(__file__).resolve().parents[2] / "examples" / "paper.toml"


def _principal() -> float:
    return 2.0 * modes(load_scenario(PAPER)).nutation_angular_frequency


def test_single_point_prints_multipliers(capsys: pytest.CaptureFixture[str]) -> None:
    nu = _principal()
    code = main(
        [
            "stability",
            str(PAPER),
            "--frequency",
            f"{nu!r} rad/s",
            "--amplitude",
            "5 m/s^2",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["verdict"] == "unstable"
    moduli = sorted(out["multiplier_moduli"])
    # Reciprocal pairs: the smallest times the largest is 1 (conservative system).
    assert moduli[0] * moduli[-1] == pytest.approx(1.0, abs=1e-12)
    assert out["largest_exponent_1_s"] > 0.0


def test_chart_writes_csv_npz_json_png(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    nu = _principal()
    code = main(
        [
            "stability",
            str(PAPER),
            "--frequency",
            f"{nu - 6e-4!r}..{nu + 6e-4!r} rad/s",
            "--amplitude",
            "0..10 m/s^2",
            "--grid",
            "3x2",
            "--workers",
            "1",
            "--out",
            str(tmp_path),
            "--json",
        ]
    )
    summary = json.loads(capsys.readouterr().out)
    assert code == 0 and summary["complete"] and summary["grid"] == [2, 3]
    for name in ("stability.csv", "stability.npz", "stability.json", "stability.png"):
        assert (tmp_path / name).stat().st_size > 0
    assert not (tmp_path / "stability.checkpoint.npz").exists()
    with np.load(tmp_path / "stability.npz") as data:
        assert data["verdicts"].shape == (2, 3) and data["verdicts"][1, 1] == 1
    meta = json.loads((tmp_path / "stability.json").read_text())
    assert meta["inputs"]["axis"] == "heave" and len(meta["inputs"]["frequencies_rad_s"]) == 3
    assert summary["regions"][0]["resonance"] == "2wn/1"
    assert len((tmp_path / "stability.csv").read_text().splitlines()) == 1 + 6
    # The averaging's tongue is drawn over the Floquet cells.
    assert summary["predicted_boundaries"] == ["principal 2ω[nutation]"]


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (
            ["--frequency", "8000..7000 rad/s", "--amplitude", "0..1 m/s^2", "--grid", "4x4"],
            "--frequency range must increase",
        ),
        (
            ["--frequency", "7000..8000 rad/s", "--amplitude", "0..1 m/s^2", "--grid", "0x4"],
            "--grid: sizes must be positive integers; got 0x4",
        ),
        (
            ["--frequency", "7000..8000 rad/s", "--amplitude", "0..1 m/s^2", "--grid=-2x4"],
            "--grid: sizes must be positive integers",
        ),
        (
            ["--frequency", "7000..8000 rad/s", "--amplitude", "0..1", "--grid", "4x4"],
            "--amplitude",
        ),
        (["--frequency", "7000 Hz", "--amplitude", "1 m/s^2"], "Hz is ambiguous"),
        (["--frequency", "7000 rad/s", "--amplitude", "1 deg", "--axis", "heave"], "--amplitude"),
        (["--frequency", "7000..8000 rad/s", "--amplitude", "1 m/s^2"], "both be ranges"),
    ],
)
def test_bad_inputs_one_line(
    args: list[str], fragment: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(["stability", str(PAPER), "--out", str(tmp_path / "x"), *args])
    err = capsys.readouterr().err.strip()
    assert code == 2 and fragment in err and len(err.splitlines()) == 1
    assert not (tmp_path / "x").exists()  # nothing written before the inputs are checked


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        # One period spans 1e33 nutation periods: decades, and the hint to use --slow.
        (
            ["--frequency", "1e-30 rad/s", "--amplitude", "1 m/s^2"],
            "--frequency: the analysis is estimated to take",
        ),
        # The pendulum under 1e30 m/s^2 swings at 6e14 rad/s.
        (
            ["--frequency", "100 rad/s", "--amplitude", "1e30 m/s^2"],
            "--amplitude: the analysis is estimated to take",
        ),
        # 4e6 points of 9e4 Taylor steps each (a grid beyond 4e6 cells is refused for
        # its memory: tests/analysis/stability/test_chart_memory.py).
        (
            ["--frequency", "1..2 rad/s", "--amplitude", "0..1 m/s^2", "--grid", "2000x2000"],
            "--grid: the analysis is estimated to take",
        ),
        # The scaled instrument's nutation still runs 1e30 times over one period.
        (
            ["--frequency", "1e-30 rad/s", "--amplitude", "1 m/s^2", "--slow"],
            "--frequency: the analysis is estimated to take",
        ),
    ],
    ids=["slow-frequency", "amplitude", "grid", "slow-analysis"],
)
def test_analyses_out_of_reach_are_refused_before_any_work(
    args: list[str], fragment: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(["stability", str(PAPER), "--out", str(tmp_path / "x"), *args])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err
    assert fragment in err and "more than --max-run-time 24 h" in err
    assert not (tmp_path / "x").exists()


def test_a_failed_analysis_is_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    # At 1e30 rad/s the excitation's Taylor coefficients overflow at the first step.
    code = main(["stability", str(PAPER), "--frequency", "1e30 rad/s", "--amplitude", "1 m/s^2"])
    err = capsys.readouterr().err.strip()
    assert code == 1 and len(err.splitlines()) == 1
    assert "the Floquet analysis of heave 1 at nu = 1e+30 rad/s failed: heyoka stopped" in err


def test_the_output_directory_is_checked_before_the_chart(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # A directory where a result file goes: refused before the chart, not a traceback
    # once it is computed.
    (tmp_path / "stability.csv").mkdir()
    args = ["--frequency", "7296..7297 rad/s", "--amplitude", "0..10 m/s^2", "--grid", "3x2"]
    code = main(["stability", str(PAPER), *args, "--out", str(tmp_path)])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert "--out must not hold a directory named 'stability.csv'" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["stability.csv"]


def test_a_rerun_without_plots_removes_the_old_figure(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["stability", str(PAPER), "--frequency", "7296..7297 rad/s"]
    args += ["--amplitude", "0..10 m/s^2", "--grid", "2x2", "--out", str(tmp_path)]
    assert main(args) == 0
    assert (tmp_path / "stability.png").is_file()
    capsys.readouterr()
    assert main([*args, "--no-plots"]) == 0
    assert not (tmp_path / "stability.png").exists()
    assert "removed stability.png of an earlier run" in capsys.readouterr().err
