"""The stop signals of the command line: SIGINT (Ctrl-C), SIGTERM (a batch scheduler,
``kill``, ``timeout``) and SIGHUP (a closed terminal), handled alike by every command
from the script's first line to its last.

Four stages, one handler each:

* While the script imports the command line (:func:`at_start`, installed by
  :mod:`gyrocompass.cli.console` before anything heavy is imported): nothing has been
  computed, so the process ends at once with one line and exit status 130.
* While :func:`gyrocompass.cli.main.main` runs (:func:`catching`): the first stop
  signal raises :class:`KeyboardInterrupt` in the main thread, which the command turns
  into "keep what was computed, one line, 130"; the signals after it find the stop under
  way (:data:`STOP`) and are taken as part of it, so that a second signal cannot cut
  short the saving of the results that the first one started (unless that stop is
  still under way :data:`GRACE` s later: then the first was lost, and the next stops).
* Around work that must not be cut (:func:`signals_deferred`): the signal waits until
  the work is done, with a note.
* Once the command has returned (:func:`finish`): the process only exits; the signals
  are ignored, so that no signal ends it by its default action in the interpreter's
  teardown.

A signal already ignored when the command line starts (SIGHUP under ``nohup``, SIGINT
in a shell's background job) stays ignored throughout.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from types import FrameType

#: Signals that interrupt a command as Ctrl-C does (a run stops and keeps its results).
STOP_SIGNALS = tuple(
    getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name)
)

EXIT_INTERRUPTED = 130
#: Seconds a stop may take before a further signal stops the command again.  The
#: commands stop within a second; a stop still under way after this was lost.
GRACE = 2.0


class StopState:
    """Whether a stop is under way, and the first stop signal received.

    Attributes
    ----------
    event
        Set by the first stop signal (or by a run that stops for another reason, such as
        a file it cannot write): a stop is under way, and later signals are part of it.
        Passed as ``stop`` to :func:`~gyrocompass.solvers.simulate`, whose own signal
        handler sets it too.
    signum
        The first stop signal received, or None.
    """

    def __init__(self) -> None:
        self.event = threading.Event()
        self.signum: int | None = None
        self.since: float | None = None

    def reset(self) -> None:
        self.event = threading.Event()
        self.signum = None
        self.since = None

    @property
    def name(self) -> str:
        """The first signal's name (``"SIGTERM"``), or ``""``."""
        return "" if self.signum is None else signal.Signals(self.signum).name

    def receive(self, signum: int) -> bool:
        """Record ``signum``; True if it must stop the command: the first of a stop, or
        one that finds the stop under way for more than :data:`GRACE` s (the first was
        lost: code that turned it into an error and caught that, and went on)."""
        now = time.monotonic()
        if self.since is None:
            self.since = now
        first = not self.event.is_set()
        if self.signum is None:
            self.signum = signum
        self.event.set()
        if first or now - self.since > GRACE:
            self.since = now
            return True
        return False


#: The command line's stop: one per process (reset by each :func:`catching`).
STOP = StopState()


class Aborted(BaseException):
    """Raised by :func:`signals_interrupt` with ``abort=True``: not a
    :class:`KeyboardInterrupt`, so that no library code turns it into a partial result
    (as :func:`~gyrocompass.solvers.simulate` does with Ctrl-C) and the whole command
    stops."""


def _ignored(signum: int) -> bool:
    return signal.getsignal(signum) is signal.SIG_IGN


def interrupted_at_start(signum: int, frame: FrameType | None) -> None:
    """A stop signal before the command line runs, or after it returned: one line (unless
    the command already reported its stop) and 130, at once.

    Nothing is under way to be kept or cleaned up, and an exception raised here could
    come out of an import as another error (C code that imports turns it into an
    :class:`ImportError`), so the process ends without one (what was printed is
    flushed first)."""
    if not STOP.event.is_set():
        print("gyrocompass: interrupted", file=sys.stderr)
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError, RuntimeError):  # closed, or in the middle of a write
            pass
    os._exit(EXIT_INTERRUPTED)


def at_start() -> None:
    """Install :func:`interrupted_at_start` for the stop signals that still have their
    default action (for SIGINT: Python's :class:`KeyboardInterrupt`)."""
    if threading.current_thread() is not threading.main_thread():
        return  # imported by a program's thread: not the script's start
    for signum in STOP_SIGNALS:
        default = signal.default_int_handler if signum == signal.SIGINT else signal.SIG_DFL
        if signal.getsignal(signum) is default:
            signal.signal(signum, interrupted_at_start)


def _raising(error: type[BaseException]) -> Callable[[int, FrameType | None], None]:
    def interrupt(signum: int, frame: FrameType | None) -> None:
        if STOP.receive(signum):
            raise error(signal.Signals(signum).name)

    return interrupt


@contextmanager
def catching() -> Iterator[StopState]:
    """Within the block, the first stop signal raises :class:`KeyboardInterrupt` and
    later ones join the stop under way; the previous handlers are put back after it.
    Main thread only; elsewhere a no-op."""
    STOP.reset()
    active = [s for s in STOP_SIGNALS if not _ignored(s)]
    with _handlers(active, _raising(KeyboardInterrupt)):
        yield STOP


@contextmanager
def signals_interrupt(signums: Sequence[int], *, abort: bool = False) -> Iterator[None]:
    """Within the block, the first of ``signums`` raises :class:`KeyboardInterrupt` as
    Ctrl-C does (or :class:`Aborted` with ``abort``), later ones join the stop under
    way.  Main thread only; elsewhere a no-op."""
    active = [s for s in signums if not _ignored(s)]
    with _handlers(active, _raising(Aborted if abort else KeyboardInterrupt)):
        yield


class Deferred:
    """What :func:`signals_deferred` saw: the first signal number, or None."""

    signum: int | None = None


@contextmanager
def signals_deferred(
    signums: Sequence[int], doing: str, *, note: bool = True
) -> Iterator[Deferred]:
    """Within the block, ``signums`` do not interrupt: the work under way (``doing``) is
    finished first, with a note saying so (none if a stop was already under way, which
    the command reports itself, nor without ``note``: a moment's work after which the
    caller stops at once); the caller then exits as interrupted."""
    seen = Deferred()

    def defer(signum: int, frame: FrameType | None) -> None:
        fresh = not STOP.event.is_set()
        STOP.receive(signum)
        if seen.signum is None:
            seen.signum = signum
            if fresh and note:
                print(
                    f"gyrocompass: {signal.Signals(signum).name} received while {doing}: "
                    "finishing that first",
                    file=sys.stderr,
                )

    active = [s for s in signums if not _ignored(s)]
    with _handlers(active, defer):
        yield seen


def finish(code: int) -> int:
    """The command has returned ``code`` and the process now only exits: the stop
    signals are ignored from here (a signal in the interpreter's teardown would end the
    process by its default action, after its results were written and its status
    decided).  Returns ``code``."""
    if threading.current_thread() is threading.main_thread():
        for signum in STOP_SIGNALS:
            signal.signal(signum, signal.SIG_IGN)
    # CPython remembers a KeyboardInterrupt that passed through exec() of source text
    # (dataclasses and namedtuples make their methods so while a module is imported),
    # even one caught later, and then ends ``python -m`` by SIGINT instead of with
    # ``code``; a successful exec() of text clears that memory.
    exec("pass")
    return code


@contextmanager
def _handlers(
    signums: Sequence[int], handler: Callable[[int, FrameType | None], None]
) -> Iterator[None]:
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, handler) for s in signums}
    try:
        yield
    finally:
        for s, old in previous.items():
            signal.signal(s, old)
