"""Worker processes that live and stop with the process that started them."""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor

#: The signals that stop a command (Ctrl-C, a scheduler's SIGTERM, a closed terminal).
STOP_SIGNALS = tuple(
    getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name)
)
#: prctl(2)'s option that has the kernel signal a process when its parent ends (Linux).
PR_SET_PDEATHSIG = 1
#: Seconds between two looks at the parent, where the kernel cannot be asked to watch.
PARENT_CHECK = 1.0


def worker_setup(parent: int) -> None:
    """Make this process (just started by ``parent``) a worker that stops with it.

    The stop signals are ignored: a terminal's Ctrl-C or a scheduler's SIGTERM to the
    whole process group reaches the workers too, and it is the parent that decides,
    keeps what was computed, and ends them (:func:`end_workers`).  The worker dies with
    the parent however the parent ends (SIGKILL included): on Linux the kernel kills it
    (``PR_SET_PDEATHSIG``); elsewhere a thread looks at the parent's process id every
    :data:`PARENT_CHECK` s.  A parent already gone when this runs ends it at once.
    """
    for signum in STOP_SIGNALS:
        signal.signal(signum, signal.SIG_IGN)
    if not _kill_with_parent():
        threading.Thread(target=_watch, args=(parent,), daemon=True).start()
    if os.getppid() != parent:  # the parent ended before the kernel was told
        os._exit(1)


def _kill_with_parent() -> bool:
    if not sys.platform.startswith("linux"):
        return False
    import ctypes

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return int(libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)) == 0
    except (OSError, AttributeError):
        return False


def _watch(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(PARENT_CHECK)
    os._exit(1)


def end_workers(pool: ProcessPoolExecutor) -> None:
    """Shut ``pool`` down now: its workers are killed (what they were computing is lost;
    the caller keeps what they had sent back) rather than left to finish their tasks."""
    kill = getattr(pool, "kill_workers", None)  # Python 3.14
    if kill is not None:
        kill()
    else:
        for process in list((getattr(pool, "_processes", None) or {}).values()):
            with contextlib.suppress(OSError):  # ended meanwhile
                process.kill()
    pool.shutdown(wait=True, cancel_futures=True)
