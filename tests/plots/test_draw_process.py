"""FigureProcess: figures drawn by a process of their own, in the order sent, its
failures one line, Ctrl-C left to the sender."""

from __future__ import annotations

import signal
import time
from pathlib import Path

import pytest

from gyrocompass.plots import plot_drifts
from gyrocompass.plots.data import DriftCase
from gyrocompass.plots.draw import FigureError, FigureProcess

CASES = [DriftCase("case", 2e-3, 1e-4, {"predicted": 1.5e-3})]


def test_figures_are_drawn_in_order_and_as_in_this_process(tmp_path: Path) -> None:
    with FigureProcess() as drawing:
        drawing.draw("plot_drifts", CASES, path=tmp_path / "a.png", title="a")
        drawing.draw("plot_drifts", CASES, path=tmp_path / "b.png", title="b")
        paths = drawing.finish()
    assert paths == [tmp_path / "a.png", tmp_path / "b.png"]
    # The same bytes as drawn here: the process draws what it is sent, nothing else.
    here = plot_drifts(CASES, tmp_path / "here.png", title="a")
    assert (tmp_path / "a.png").read_bytes() == here.read_bytes()


def test_a_failed_figure_is_one_line(tmp_path: Path) -> None:
    with FigureProcess() as drawing:
        drawing.draw("plot_drifts", CASES, path=tmp_path / "a.png")
        drawing.draw("plot_drifts", "not cases", path=tmp_path / "b.png")
        drawing.draw("plot_drifts", CASES, path=tmp_path / "c.png")  # never drawn
        with pytest.raises(FigureError, match=r"^the figures could not be drawn: plot_drifts: "):
            drawing.finish()
    assert (tmp_path / "a.png").is_file() and not (tmp_path / "c.png").exists()


def test_ctrl_c_is_the_senders_and_stop_ends_the_process(tmp_path: Path) -> None:
    drawing = FigureProcess()
    process = drawing._process
    time.sleep(0.5)  # past the start, in its imports or waiting for a figure
    process.send_signal(signal.SIGINT)  # as a terminal's Ctrl-C reaches the whole group
    time.sleep(0.2)
    assert process.poll() is None  # ignored
    drawing.stop()
    assert process.returncode is not None
    drawing.stop()  # once is enough; again does nothing
