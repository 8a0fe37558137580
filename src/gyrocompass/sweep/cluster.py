"""Computing a sweep's chunks on Dask: the cluster, its checks and the stream of results.

A sweep runs on the scheduler it is given (without one, on worker processes of this
machine: :mod:`gyrocompass.sweep.run`).  Before any chunk is sent, the scheduler and
every worker must run the same installation as this process
(:mod:`gyrocompass.sweep.identity`); a cluster left
without workers for the worker timeout, or a lost scheduler, stops the sweep with a
:class:`ClusterError`, the chunks written being kept (:func:`gyrocompass.sweep.sweep`).
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import re
import time
from collections.abc import Generator, Iterator
from concurrent.futures import CancelledError
from itertools import islice
from typing import Any

from gyrocompass.model import InputError
from gyrocompass.sweep.evaluate import evaluate_checked
from gyrocompass.sweep.identity import Identity, WorkerMismatchError, identity
from gyrocompass.sweep.outputs import Value
from gyrocompass.sweep.spec import Sweep

#: Most local worker processes per core: more only share the cores while
#: each holds its own interpreter and compiled integrators (memory grows with them).
WORKERS_PER_CORE = 8
#: Seconds a sweep on Dask waits for a worker that can compute it, at the start and
#: whenever every worker has left, before it gives up.
WORKER_TIMEOUT = 60.0
#: Seconds between looks at the cluster while no chunk finishes.
_POLL = 1.0
#: The schemes of a scheduler address (``inproc://`` is Dask's in-process transport).
SCHEMES = ("tcp", "tls", "ws", "wss", "ucx")
_ADDRESS = re.compile(
    r"^(?:(?P<scheme>[A-Za-z][A-Za-z0-9+.-]*)://)?"
    r"(?P<host>\[[0-9A-Fa-f:.]+\]|[^\s:/\[\]]+):(?P<port>[0-9]{1,5})$"
)

ChunkResult = tuple[int, dict[str, list[Value]] | None, str | None]
Chunks = Generator[ChunkResult, None, None]


def check_workers(workers: int | None, name: str = "workers") -> None:
    """Refuse a number of local worker processes that is not a whole number of at
    least 1, or that exceeds :data:`WORKERS_PER_CORE` per core (``name`` in the
    message: the argument or the command-line option)."""
    if workers is None:
        return
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise InputError(f"{name} must be a whole number of at least 1; got {workers!r}")
    most = WORKERS_PER_CORE * (os.cpu_count() or 1)
    if workers > most:
        raise InputError(
            f"{name} must be at most {WORKERS_PER_CORE} per core ({most} here): each is a "
            f"process of its own, with its interpreter and compiled integrators; got {workers}"
        )


class ClusterError(RuntimeError):
    """The Dask cluster cannot compute the sweep: no worker came within the worker
    timeout, the scheduler or a worker runs another gyrocompass (or other libraries)
    than the process that started the sweep, or the scheduler was lost.  The message
    is one line; the chunks written are kept."""


def check_scheduler(address: str | None, name: str = "scheduler") -> None:
    """Refuse a scheduler address that is not ``[SCHEME://]HOST:PORT`` with a scheme of
    :data:`SCHEMES` and a port from 1 to 65535 (``name`` in the message: the argument or
    the command-line option); before anything connects."""
    if address is None:
        return
    match = _ADDRESS.match(address) if isinstance(address, str) else None
    if (
        match is None
        or (match["scheme"] or "tcp") not in SCHEMES
        or not 1 <= int(match["port"]) <= 65535
    ):
        raise InputError(
            f"{name} must be a Dask scheduler's address, [tcp://]HOST:PORT with a port from "
            f"1 to 65535 (or with {', '.join(s + '://' for s in SCHEMES[1:])}); got {address!r}"
        )


def check_worker_timeout(seconds: float, name: str = "worker_timeout") -> None:
    """Refuse a worker timeout (s) that is not a positive, finite number."""
    if (
        isinstance(seconds, bool)
        or not isinstance(seconds, int | float)
        or not math.isfinite(seconds)
        or seconds <= 0
    ):
        raise InputError(f"{name} must be a positive, finite number of seconds; got {seconds!r}")


@contextlib.contextmanager
def _quiet_dask() -> Iterator[None]:
    """Dask's own loggers silenced: a lost scheduler or worker is reported by the sweep's
    status in one line, not by Dask's tracebacks above it."""
    known = logging.root.manager.loggerDict
    names = ["distributed", *(n for n in known if n.startswith("distributed."))]
    loggers = [logging.getLogger(n) for n in names]
    levels = [logger.level for logger in loggers]
    for logger in loggers:
        logger.setLevel(logging.CRITICAL + 1)
    try:
        yield
    finally:
        for logger, level in zip(loggers, levels, strict=True):
            logger.setLevel(level)


@contextlib.contextmanager
def _client(scheduler: str) -> Iterator[Any]:
    """A Dask client of the cluster at ``scheduler``."""
    from dask.distributed import Client

    try:
        client = Client(scheduler, timeout="10s")
    except (OSError, TimeoutError) as exc:
        raise InputError(f"scheduler: cannot connect to {scheduler!r} ({exc})") from None
    except Exception as exc:  # a transport not installed or not configured (TLS), a bad host
        text = " ".join(f"{type(exc).__name__}: {exc}".split())
        raise InputError(f"scheduler: cannot connect to {scheduler!r} ({text})") from None
    with client:
        yield client


def _described(found: Identity | BaseException) -> str:
    if isinstance(found, Identity):
        return f"runs {found}"
    # Dask hands back a worker's failure to unpickle the call as a bare Exception.
    text = str(found) if type(found) is Exception else f"{type(found).__name__}: {found}"
    return "cannot run gyrocompass (" + " ".join(text.split()) + ")"


def _scheduler_identity(client: Any) -> Identity | BaseException:
    """What the scheduler runs: it unpickles every task, the sweep in it included."""
    try:
        return client.run_on_scheduler(identity)
    except OSError:
        raise ClusterError(_lost(client)) from None
    except Exception as exc:  # any failure there: the scheduler cannot take a chunk
        return exc


def _check_cluster(client: Any, expected: Identity, timeout: float) -> None:
    """Refuse a scheduler that is not ``expected`` (another version, model or libraries,
    or no gyrocompass at all); wait up to ``timeout`` s for a worker; refuse a cluster
    where any worker is not ``expected``."""
    where = client.scheduler.address
    scheduler = _scheduler_identity(client)
    if scheduler != expected:
        raise ClusterError(
            f"the scheduler at {where} {_described(scheduler)} and this process runs "
            f"{expected}: it unpickles every chunk; give it the same installation"
        )
    try:
        client.wait_for_workers(1, timeout=timeout)
        found = client.run(identity, on_error="return")
    except TimeoutError:
        raise ClusterError(
            f"no worker joined the scheduler at {where} within {timeout:g} s (start workers "
            f"with 'dask worker {where}', or wait longer: worker_timeout / --worker-timeout)"
        ) from None
    except OSError:
        raise ClusterError(_lost(client)) from None
    others = {address: f for address, f in sorted(found.items()) if f != expected}
    if others:
        named = "; ".join(f"{address} {_described(f)}" for address, f in others.items())
        raise ClusterError(
            f"{len(others)} of the {len(found)} workers of {where} differ from this process, "
            f"which runs {expected}: {named}; give every worker the same installation"
        )


def dask_chunks(
    sweep: Sweep, chunks: list[int], lanes: int, scheduler: str, worker_timeout: float
) -> Chunks:
    """The chunks computed on the Dask cluster at ``scheduler``, as each finishes."""
    from dask.distributed import wait

    expected = identity()
    with _quiet_dask(), _client(scheduler) as client:
        _check_cluster(client, expected, worker_timeout)
        window = max(8, 4 * sum(client.nthreads().values()))  # the results held stay bounded
        # Batch and one-by-one tasks of one sweep, or of two installations, never share a
        # key on the scheduler.
        stem = f"gyrocompass-sweep-{sweep.fingerprint()[:16]}-{expected.model[:8]}-{lanes}"
        todo = iter(chunks)
        keys: dict[str, int] = {}

        def submit(chunk: int) -> Any:
            key = f"{stem}-{chunk}"
            keys[key] = chunk
            return client.submit(evaluate_checked, sweep, chunk, lanes, expected, key=key)

        pending = {submit(c) for c in islice(todo, window)}
        alone_since: float | None = None  # when the last worker was seen to leave
        while pending:
            try:
                done, _ = wait(pending, timeout=_POLL, return_when="FIRST_COMPLETED")
            except CancelledError:  # nothing here cancels a task: the scheduler was lost
                raise ClusterError(_lost(client)) from None
            except TimeoutError:
                alone_since = _watch_workers(client, alone_since, worker_timeout)
                continue
            except OSError:
                raise ClusterError(_lost(client)) from None
            alone_since = None
            for future in sorted(done, key=lambda f: keys[f.key]):
                pending.discard(future)
                yield _collected(keys.pop(future.key), future)
                future.release()
                following = next(todo, None)
                if following is not None:
                    pending.add(submit(following))


def _watch_workers(client: Any, alone_since: float | None, timeout: float) -> float | None:
    """When the cluster was first seen without a worker (None: it has some); give up
    once it has had none for ``timeout`` s."""
    try:
        if client.nthreads():
            return None
    except OSError:
        raise ClusterError(_lost(client)) from None
    now = time.monotonic()
    if alone_since is None:
        return now
    if now - alone_since >= timeout:
        raise ClusterError(
            f"every worker left the scheduler at {client.scheduler.address} and none "
            f"joined within {timeout:g} s"
        )
    return alone_since


def _lost(client: Any) -> str:
    return f"lost the connection to the scheduler at {client.scheduler.address}"


def _collected(chunk: int, future: Any) -> ChunkResult:
    """A finished task's rows, or why it has none; a worker that is not the sweep's
    installation stops the sweep."""
    try:
        return chunk, future.result(), None
    except WorkerMismatchError as exc:
        raise ClusterError(str(exc)) from None
    except Exception as exc:  # a chunk that kept killing workers, or the task failed
        return chunk, None, " ".join(f"{type(exc).__name__}: {exc}".split())
