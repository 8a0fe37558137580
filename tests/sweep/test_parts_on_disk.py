"""A sweep's part files on a hostile disk: damaged parts found on resume and computed
again, a part that cannot be written, a second run into the same directory, plots that
cannot be written."""

from __future__ import annotations

import errno
import os
import shutil
from pathlib import Path
from typing import Any

import pandas as pd
import pytest

from full_disk import NO_SPACE, temporaries
from gyrocompass import InputError
from gyrocompass._files import DirectoryLock
from gyrocompass.cli.main import main
from gyrocompass.sweep import read_sweep, sweep
from gyrocompass.sweep import run as sweep_run


@pytest.fixture
def whole(grid_file: Path, tmp_path: Path) -> pd.DataFrame:
    """The rows of the grid sweep computed straight through (6 parts of 2 points)."""
    sweep(grid_file, tmp_path / "whole", serial=True)
    return read_sweep(tmp_path / "whole").frame


def _resumed_after(damage: Any, grid_file: Path, tmp_path: Path) -> tuple[Any, Path]:
    out = tmp_path / "out"
    sweep(grid_file, out, serial=True)
    damage(out)
    with pytest.warns(UserWarning) as caught:
        run = sweep(grid_file, out, serial=True)
    (warning,) = caught
    return run, Path(str(warning.message))


def test_a_truncated_part_is_said_so_and_computed_again(
    grid_file: Path, tmp_path: Path, whole: pd.DataFrame
) -> None:
    def truncate(out: Path) -> None:
        part = out / "part-000002.parquet"
        part.write_bytes(part.read_bytes()[:100])  # a disk that filled while it was written

    run, message = _resumed_after(truncate, grid_file, tmp_path)
    assert str(message).startswith(
        f"1 damaged part(s) in {tmp_path / 'out'} are computed again: part-000002.parquet ("
    )
    # It was trusted ("completed"), and reading the results then failed.
    assert (run.status, run.resumed, run.computed) == ("completed", 10, 2)
    assert [c for c, _ in run.recomputed] == [2]
    pd.testing.assert_frame_equal(read_sweep(tmp_path / "out").frame, whole)


def test_a_part_holding_other_points_is_computed_again(
    grid_file: Path, tmp_path: Path, whole: pd.DataFrame
) -> None:
    def swap(out: Path) -> None:  # a readable file under the wrong name
        shutil.copyfile(out / "part-000001.parquet", out / "part-000004.parquet")

    run, message = _resumed_after(swap, grid_file, tmp_path)
    assert "part-000004.parquet (it does not hold points 8-9)" in str(message)
    assert (run.resumed, run.computed) == (10, 2)
    pd.testing.assert_frame_equal(read_sweep(tmp_path / "out").frame, whole)


def test_read_sweep_names_a_part_it_cannot_read(grid_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    sweep(grid_file, out, serial=True)
    (out / "part-000003.parquet").write_bytes(b"not parquet")
    with pytest.raises(InputError, match=r"part-000003\.parquet cannot be read \(.*run the sweep"):
        read_sweep(out)


def _disk_fills_after(monkeypatch: pytest.MonkeyPatch, parts: int) -> None:
    real = sweep_run.atomic_write_bytes
    left = [parts]

    def write(path: Any, data: bytes) -> Any:
        if left[0] == 0:
            raise OSError(errno.ENOSPC, NO_SPACE, str(path))
        left[0] -= 1
        return real(path, data)

    monkeypatch.setattr(sweep_run, "atomic_write_bytes", write)


def test_a_part_that_cannot_be_written_stops_the_sweep_keeping_the_others(
    grid_file: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, whole: pd.DataFrame
) -> None:
    out = tmp_path / "out"
    _disk_fills_after(monkeypatch, 2)
    run = sweep(grid_file, out, serial=True)
    assert (run.status, run.computed) == ("incomplete", 4)
    assert run.write_error == f"part-000002.parquet could not be written ({NO_SPACE})"
    assert run.message == (
        f"incomplete: 4 of 12 scenarios in {out}; stopped: part-000002.parquet could not be "
        f"written ({NO_SPACE}); run again once it can be"
    )
    assert sorted(p.name for p in out.glob("part-*")) == [
        "part-000000.parquet",
        "part-000001.parquet",
    ]
    assert temporaries(out) == []
    monkeypatch.undo()
    again = sweep(grid_file, out, serial=True)
    assert (again.status, again.resumed, again.computed) == ("completed", 4, 8)
    pd.testing.assert_frame_equal(read_sweep(out).frame, whole)


def test_the_command_on_a_full_disk_is_one_line_and_status_1(
    grid_file: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    _disk_fills_after(monkeypatch, 1)
    out = tmp_path / "out"
    assert main(["sweep", str(grid_file), "--serial", "--no-progress", "--out", str(out)]) == 1
    captured = capsys.readouterr()
    assert captured.err == ""
    assert captured.out.startswith(
        f"sweep grid: incomplete: 2 of 12 scenarios in {out}; stopped: part-000001.parquet "
        f"could not be written ({NO_SPACE})"
    )


def test_a_second_sweep_into_the_same_directory_is_refused(grid_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    with DirectoryLock(out):  # a first run is writing it
        with pytest.raises(
            InputError,
            match=rf"is in use by another gyrocompass run \(locked by process {os.getpid()}\)",
        ):
            sweep(grid_file, out, serial=True)
        assert list(out.glob("part-*")) == []
    assert sweep(grid_file, out, serial=True).status == "completed"  # once it is done


def test_plots_that_cannot_be_written_are_one_line(
    grid_file: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import gyrocompass.sweep as sweeps

    out = tmp_path / "out"
    plots = out / "_plots"

    def read_only(table: Any, folder: Any) -> list[Path]:
        raise OSError(errno.EROFS, os.strerror(errno.EROFS), str(plots))

    monkeypatch.setattr(sweeps, "plot_sweep", read_only)
    code = main(["sweep", str(grid_file), "--serial", "--no-progress", "--out", str(out), "--plot"])
    assert code == 1
    assert capsys.readouterr().err.splitlines() == [
        f"gyrocompass sweep: error: {plots}: Read-only file system"
    ]
    assert read_sweep(out).complete  # the results are kept


def test_a_directory_in_a_parts_place_is_refused_before_any_part_is_removed(
    grid_file: Path, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    sweep(grid_file, out, serial=True)
    (out / "part-000001.parquet").write_bytes(b"")  # damaged
    (out / "part-000004.parquet").unlink()
    (out / "part-000004.parquet").mkdir()  # not the sweep's to remove
    with pytest.raises(InputError, match=r"part-000004\.parquet' is not a part file"):
        sweep(grid_file, out, serial=True)
    assert (out / "part-000001.parquet").exists()  # left for the run that warns of it


@pytest.mark.parametrize("text", ["[1, 2]", '"a string"'])
def test_a_manifest_that_is_not_an_object_is_one_line(
    grid_file: Path, tmp_path: Path, text: str
) -> None:
    out = tmp_path / "out"
    sweep(grid_file, out, serial=True)
    (out / "_sweep.json").write_text(text)
    with pytest.raises(InputError, match=r"cannot read .*_sweep\.json \(not a sweep's manifest\)"):
        sweep(grid_file, out, serial=True)
    with pytest.raises(InputError, match="not a sweep's results directory"):
        read_sweep(out)
