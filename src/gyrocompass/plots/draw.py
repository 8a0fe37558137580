"""Figures drawn by a process of their own.

Drawing is matplotlib's Python: in a thread it holds the interpreter that the command's
own work needs, and loading matplotlib takes a core's half second.  A
:class:`FigureProcess` starts ``python -m gyrocompass.plots.draw``, which loads the
plotting modules at once (while the command still loads its own), then draws each
figure sent to it as it arrives and prints the path of each PNG written.  What is sent
is the name of a function of :mod:`gyrocompass.plots` with its arguments (the curves and
numbers, computed by the sender), pickled over the process's standard input.

The process ignores Ctrl-C (a terminal sends it to the whole process group): the
command that started it decides, and ends it with :meth:`FigureProcess.stop`.  A figure
that fails ends the process with its message as one line on standard error, which
:meth:`FigureProcess.finish` raises as :class:`FigureError`.
"""

from __future__ import annotations

import os
import pickle
import signal
import subprocess
import sys
from pathlib import Path
from typing import IO, Any

import gyrocompass


class FigureError(OSError):
    """A figure the process could not draw (or the process could not be started); its
    ``strerror`` is the reason in one line (an :class:`OSError`, so that a report's
    write failure handles it)."""

    def __str__(self) -> str:
        return str(self.strerror)


class FigureProcess:
    """A process that draws figures (module notes).  Use it as a context manager: leaving
    the block without :meth:`finish` (an interruption, an error) stops the process."""

    def __init__(self) -> None:
        # The same package the sender runs, whatever its search path.
        root = str(Path(gyrocompass.__file__).resolve().parents[1])
        path = os.environ.get("PYTHONPATH")
        env = {**os.environ, "PYTHONPATH": root + (os.pathsep + path if path else "")}
        try:
            self._process = subprocess.Popen(
                [sys.executable, "-m", "gyrocompass.plots.draw"],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
                env=env,
            )
        except OSError as exc:
            raise FigureError(exc.errno, f"cannot start the figure process ({exc})") from None
        self._broken = False
        self._done = False

    def __enter__(self) -> FigureProcess:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def draw(self, function: str, *args: Any, **kwargs: Any) -> None:
        """Send one figure: ``gyrocompass.plots.<function>(*args, **kwargs)``, drawn as
        soon as the process has drawn those sent before it."""
        stdin = self._process.stdin
        assert stdin is not None
        try:
            pickle.dump((function, args, kwargs), stdin, protocol=pickle.HIGHEST_PROTOCOL)
            stdin.flush()
        except (BrokenPipeError, ValueError):  # the process has ended: finish() says why
            self._broken = True

    def finish(self) -> list[Path]:
        """Wait for every figure sent; returns the paths written, in order.

        Raises
        ------
        FigureError
            If a figure failed or the process ended early (its message).
        """
        out, err = self._process.communicate()
        self._done = True
        lines = err.decode(errors="replace").strip().splitlines()
        if self._process.returncode != 0 or self._broken:
            reason = lines[-1] if lines else f"exit status {self._process.returncode}"
            raise FigureError(0, f"the figures could not be drawn: {reason}")
        return [Path(line) for line in out.decode().splitlines()]

    def stop(self) -> None:
        """End the process if it still runs (what it was drawing is not finished)."""
        if self._done:
            return
        if self._process.poll() is None:
            self._process.terminate()
        self._process.communicate()
        self._done = True


def _serve(source: IO[bytes]) -> int:
    from gyrocompass import plots

    while True:
        try:
            function, args, kwargs = pickle.load(source)
        except EOFError:
            return 0
        try:
            path = getattr(plots, function)(*args, **kwargs)
        except Exception as exc:  # one line for the sender, not a traceback
            print(f"{function}: {type(exc).__name__}: {exc}", file=sys.stderr)
            return 1
        print(path, flush=True)


def main() -> int:
    """The process's entry (``python -m gyrocompass.plots.draw``)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # Loaded now, while the sender computes the first figure.
    import gyrocompass.plots.comparison  # noqa: F401

    return _serve(sys.stdin.buffer)


if __name__ == "__main__":
    raise SystemExit(main())
