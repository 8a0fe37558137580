"""The entry point of the installed ``gyrocompass`` script.

A stop signal (Ctrl-C, SIGTERM, SIGHUP) can arrive before
:func:`gyrocompass.cli.main.main` runs, while the script still imports the command line:
a short window since the imports are lazy, longer on a loaded machine.  Python's own
handling would raise :class:`KeyboardInterrupt` in the middle of that import and print a
traceback, or end the process by the signal's default action.  This module is the first
of the command line the script imports; it installs at once a handler that ends the
process with exit status 130 and one line (:func:`gyrocompass.cli._entry.start`), and
:func:`gyrocompass.cli.main.main` replaces it as its first step with the handler every
command runs under.  Once the command has returned, the signals are ignored while the
process exits (:func:`gyrocompass.cli._entry.run`).

It also runs the linear algebra on one BLAS thread, unless the environment says
otherwise (:data:`gyrocompass.cli._entry.BLAS_THREADS`): that has to be set before NumPy
loads its BLAS, so here, before anything else is imported.
"""

from __future__ import annotations

from gyrocompass.cli import _entry
from gyrocompass.cli._entry import BLAS_THREADS

__all__ = ["BLAS_THREADS", "main"]

_entry.start()


def main() -> int:
    """Run the command line (:func:`gyrocompass.cli.main.main`) on ``sys.argv``."""
    from gyrocompass.cli.main import main as run

    return _entry.run(run)
