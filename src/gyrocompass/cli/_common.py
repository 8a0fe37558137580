"""Helpers shared by the command modules: scenarios, quantities, JSON, notes, progress."""

from __future__ import annotations

import re
import sys
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TextIO

from gyrocompass.io import Kind, ScenarioError, load_scenario, parse_quantity, to_json
from gyrocompass.model import Scenario


def load(path: str | Path) -> Scenario:
    """Read a scenario file; a bad file raises :class:`ScenarioError` (one line, which
    :func:`gyrocompass.cli.main.main` prints before exiting with 2)."""
    return load_scenario(path)


def quantity(text: str | None, kind: Kind, option: str) -> float | None:
    """A command-line quantity such as ``--duration "10 s"`` in SI, or None if not given.

    An error names the option: ``--duration: expected a duration (time), got '10 kg'``.
    """
    if text is None:
        return None
    try:
        return parse_quantity(text, kind, key=option)
    except ScenarioError as exc:
        raise ScenarioError(exc.detail, key=option) from None


def print_json(data: Mapping[str, Any], stream: TextIO | None = None) -> None:
    """Print ``data`` as strict JSON (non-finite numbers as null) on stdout."""
    out = sys.stdout if stream is None else stream
    out.write(to_json(data))
    out.flush()


def note(message: str) -> None:
    """A note for the user, on stderr (stdout is for results)."""
    print(message, file=sys.stderr)


def output_dir(name: str, base: str | Path = "out") -> Path:
    """``out/<name>`` with characters other than letters, digits, ``-``, ``_``, ``.``
    replaced by ``_`` (a scenario name is free text; a directory name is not)."""
    slug = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") or "scenario"
    return Path(base) / slug


class ProgressBar:
    """``progress(t, t_end)`` callback drawing a bar on stderr for long runs only.

    On a terminal the bar appears once the run has taken ``delay`` seconds and is
    redrawn at most ten times a second.  When stderr is not a terminal (CI, a pipe),
    nothing is printed unless the run takes longer than ``quiet_for`` seconds; then a
    plain line at every tenth of the run.

    Parameters
    ----------
    label
        Text in front of the bar.
    stream
        Where to draw (default ``sys.stderr``).
    delay, quiet_for
        Wall-clock seconds before anything is drawn (terminal, other stream).
    counting
        If given, progress counts these (``"points"``) instead of simulated seconds.
    """

    WIDTH = 30

    def __init__(
        self,
        label: str,
        stream: TextIO | None = None,
        *,
        delay: float = 1.0,
        quiet_for: float = 10.0,
        counting: str = "",
    ) -> None:
        self.label = label
        self.counting = counting
        self.stream = sys.stderr if stream is None else stream
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.delay = delay if self.tty else quiet_for
        self.start = time.perf_counter()
        self._last_draw = -1.0
        self._last_tenth = -1
        self._drawn = False
        self._width = 0

    def __call__(self, t: float, t_end: float) -> None:
        now = time.perf_counter()
        if now - self.start < self.delay:
            return
        fraction = min(max(t / t_end, 0.0), 1.0) if t_end > 0 else 1.0
        if self.counting:
            text = f"{self.label} {100 * fraction:5.1f}%  {t:.0f} of {t_end:.0f} {self.counting}"
        else:
            text = f"{self.label} {100 * fraction:5.1f}%  t = {t:.4g} s of {t_end:g} s"
        if self.tty:
            if now - self._last_draw < 0.1 and fraction < 1.0:
                return
            filled = round(self.WIDTH * fraction)
            bar = "#" * filled + "-" * (self.WIDTH - filled)
            line = f"[{bar}] {text}"
            # Pad to the previous length: a shorter line must not leave old characters.
            self.stream.write("\r" + line.ljust(self._width))
            self._width = len(line)
        else:
            tenth = int(10 * fraction)
            if tenth == self._last_tenth:
                return
            self._last_tenth = tenth
            self.stream.write(text + "\n")
        self.stream.flush()
        self._last_draw = now
        self._drawn = True

    def close(self) -> None:
        """End the bar's line (on a terminal), so that what follows starts clean."""
        if self._drawn and self.tty:
            self.stream.write("\n")
            self.stream.flush()
        self._drawn = False

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
