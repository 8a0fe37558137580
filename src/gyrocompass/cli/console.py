"""The entry point of the installed ``gyrocompass`` script.

A Ctrl-C can arrive before :func:`gyrocompass.cli.main.main` runs, while the script
still imports the command line: a short window since the imports are lazy, longer on a
loaded machine.  Python's own handler would raise :class:`KeyboardInterrupt` in the
middle of that import and print a traceback.  This module is the first of the command
line the script imports; it installs at once a handler that ends the process with exit
status 130 and one line, and :func:`gyrocompass.cli.main.main` puts Python's handler
back as its first step, from where it catches the interruption itself.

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
import signal
import sys
from types import FrameType

#: The BLAS libraries' thread-count variables (OpenBLAS, which NumPy's and SciPy's wheels
#: carry, and MKL), each set to 1 where the environment leaves it unset.
BLAS_THREADS = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
for _name in BLAS_THREADS:
    os.environ.setdefault(_name, "1")


def interrupted_at_start(signum: int, frame: FrameType | None) -> None:
    """Ctrl-C before the command line runs: nothing was computed, so one line and 130."""
    print("gyrocompass: interrupted", file=sys.stderr)
    raise SystemExit(130)


# Only in place of Python's own handler: a script started with SIGINT ignored (in the
# background, under nohup) keeps it ignored.
if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
    try:
        signal.signal(signal.SIGINT, interrupted_at_start)
    except ValueError:  # imported outside the main thread: not the script's start
        pass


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
    return code
