"""Helpers shared by the command modules: scenarios, quantities, JSON, notes, output
directories, progress."""

from __future__ import annotations

import math
import re
import sys
import time
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from gyrocompass._files import (
    AtomicFile,
    DirectoryBusyError,
    DirectoryLock,
    LockFileError,
    remove_dead_temporaries,
)
from gyrocompass._files import (
    staging_directory as staging_directory,  # for the commands that stage a report
)
from gyrocompass.cli._signals import STOP_SIGNALS as STOP_SIGNALS
from gyrocompass.cli._signals import Aborted as Aborted
from gyrocompass.cli._signals import signals_deferred as signals_deferred
from gyrocompass.cli._signals import signals_interrupt as signals_interrupt
from gyrocompass.io.errors import ScenarioError
from gyrocompass.model import InputError, Scenario
from gyrocompass.model.scenario import MAX_RUN_TIME as MAX_RUN_TIME

if TYPE_CHECKING:
    from gyrocompass.io.units import Kind


def load(path: str | Path, *, simulation: bool = True) -> Scenario:
    """Read a scenario file (without its ``[simulation]`` table if not ``simulation``);
    a bad file raises :class:`ScenarioError` (one line, which
    :func:`gyrocompass.cli.main.main` prints before exiting with 2)."""
    from gyrocompass.io import load_scenario  # pint: only for the commands that read files

    return load_scenario(named(str(path), "SCENARIO.toml"), simulation=simulation)


def quantity(text: str | None, kind: Kind, option: str) -> float | None:
    """A command-line quantity such as ``--duration "10 s"`` in SI, or None if not given.

    An error names the option: ``--duration: expected a duration (time), got '10 kg'``.
    """
    if text is None:
        return None
    from gyrocompass.io import parse_quantity

    try:
        return parse_quantity(text, kind, key=option)
    except ScenarioError as exc:
        raise ScenarioError(exc.detail, key=option) from None


def named(text: str, option: str, kind: str = "file") -> Path:
    """The ``kind`` (file, directory) that ``option`` names; an empty name is refused
    (it would otherwise mean the current directory, or no file at all)."""
    if not text.strip():
        raise InputError(f"{option} must name a {kind}; got {text!r}")
    return Path(text)


def out_option(text: str | None, option: str, default: Path) -> tuple[Path, str]:
    """The directory ``option`` names, or ``default`` when it is not given, with what
    to call it in an error (:func:`prepare_output`'s ``what``)."""
    if text is None:
        what = "the default output directory (from the scenario's name; choose one with --out)"
        return default, what
    return named(text, option, "directory"), option


@contextmanager
def options_named(keys: Mapping[str, str]) -> Iterator[None]:
    """Within the block, an :class:`InputError` that the model raises about one of the
    keys of ``keys`` (``"excitation.angular_frequency must be positive; got 0 rad/s"``)
    names instead the option that set it (``"--frequency: must be positive; got 0
    rad/s"``): the user typed the option, not the key."""
    try:
        yield
    except InputError as exc:
        message = str(exc)
        for key, option in keys.items():
            if message.startswith((key + " ", key + ":")):
                rule = message[len(key) :].lstrip(": ")
                raise InputError(f"{option}: {rule}") from None
        raise


#: The default --max-run-time (MAX_RUN_TIME, s) of the commands that estimate their
#: cost first, as their help and messages print it.
MAX_RUN_TIME_TEXT = "24 h"


def max_run_time(text: str | None) -> float:
    """``--max-run-time`` in s (:data:`MAX_RUN_TIME` when not given); a limit that no
    run can meet (zero, negative, not finite) is refused naming the option."""
    limit = quantity(text, "time", "--max-run-time")
    if limit is None:
        return MAX_RUN_TIME
    if not (math.isfinite(limit) and limit > 0.0):
        raise InputError(f"--max-run-time must be a positive, finite duration; got {text!r}")
    return limit


def wall_time(seconds: float) -> str:
    """A wall-clock duration in the unit a person reads best."""
    if not math.isfinite(seconds):
        return "forever"
    for unit, size in (("years", 3.15576e7), ("days", 86400.0), ("h", 3600.0), ("min", 60.0)):
        if seconds >= 2 * size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:.2g} s"


def print_json(data: Mapping[str, Any], stream: TextIO | None = None) -> None:
    """Print ``data`` as strict JSON (non-finite numbers as null) on stdout."""
    from gyrocompass.io.export import to_json

    out = sys.stdout if stream is None else stream
    out.write(to_json(data))
    out.flush()


def note(message: str) -> None:
    """A note for the user, on stderr (stdout is for results)."""
    print(message, file=sys.stderr)


#: Longest directory name made from a scenario's name (most file systems allow 255 bytes).
MAX_SLUG = 80


def output_dir(name: str, base: str | Path = "out") -> Path:
    """``out/<name>`` with characters other than letters, digits, ``-``, ``_``, ``.``
    replaced by ``_`` (a scenario name is free text; a directory name is not), and cut
    to :data:`MAX_SLUG` characters."""
    slug = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._")[:MAX_SLUG].strip("._")
    return Path(base) / (slug or "scenario")


def prepare_output(directory: Path, names: Sequence[str], what: str) -> DirectoryLock:
    """Make ``directory``, check that files can be written into it and that none of
    ``names`` is in the way (a directory of that name), and lock it against a second
    run; all before any work, so that a run never ends unable to save its results.

    ``what`` names the directory in errors (``"--out"``, or the default directory
    and where it comes from).  Returns the held lock; a problem raises
    :class:`InputError` (one line).
    """

    def refuse(rule: str) -> InputError:
        return InputError(f"{what} {rule}; got {str(directory)!r}")

    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise refuse(f"must be a directory that can be created ({exc.strerror})") from None
    for name in names:
        if (directory / name).is_dir():
            raise refuse(f"must not hold a directory named {name!r}, which the results replace")
    try:
        AtomicFile(directory / ".write-test").discard()  # the directory takes new files
        return DirectoryLock(directory).acquire()
    except DirectoryBusyError as exc:
        raise refuse(f"is in use by another gyrocompass run ({exc}); wait for it to end") from None
    except LockFileError as exc:
        raise refuse(f"cannot be locked: {exc.strerror}") from None
    except OSError as exc:
        raise refuse(f"must be a directory where files can be written ({exc.strerror})") from None


def output_file(text: str, option: str) -> Path:
    """The file ``option`` names, checked before any work: not a directory, in a
    directory that exists and takes new files (the file is written atomically beside
    itself once the work is done).  The temporary files that killed runs left in that
    directory are removed."""
    path = Path(text)

    def refuse(rule: str) -> InputError:
        return InputError(f"{option} {rule}; got {text!r}")

    if path.is_dir():
        raise refuse("must name a file, not a directory")
    parent = path.parent
    if not parent.is_dir():
        raise refuse(f"must be in a directory that exists ({str(parent)!r} does not)")
    try:
        AtomicFile(parent / ".write-test").discard()
    except OSError as exc:
        raise refuse(
            f"must be in a directory where files can be written ({exc.strerror})"
        ) from None
    remove_dead_temporaries(parent)  # what a killed run left of this file
    return path


def remove_stale(directory: Path, names: Sequence[str], written: Sequence[str]) -> list[str]:
    """Remove the files of ``names`` that this run did not write (left by an earlier
    run with other options); returns the names removed."""
    removed = []
    for name in names:
        path = directory / name
        if name not in written and path.is_file():
            path.unlink(missing_ok=True)
            removed.append(name)
    return removed


class ProgressBar:
    """``progress(t, t_end)`` callback drawing a bar with the time to go, for long runs only.

    On a terminal, a :mod:`tqdm` bar appears once the run has taken ``delay``
    seconds.  When stderr is not a terminal (CI, a pipe, a batch job's log), nothing is
    printed unless the run takes longer than ``quiet_for`` seconds; then a plain line at
    every tenth of the run, in tqdm's format.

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
        what = (
            f"{{n:.0f}} of {{total:.0f}} {counting}" if counting else "t = {n:.4g} s of {total:g} s"
        )
        self.format = "{desc} {percentage:5.1f}%|{bar:30}| " + what + " [{elapsed}<{remaining}]"
        self.line = (
            "{desc} {percentage:5.1f}%  " + what + "  [{elapsed} elapsed, {remaining} to go]"
        )
        self.stream = sys.stderr if stream is None else stream
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.delay = delay if self.tty else quiet_for
        self.start = time.perf_counter()
        self._bar: Any = None
        self._last_tenth = -1

    def __call__(self, t: float, t_end: float) -> None:
        now = time.perf_counter()
        if now - self.start < self.delay:
            return
        t = min(max(t, 0.0), t_end)
        if self.tty:
            if self._bar is None:
                from tqdm import tqdm

                self._bar = tqdm(
                    total=t_end,
                    initial=t,
                    desc=self.label,
                    file=self.stream,
                    bar_format=self.format,
                    mininterval=0.1,
                    leave=True,
                )
            self._bar.update(t - self._bar.n)
            if t >= t_end:
                self._bar.refresh()  # the end is always drawn
            return
        tenth = int(10 * t / t_end) if t_end > 0 else 10
        if tenth != self._last_tenth:
            from tqdm import tqdm

            self._last_tenth = tenth
            line = tqdm.format_meter(
                n=t, total=t_end, elapsed=now - self.start, prefix=self.label, bar_format=self.line
            )
            self.stream.write(line + "\n")
            self.stream.flush()

    def close(self) -> None:
        """End the bar's line (on a terminal), so that what follows starts clean."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
