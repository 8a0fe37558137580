"""The stability chart's checkpoint on a hostile disk: a damaged file is said so and
its points computed again; a file that cannot be written stops the chart with one line
(the command: exit status 1) saying how many points it still holds."""

from __future__ import annotations

import errno
import io
import os
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from full_disk import NO_SPACE
from gyrocompass.analysis import modes
from gyrocompass.analysis.stability import CheckpointError
from gyrocompass.analysis.stability import chart as chart_module
from gyrocompass.analysis.stability.chart import NOT_COMPUTED, stability_chart
from gyrocompass.cli.main import main
from gyrocompass.paper import example

ROOT = Path(__file__).resolve().parents[3]
PAPER = ROOT / "examples" / "paper.toml"


def _small_chart(**kw: Any) -> Any:
    """3 amplitudes x 5 frequencies across the principal tongue, in this process."""
    sc = example.paper_scenario()
    wn = modes(sc).nutation_angular_frequency
    freqs = 2.0 * wn + np.linspace(-6e-4, 6e-4, 5)
    return stability_chart(sc, "heave", freqs, [0.0, 5.0, 10.0], workers=1, **kw)


@pytest.fixture(scope="module")
def straight() -> Any:
    return _small_chart()


def _same(a: Any, b: Any) -> None:
    # One process, the same compiled integrator and points: the same numbers.
    np.testing.assert_array_equal(a.verdicts, b.verdicts)
    np.testing.assert_array_equal(a.multipliers, b.multipliers)


def test_a_truncated_checkpoint_is_said_so_and_computed_again(
    tmp_path: Path, straight: Any
) -> None:
    path = tmp_path / "chart.npz"
    _small_chart(checkpoint=path)
    path.write_bytes(path.read_bytes()[:1000])  # a disk that filled during a rewrite
    with pytest.warns(UserWarning, match=r"chart\.npz is damaged \(.*\); its points are computed"):
        again = _small_chart(checkpoint=path)
    assert again.complete and again.resumed == 0
    _same(again, straight)


def test_a_checkpoint_with_arrays_of_the_wrong_shape_is_computed_again(
    tmp_path: Path, straight: Any
) -> None:
    path = tmp_path / "chart.npz"
    _small_chart(checkpoint=path)
    with np.load(path) as data:
        arrays = {name: data[name] for name in data.files}
    arrays["verdicts"] = arrays["verdicts"][:, :2]  # the key matches, the arrays do not
    with open(path, "wb") as f:
        np.savez(f, **arrays)
    with pytest.warns(UserWarning, match=r"its 'verdicts' is int64\[3, 2\], not int64\[3, 5\]"):
        again = _small_chart(checkpoint=path)
    assert again.complete and again.resumed == 0
    _same(again, straight)


def test_a_checkpoint_of_another_chart_is_still_refused(tmp_path: Path) -> None:
    from gyrocompass import InputError

    path = tmp_path / "chart.npz"
    _small_chart(checkpoint=path)
    sc = example.paper_scenario()
    wn = modes(sc).nutation_angular_frequency
    with pytest.raises(InputError, match="belongs to another chart"):
        stability_chart(sc, "heave", [2.0 * wn], [1.0], workers=1, checkpoint=path)


def _disk_fills_after(monkeypatch: pytest.MonkeyPatch, writes: int) -> None:
    """The checkpoint's first ``writes`` writes fit; the disk is full from then on.
    Every batch of points is saved (not every 2 s), so that the test does not depend
    on the machine's speed."""
    real = chart_module._save
    left = [writes]

    def write(path: Any, key: str, arrays: Any) -> None:
        if left[0] == 0:
            raise OSError(errno.ENOSPC, NO_SPACE)
        left[0] -= 1
        real(path, key, arrays)

    monkeypatch.setattr(chart_module, "CHECKPOINT_EVERY", 0.0)
    monkeypatch.setattr(chart_module, "CHECKPOINT_SHARE", 0.0)
    monkeypatch.setattr(chart_module, "_save", write)


def test_a_checkpoint_that_cannot_be_written_stops_the_chart_keeping_the_last_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, straight: Any
) -> None:
    path = tmp_path / "chart.npz"
    _disk_fills_after(monkeypatch, 1)  # the first batch of 4 points is saved
    with pytest.raises(CheckpointError) as caught:
        _small_chart(checkpoint=path)
    assert str(caught.value) == (
        f"the checkpoint {path} could not be written ({NO_SPACE}); the chart stopped after "
        "8 of 15 points; the checkpoint holds 4 of them, which a rerun resumes from"
    )
    with np.load(path) as data:
        assert int(np.sum(data["verdicts"] != NOT_COMPUTED)) == 4
    monkeypatch.undo()  # room again: the rerun resumes from the 4 points
    again = _small_chart(checkpoint=path)
    assert again.complete and again.resumed == 4
    _same(again, straight)


def _command(out: Path) -> list[str]:
    """A 3x2 chart across the principal tongue, in this process, into ``out``."""
    wn = modes(example.paper_scenario()).nutation_angular_frequency
    frequency = f"{2 * wn - 6e-4!r}..{2 * wn + 6e-4!r} rad/s"
    return [
        *("stability", str(PAPER), "--axis", "heave", "--grid", "3x2", "--workers", "1"),
        *("--frequency", frequency, "--amplitude", "0..10 m/s^2"),
        *("--out", str(out), "--no-plots"),
    ]


def test_stability_on_a_full_disk_is_one_line_and_status_1(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    _disk_fills_after(monkeypatch, 0)
    code = main(_command(tmp_path))
    err = capsys.readouterr().err
    assert code == 1
    assert err.splitlines() == [
        f"gyrocompass stability: error: the checkpoint {tmp_path / 'stability.checkpoint.npz'} "
        f"could not be written ({NO_SPACE}); the chart stopped after 4 of 6 points; none "
        "could be kept"
    ]
    assert sorted(os.listdir(tmp_path)) == [".gyrocompass.lock"]


def test_stability_outputs_that_cannot_be_written_point_at_the_checkpoint(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import gyrocompass.io.stability as chart_files

    def full(chart: Any, path: Any) -> Any:
        raise OSError(errno.ENOSPC, NO_SPACE, str(path))

    monkeypatch.setattr(chart_files, "write_chart_csv", full)
    argv = _command(tmp_path)
    assert main(argv) == 1
    checkpoint = tmp_path / "stability.checkpoint.npz"
    assert capsys.readouterr().err.splitlines() == [
        f"gyrocompass stability: error: {tmp_path / 'stability.csv'} could not be written "
        f"({NO_SPACE}); the 6 points computed are in {checkpoint}, from which a rerun writes "
        "the chart"
    ]
    monkeypatch.undo()
    assert main([*argv, "--json"]) == 0
    assert '"resumed_cells": 6' in capsys.readouterr().out


def test_a_complete_chart_whose_last_checkpoint_fails_is_returned(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, straight: Any
) -> None:
    path = tmp_path / "chart.npz"
    _disk_fills_after(monkeypatch, 0)
    monkeypatch.setattr(chart_module, "CHECKPOINT_EVERY", 1e9)  # only the final write
    with pytest.warns(UserWarning, match=r"could not be written .*; the chart is complete"):
        chart = _small_chart(checkpoint=path)
    assert chart.complete and not path.exists()
    _same(chart, straight)


def _npy() -> bytes:
    """A plain ``.npy`` array, which ``numpy.load`` reads as well as an archive."""
    buf = io.BytesIO()
    np.save(buf, np.arange(3))
    return buf.getvalue()


@pytest.mark.parametrize(
    ("content", "reason"),
    [
        (b"", "No data left in file"),
        (b"hello\n", "This file contains pickled (object) data"),
        (_npy(), "it is not a chart's checkpoint"),
    ],
    ids=["empty", "text", "npy"],
)
def test_a_checkpoint_that_is_not_one_is_computed_again(
    tmp_path: Path, straight: Any, content: bytes, reason: str
) -> None:
    path = tmp_path / "chart.npz"
    path.write_bytes(content)
    with pytest.warns(UserWarning, match=rf"is damaged \({re.escape(reason)}\); its points"):
        again = _small_chart(checkpoint=path)
    assert again.complete and again.resumed == 0
    _same(again, straight)
