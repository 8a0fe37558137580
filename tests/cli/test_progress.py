"""The progress bar: tqdm on a terminal, a plain line per tenth elsewhere, with the time to go."""

from __future__ import annotations

import io
import time

from gyrocompass.cli import _common


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_bar_on_a_terminal() -> None:
    stream = _Tty()
    with _common.ProgressBar("run", stream, delay=0.0) as bar:
        bar(1.23456, 2000.0)
        bar(2000.0, 2000.0)  # the end is always drawn, even within tqdm's 0.1 s
    text = stream.getvalue()
    assert text.startswith("\rrun ") and text.endswith("\n")
    drawn = text.rstrip("\n").split("\r")[1:]
    assert "  0.1%" in drawn[0] and "t = 1.235 s of 2000 s" in drawn[0]
    assert "100.0%" in drawn[-1] and "t = 2000 s of 2000 s" in drawn[-1]


def test_progress_bar_stays_quiet_off_a_terminal() -> None:
    quiet = io.StringIO()
    bar = _common.ProgressBar("run", quiet)
    for i in range(101):
        bar(i / 100, 1.0)
    bar.close()
    assert quiet.getvalue() == ""  # short runs in CI print nothing

    long = io.StringIO()
    bar = _common.ProgressBar("run", long, quiet_for=0.0)
    for i in range(1001):
        bar(i / 1000, 1.0)
    lines = long.getvalue().splitlines()
    assert len(lines) == 11  # one line per tenth, 0% to 100%
    assert "\r" not in long.getvalue()
    assert "elapsed" in lines[5] and "to go]" in lines[5] and " 50.0%" in lines[5]


def test_progress_line_shows_the_time_to_go() -> None:
    """Half-way after 10 s: tqdm's estimate of the rest is 10 s."""
    stream = io.StringIO()
    bar = _common.ProgressBar("run", stream, quiet_for=0.0)
    bar.start = time.perf_counter() - 10.0
    bar(0.5, 1.0)
    assert "[00:10 elapsed, 00:10 to go]" in stream.getvalue()


def test_progress_bar_waits_for_its_delay() -> None:
    stream = _Tty()
    bar = _common.ProgressBar("run", stream, delay=60.0)
    bar(0.5, 1.0)
    assert stream.getvalue() == ""
    bar.start = time.perf_counter() - 61.0
    bar(0.5, 1.0)
    bar.close()
    assert "50.0%" in stream.getvalue()
