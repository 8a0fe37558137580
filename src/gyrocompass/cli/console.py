"""The entry point of the installed ``gyrocompass`` script.

A stop signal (Ctrl-C, SIGTERM, SIGHUP) can arrive before
:func:`gyrocompass.cli.main.main` runs, while the script still imports the command line:
a short window since the imports are lazy, longer on a loaded machine.  Python's own
handling would raise :class:`KeyboardInterrupt` in the middle of that import and print a
traceback, or end the process by the signal's default action.  This module is the first
of the command line the script imports; it installs at once a handler that ends the
process with exit status 130 and one line (:func:`gyrocompass.cli._signals.at_start`),
and :func:`gyrocompass.cli.main.main` replaces it as its first step with the handler
every command runs under.  Once the command has returned, the signals are ignored while
the process exits (:func:`gyrocompass.cli._signals.finish`).

It also runs the linear algebra on one BLAS thread, unless the environment says
otherwise.  Every matrix the commands factorise is small (a few hundred rows at most):
BLAS threads cannot speed it up, and between calls they spin, taking a core from the
commands' own threads (on two cores, 0.4 s of CPU from ``approximate`` and 0.5-1.2 s
from ``paper``; ``benchmarks/analytic_start.py``).  It has to be set before NumPy loads
its BLAS, so here, before anything else is imported.
"""

from __future__ import annotations

import gc
import os

from gyrocompass.cli import _signals

#: The BLAS libraries' thread-count variables (OpenBLAS, which NumPy's and SciPy's wheels
#: carry, and MKL), each set to 1 where the environment leaves it unset.
BLAS_THREADS = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
for _name in BLAS_THREADS:
    os.environ.setdefault(_name, "1")

# Only in place of the default actions: a script started with a signal ignored (in the
# background, under nohup) keeps it ignored.
_signals.at_start()


def main() -> int:
    """Run the command line (:func:`gyrocompass.cli.main.main`) on ``sys.argv``."""
    from gyrocompass.cli.main import main as run

    code = run()
    # The command is done and has closed its files.  The interpreter's teardown would
    # now have the garbage collector walk every object the run made (some 170 000 after
    # `paper`: SymPy, matplotlib, the analyses' caches), 0.3 s, to free memory the
    # process returns at exit anyway.  Frozen, they are skipped; the exit handlers and
    # the modules' teardown still run.
    gc.freeze()
    return _signals.finish(code)
