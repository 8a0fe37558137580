"""What the installed script does around a command, shared by its two entries.

The installed ``gyrocompass`` script enters through :mod:`gyrocompass.cli.console`,
``python -m gyrocompass.cli.main`` through the ``__main__`` block of
:mod:`gyrocompass.cli.main`; both call :func:`start` before the command line loads its
numerics and :func:`run` for the command itself.  Neither entry imports the other, so the
command line has no import circle.

:func:`start` runs the linear algebra on one BLAS thread, unless the environment says
otherwise.  Every matrix the commands factorise is small (a few hundred rows at most):
BLAS threads cannot speed it up, and between calls they spin, taking a core from the
commands' own threads (on two cores, 0.4 s of CPU from ``approximate`` and 0.5-1.2 s
from ``paper``; ``benchmarks/analytic_start.py``).  It has to be set before NumPy loads
its BLAS.  It then installs the handler that ends the process with exit status 130 and
one line should a stop signal arrive while the command line is still imported
(:func:`gyrocompass.cli._signals.at_start`).
"""

from __future__ import annotations

import gc
import os
from collections.abc import Callable

from gyrocompass.cli import _signals

#: The BLAS libraries' thread-count variables (OpenBLAS, which NumPy's and SciPy's wheels
#: carry, and MKL), each set to 1 where the environment leaves it unset.
BLAS_THREADS = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def start() -> None:
    """Set the BLAS thread counts the environment leaves unset to 1 and install the
    stop-signal handler of the imports (:func:`gyrocompass.cli._signals.at_start`)."""
    for name in BLAS_THREADS:
        os.environ.setdefault(name, "1")
    # Only in place of the default actions: a script started with a signal ignored (in
    # the background, under nohup) keeps it ignored.
    _signals.at_start()


def run(command_line: Callable[[], int]) -> int:
    """Run ``command_line`` (:func:`gyrocompass.cli.main.main` on ``sys.argv``) and return
    its exit status, the process then only exiting (:func:`gyrocompass.cli._signals.finish`).
    """
    code = command_line()
    # The command is done and has closed its files.  The interpreter's teardown would
    # now have the garbage collector walk every object the run made (some 170 000 after
    # `paper`: SymPy, matplotlib, the analyses' caches), 0.3 s, to free memory the
    # process returns at exit anyway.  Frozen, they are skipped; the exit handlers and
    # the modules' teardown still run.
    gc.freeze()
    return _signals.finish(code)
