"""Commands on a full disk, with a lock file turned into a link, after a killed run: one
line and exit status 1 (2 before any work), what was computed kept where it can be, no
temporary file left behind."""

from __future__ import annotations

import errno
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from full_disk import NO_SPACE, fill_disk, small_tmpfs, temporaries
from gyrocompass._files import DirectoryLock
from gyrocompass.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "examples" / "paper.toml"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_simulate_on_a_full_disk_says_what_was_lost_and_leaves_no_temporary_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # 20 kB: the CSV's first rows fit, the rest of the 2000 samples (~400 kB) do not;
    # the failure comes when a buffer is flushed, and again when the file is closed.
    fill_disk(monkeypatch, 20_000)
    code, out, err = run(
        capsys, "simulate", str(PAPER), "--out", str(tmp_path), "--no-plots", "--json"
    )
    assert code == 1
    assert "Traceback" not in err and "During handling" not in err
    summary = json.loads(out)
    assert summary["status"] == "failed"
    assert summary["lost"][0].startswith(f"trajectory.csv ({NO_SPACE}")
    # One line, however many outputs were lost.
    assert err.splitlines() == [f"gyrocompass simulate: not written: {'; '.join(summary['lost'])}"]
    assert temporaries(tmp_path) == []  # the partial CSV does not keep the disk full
    assert not (tmp_path / "trajectory.csv").exists()


def test_simulate_on_a_real_full_tmpfs(tmp_path: Path) -> None:
    # The measured case, end to end in a process of its own: a 200 kB tmpfs.
    with small_tmpfs(tmp_path / "disk") as disk:
        out = disk / "o"
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "gyrocompass.cli.main",
                "simulate",
                str(PAPER),
                "--out",
                str(out),
            ],
            capture_output=True,
            text=True,
            timeout=300,
            env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)},
        )
        assert done.returncode == 1, done.stderr
        assert "Traceback" not in done.stderr
        assert "not written: trajectory.csv (No space left on device" in done.stderr
        assert temporaries(out) == []
        assert done.stdout.startswith("paper: failed")  # the summary is printed


def test_a_killed_runs_temporary_file_is_removed_by_the_next_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()  # a process id no longer in use, as a SIGKILLed run's
    left = tmp_path / f".trajectory.csv.{child.pid}.0badc0de.tmp"
    left.write_bytes(b"t_s,alpha_rad\n" * 1000)
    code, _, err = run(
        capsys, "simulate", str(PAPER), "--duration", "1 ms", "--out", str(tmp_path), "--no-plots"
    )
    assert code == 0, err
    assert temporaries(tmp_path) == []


def test_simulate_refuses_a_lock_file_that_is_a_link(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    victim = tmp_path / "victim.txt"
    victim.write_text("precious\n")
    out = tmp_path / "out"
    out.mkdir()
    (out / DirectoryLock.NAME).symlink_to("../victim.txt")
    code, _, err = run(capsys, "simulate", str(PAPER), "--duration", "1 ms", "--out", str(out))
    assert code == 2
    assert err.splitlines() == [
        "gyrocompass simulate: error: --out cannot be locked: its lock file .gyrocompass.lock "
        "is a symbolic link (to '../victim.txt'), which a lock must not write; remove it; "
        f"got {str(out)!r}"
    ]
    assert victim.read_text() == "precious\n"  # it was overwritten with the pid
    assert not (out / "trajectory.csv").exists()


def test_an_output_file_that_cannot_be_written_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # errors --plot: the figure is written after the table is computed; a read-only
    # directory there (a remount) was a traceback.
    import gyrocompass.plots.errors as figures

    target = tmp_path / "speed.png"

    def read_only(*args: Any, **kwargs: Any) -> Path:
        raise OSError(errno.EROFS, os.strerror(errno.EROFS), str(target))

    monkeypatch.setattr(figures, "plot_speed_errors", read_only)
    scenario = ROOT / "examples" / "certify-small.toml"
    code, _, err = run(capsys, "errors", str(scenario), "--plot", str(target))
    assert code == 1
    assert err.splitlines() == [f"gyrocompass errors: error: {target}: Read-only file system"]


def test_a_killed_runs_temporary_figure_is_removed_by_the_next_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # errors --plot FILE takes no directory lock: the check of FILE's directory cleans.
    import gyrocompass.plots.errors as figures

    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    left = tmp_path / f".speed.png.{child.pid}.0badc0de.tmp"
    left.write_bytes(b"\x89PNG" * 1000)
    monkeypatch.setattr(figures, "plot_speed_errors", lambda table, path: Path(path))
    scenario = ROOT / "examples" / "certify-small.toml"
    assert run(capsys, "errors", str(scenario), "--plot", str(tmp_path / "speed.png"))[0] == 0
    assert temporaries(tmp_path) == []
