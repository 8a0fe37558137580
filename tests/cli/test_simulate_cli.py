"""``gyrocompass simulate``: files, JSON on stdout, exit codes, partial results."""

from __future__ import annotations

import csv
import importlib
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gyrocompass.cli import _common
from gyrocompass.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
PAPER = str(ROOT / "examples" / "paper.toml")
VOYAGE = str(ROOT / "examples" / "voyage.toml")


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def test_json_run_writes_consistent_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "paper"
    code, stdout, stderr = run(
        capsys, "simulate", PAPER, "--duration", "0.02 s", "--out", str(out), "--json"
    )
    assert code == 0, stderr
    summary = json.loads(stdout)  # stdout is the JSON document and nothing else
    assert summary["status"] == "completed"
    assert summary["t_end_s"] == 0.02 and summary["t_reached_s"] == pytest.approx(0.02, rel=1e-12)
    assert len(summary["final_state"]) == 4
    assert json.loads((out / "summary.json").read_text()) == summary
    header, data = read_csv(out / "trajectory.csv")
    assert header[0] == "t_s" and data.shape == (201, 8)  # 0.02 s at the automatic 0.1 ms
    assert data[-1, 1:5].tolist() == summary["final_state"]  # CSV and JSON: the same run
    assert (out / "trajectory.png").read_bytes()[:4] == b"\x89PNG"
    assert summary["files"]["csv"] == str(out / "trajectory.csv")
    assert stderr == ""  # a short run: no progress bar, no notes


def test_two_integrators_agree_through_the_cli(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # heyoka's Taylor method and SciPy's DOP853, both asked for 1e-14, over 0.02 s
    # (about 12 nutation periods): the final states differ by ~1e-12 relative in
    # practice; 1e-9 still catches any mix-up of inputs, columns or units.
    finals = []
    for solver in ("taylor", "dop853"):
        code, stdout, _ = run(
            capsys, "simulate", PAPER, "--duration", "0.02 s", "--solver", solver,
            "--out", str(tmp_path / solver), "--json", "--no-plots",
        )  # fmt: skip
        assert code == 0
        finals.append(json.loads(stdout)["final_state"])
    scale = [abs(x) for x in finals[0]]
    for a, b, s in zip(*finals, scale, strict=True):
        assert abs(a - b) <= 1e-9 * s


def test_human_summary_and_options(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "o"
    code, stdout, _ = run(
        capsys, "simulate", PAPER, "--duration", "5 ms", "--output-step", "0.5 ms",
        "--tolerance", "1e-12", "--solver", "dop853", "--out", str(out), "--no-plots",
    )  # fmt: skip
    assert code == 0
    assert stdout.startswith("paper: completed, t = 0.005 s of 0.005 s (dop853, tolerance 1e-12")
    assert "arcsec" in stdout and "wrote" in stdout
    # The outputs, and the hidden lock file of the directory.
    assert sorted(p.name for p in out.iterdir()) == [
        ".gyrocompass.lock",
        "summary.json",
        "trajectory.csv",
    ]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["n_samples"] == 11 and summary["output_step_s"] == 5e-4


def test_default_output_directory(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    code, _, _ = run(capsys, "simulate", PAPER, "--duration", "1 ms", "--no-plots")
    assert code == 0
    assert (tmp_path / "out" / "paper" / "trajectory.csv").is_file()
    assert _common.output_dir("North Atlantic / run 2") == Path("out/North_Atlantic_run_2")


def test_voyage_example_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # The 7-state voyage system (legs, heave, latitude following), briefly, with SciPy
    # (no compilation): the heave and Coriolis terms act from the start.
    code, stdout, err = run(
        capsys, "simulate", VOYAGE, "--duration", "0.02 s", "--solver", "dop853",
        "--out", str(tmp_path), "--json", "--no-plots",
    )  # fmt: skip
    assert code == 0, err
    summary = json.loads(stdout)
    assert summary["inputs"]["base"]["follow_latitude"] is True
    assert all(math.isfinite(x) for x in summary["final_state"])


BAD = [
    ('speed = "100 km/h"', 'speed = "100 kg"', "base.speed: expected a speed"),
    ('speed = "100 km/h"', "speed = 100", "base.speed: expected a speed"),
    ("[base]", "[base", "malformed TOML"),
    ('course = "30 deg"', 'course = "30 deg"\ncolour = "red"', "base.colour: unknown key"),
    ('latitude = "60 deg"', 'latitude = "89.5 deg"', "base.latitude: must satisfy"),
]


@pytest.mark.parametrize(("old", "new", "fragment"), BAD)
def test_bad_scenarios_exit_2_with_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], old: str, new: str, fragment: str
) -> None:
    text = Path(PAPER).read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "bad.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    code, stdout, stderr = run(capsys, "simulate", str(path), "--out", str(tmp_path / "o"))
    assert code == 2
    assert stdout == ""
    assert stderr.count("\n") == 1
    assert stderr.startswith(f"gyrocompass simulate: error: {path}: ")
    assert fragment in stderr
    assert not (tmp_path / "o").exists()  # nothing is created for a rejected input


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--duration", "1 kg"], "--duration: expected a duration (time), got '1 kg'"),
        (["--duration", "5"], "--duration: expected a duration (time) with a unit"),
        (["--solver", "euler"], "--solver: must be one of taylor, dop853, radau; got 'euler'"),
        (["--tolerance", "1"], "--tolerance: must lie in [1e-16, 1e-3]; got 1"),
        (["--output-step", "2 s"], "--output-step: must not exceed simulation.duration"),
    ],
)
def test_bad_overrides_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str], fragment: str
) -> None:
    code, stdout, stderr = run(capsys, "simulate", PAPER, "--out", str(tmp_path / "o"), *args)
    assert code == 2 and stdout == ""
    assert stderr.startswith(f"gyrocompass simulate: error: {fragment}")
    assert stderr.count("\n") == 1
    assert not (tmp_path / "o").exists()


class _InterruptingBar(_common.ProgressBar):
    """Ctrl-C arrives while the integration runs: at the first progress report."""

    def __call__(self, t: float, t_end: float) -> None:
        raise KeyboardInterrupt


def test_interrupt_writes_partial_results_and_exits_130(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(_common, "ProgressBar", _InterruptingBar)
    # 0.5 s at 0.1 ms is 5001 samples; simulate reports progress after each chunk of
    # samples, so the interrupt leaves the first chunk and stops short of the end.
    code, stdout, stderr = run(
        capsys, "simulate", PAPER, "--duration", "0.5 s", "--out", str(tmp_path), "--json"
    )
    assert code == 130
    summary = json.loads(stdout)
    assert summary["status"] == "interrupted"
    _, data = read_csv(tmp_path / "trajectory.csv")
    assert 0 < len(data) < 5001
    assert len(data) == summary["n_samples"]
    assert summary["final_time_s"] == data[-1, 0] <= summary["t_reached_s"] < 0.5
    assert (tmp_path / "trajectory.png").is_file()
    assert "interrupted at t = " in stderr and str(tmp_path) in stderr


def test_solver_failure_exits_1(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    simulate_module = importlib.import_module("gyrocompass.solvers.simulate")
    real = simulate_module._stepper

    class Failing:
        """The real stepper, failing on its second chunk as heyoka does (no samples)."""

        def __init__(self, inner: Any) -> None:
            self._inner, self.calls = inner, 0

        def __getattr__(self, name: str) -> Any:
            return getattr(self._inner, name)

        def sample(self, grid: np.ndarray, keep_going: Any = None) -> Any:
            self.calls += 1
            if self.calls == 1:
                return self._inner.sample(grid, keep_going)
            return np.empty((0, 4)), "heyoka stopped"

    monkeypatch.setattr(simulate_module, "CHUNK", 50)
    monkeypatch.setattr(simulate_module, "_stepper", lambda *a: Failing(real(*a)))
    code, stdout, stderr = run(
        capsys, "simulate", PAPER, "--duration", "0.01 s", "--out", str(tmp_path), "--no-plots"
    )
    assert code == 1
    assert "failed" in stdout and "heyoka stopped" in stdout
    assert "failed at t = " in stderr
    _, data = read_csv(tmp_path / "trajectory.csv")
    assert len(data) == 50
