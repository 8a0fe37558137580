"""``gyrocompass sweep``: a serial run, its JSON summary and plots, one-line errors."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from gyrocompass.cli.main import main
from gyrocompass.sweep import read_sweep
from sweep_files import GRID, PAPER, SIMULATE


def test_serial_sweep_writes_the_dataset_and_plots(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "grid.toml"
    path.write_text(GRID, encoding="utf-8")
    out = tmp_path / "out"
    code = main(["sweep", str(path), "--serial", "--out", str(out), "--json", "--plot"])
    assert code == 0
    summary = json.loads(capsys.readouterr().out)
    assert (summary["status"], summary["total"], summary["computed"]) == ("completed", 12, 12)
    assert len(read_sweep(out).frame) == 12
    # Two grid axes: one heat map per numeric output (the flag 'stable' included).
    names = sorted(Path(p).name for p in summary["plots"])
    assert names == [
        "equilibrium.alpha.png",
        "equilibrium.beta.png",
        "modes.nutation_frequency.png",
        "modes.stable.png",
    ]
    assert all(Path(p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in summary["plots"])
    # Run again: nothing computed, the summary says so.
    assert main(["sweep", str(path), "--serial", "--out", str(out), "--json"]) == 0
    again = json.loads(capsys.readouterr().out)
    assert (again["resumed"], again["computed"]) == (12, 0)


def test_monte_carlo_plot_is_a_scatter_per_input(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "mc.toml"
    path.write_text(
        f"""
scenario = {PAPER!r}
outputs = ["modes.nutation_frequency"]
samples = 30
seed = 1
[random]
"rotor.spin" = {{ distribution = "normal", mean = "20000 rpm", std = "500 rpm" }}
"base.speed" = {{ distribution = "uniform", low = "0 kn", high = "30 kn" }}
""",
        encoding="utf-8",
    )
    out = tmp_path / "out"
    assert main(["sweep", str(path), "--serial", "--out", str(out), "--plot"]) == 0
    text = capsys.readouterr().out
    assert "completed: 30 of 30 scenarios" in text and "(1 files)" in text
    assert (out / "_plots" / "modes.nutation_frequency.png").exists()


@pytest.mark.parametrize(
    ("body", "fragment"),
    [
        ('[grid]\n"rotor.spinn" = ["1 rpm"]', "grid.rotor.spinn: unknown key 'spinn'"),
        (
            '[grid]\n"base.latitude" = { start = 0, stop = 80, num = 3 }',
            "grid.base.latitude: expected an angle (deg or rad) with a unit",
        ),
        ('[grid]\n"base.latitude" = []', "grid.base.latitude: expected at least one value"),
    ],
)
def test_bad_sweep_file_is_one_line_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], body: str, fragment: str
) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(f'scenario = {PAPER!r}\noutputs = ["modes"]\n{body}\n', encoding="utf-8")
    assert main(["sweep", str(path), "--serial", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"gyrocompass sweep: error: {path}: ")
    assert fragment in err
    assert not (tmp_path / "out").exists()  # nothing started


def test_options_are_checked_before_any_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "grid.toml"
    path.write_text(GRID, encoding="utf-8")
    assert main(["sweep", str(path), "--workers", "0"]) == 2
    assert "--workers must be a whole number of at least 1; got 0" in capsys.readouterr().err
    assert main(["sweep", str(path), "--serial", "--workers", "2"]) == 2
    assert "cannot go with --serial" in capsys.readouterr().err
    # 100 000 worker processes once hung the local cluster's start: at most 8 per core.
    most = 8 * (os.cpu_count() or 1)
    assert main(["sweep", str(path), "--workers", str(most + 1)]) == 2
    err = capsys.readouterr().err
    assert (
        f"--workers must be at most 8 per core ({most} here)" in err and len(err.splitlines()) == 1
    )
    assert not (tmp_path / "out").exists()


def test_no_batch_integrates_one_by_one_and_resumes_only_so(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "sim.toml"
    path.write_text(SIMULATE, encoding="utf-8")
    out = tmp_path / "out"
    assert main(["sweep", str(path), "--serial", "--no-batch", "--out", str(out)]) == 0
    assert json.loads((out / "_sweep.json").read_text())["lanes"] == 1
    assert "3 of the scenarios computed have an error" in capsys.readouterr().err
    # The same directory in batch mode would mix two ways of integrating: one line.
    assert main(["sweep", str(path), "--serial", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert "batches of 1 lane(s)" in err and len(err.splitlines()) == 1
