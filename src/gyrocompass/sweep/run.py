"""Running a sweep: chunks computed in this process or on Dask, streamed to Parquet.

The results are a directory that pandas, pyarrow and xarray read as one table::

    OUT/_sweep.json            what the sweep is (its fingerprint, inputs, outputs, units)
    OUT/part-000000.parquet    one file per chunk, written atomically when it finishes
    OUT/part-000001.parquet    ...

Every row is one scenario; every column an input or an output in SI, its unit in the
Parquet field's metadata (``unit``).  A chunk's file exists only once all its rows are
computed, so a sweep that stops (Ctrl-C, a lost cluster) keeps every finished chunk, and
running it again computes only the missing ones.  Dask recomputes the chunks of a worker
that dies; a chunk that still cannot be computed is reported and left for the next run.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import re
import signal
import time
from collections.abc import Callable, Generator, Iterator
from dataclasses import dataclass
from importlib.metadata import version
from pathlib import Path
from typing import Any, Literal

import pyarrow as pa
import pyarrow.parquet as pq
from tqdm import tqdm

from gyrocompass._files import atomic_write_bytes, atomic_write_text
from gyrocompass.model import InputError
from gyrocompass.sweep.evaluate import ERROR, INDEX, WARNINGS, evaluate_chunk
from gyrocompass.sweep.outputs import Value
from gyrocompass.sweep.spec import Sweep, load_sweep

MANIFEST = "_sweep.json"
FORMAT = "gyrocompass-sweep/1"
#: Most worker processes of a local cluster per core: more only share the cores while
#: each holds its own interpreter and compiled integrators (memory grows with them).
WORKERS_PER_CORE = 8
_PART = re.compile(r"^part-(\d{6})\.parquet$")
_TYPES = {"float64": pa.float64(), "bool": pa.bool_(), "string": pa.string()}

Status = Literal["completed", "interrupted", "incomplete"]
ChunkResult = tuple[int, dict[str, list[Value]] | None, str | None]
Chunks = Generator[ChunkResult, None, None]


def part_name(chunk: int) -> str:
    return f"part-{chunk:06d}.parquet"


def lanes_for(sweep: Sweep, batch: bool = True) -> int:
    """Scenarios per heyoka batch for this sweep: the SIMD width heyoka recommends for
    this processor if ``batch`` and an output has a batch form, else 1 (one by one).

    Decided once, where the sweep is started, and sent with every chunk, so that every
    worker forms the same batches whatever its processor."""
    if not batch or not any(out.batch is not None for out, _ in sweep.outputs.items):
        return 1
    from gyrocompass.solvers import recommended_lanes

    return recommended_lanes()


def manifest(sweep: Sweep, lanes: int = 1) -> dict[str, Any]:
    """What the results directory holds: the sweep's fingerprint, size, inputs, outputs,
    and the batch size its integrations used (``lanes``, 1: one by one)."""
    return {
        "format": FORMAT,
        "name": sweep.name,
        "source": sweep.source,
        "fingerprint": sweep.fingerprint(),
        "gyrocompass": version("gyrocompass"),
        "n_points": sweep.n_points,
        "chunk": sweep.chunk,
        "n_chunks": sweep.n_chunks,
        "lanes": lanes,
        "shape": list(sweep.shape),
        "samples": sweep.samples,
        "seed": sweep.seed,
        "inputs": [{"name": n, "unit": u, "dtype": d, "axis": a} for n, u, d, a in sweep.inputs()],
        "grid_values": {a.key: list(a.columns) for a in sweep.grid},
        "outputs": [
            {"name": n, "unit": c.unit, "dtype": c.dtype, "description": c.description}
            for n, c in sweep.outputs.columns()
        ],
    }


def schema(sweep: Sweep, lanes: int = 1) -> pa.Schema:
    """The Parquet schema: index, inputs, outputs, error and warnings; units as field
    metadata, the manifest as the schema's metadata."""

    def field(name: str, dtype: str, unit: str, role: str, description: str = "") -> pa.Field:
        meta = {"unit": unit, "role": role, "description": description}
        return pa.field(name, _TYPES[dtype], metadata=meta)

    fields = [pa.field(INDEX, pa.int64(), nullable=False, metadata={"role": "index"})]
    fields += [field(n, d, u, "input", f"{a} axis") for n, u, d, a in sweep.inputs()]
    fields += [
        field(n, c.dtype, c.unit, "output", c.description) for n, c in sweep.outputs.columns()
    ]
    fields += [
        field(ERROR, "string", "", "error", "why an output is missing"),
        field(WARNINGS, "string", "", "warnings", "warnings raised while computing the row"),
    ]
    return pa.schema(fields, metadata={"gyrocompass.sweep": json.dumps(manifest(sweep, lanes))})


@dataclass(frozen=True)
class SweepRun:
    """What one call of :func:`sweep` did.

    Attributes
    ----------
    path
        The results directory.
    total
        Scenarios in the sweep.
    resumed
        Scenarios already in ``path`` when the call began.
    computed
        Scenarios computed and written by this call.
    failed
        Of those, rows whose ``error`` is set (an output or the scenario failed).
    status
        ``"completed"`` (every row is in ``path``), ``"interrupted"`` (Ctrl-C; run again
        to resume) or ``"incomplete"`` (some chunks could not be computed: ``lost``).
    lost
        ``(chunk, reason)`` of the chunks that could not be computed.
    wall_time
        Seconds from the first chunk submitted to the last written.
    """

    path: Path
    total: int
    resumed: int
    computed: int
    failed: int
    status: Status
    lost: tuple[tuple[int, str], ...]
    wall_time: float

    @property
    def rate(self) -> float:
        """Scenarios computed per second of this call."""
        return self.computed / self.wall_time if self.wall_time > 0 else 0.0

    @property
    def message(self) -> str:
        done = self.resumed + self.computed
        text = f"{done} of {self.total} scenarios in {self.path}"
        if self.status == "interrupted":
            return f"interrupted: {text}; run the same sweep again to resume"
        if self.status == "incomplete":
            chunks = ", ".join(str(c) for c, _ in self.lost)
            return f"incomplete: {text}; chunks {chunks} failed ({self.lost[0][1]}); run again"
        return f"completed: {text}"


def _prepare(sweep: Sweep, out: Path, lanes: int) -> set[int]:
    """Create or check the results directory; the chunks already written."""
    meta = manifest(sweep, lanes)
    target = out / MANIFEST
    if out.exists() and not out.is_dir():
        raise InputError(f"out: {str(out)!r} is a file; the results need a directory")
    if target.exists():
        try:
            old = json.loads(target.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise InputError(f"out: cannot read {target} ({exc})") from None
        if old.get("fingerprint") != meta["fingerprint"]:
            raise InputError(
                f"out: {str(out)!r} holds the results of a different sweep (the sweep file, "
                "its base scenario or its chunk size changed); choose another directory or "
                "delete it"
            )
        if old.get("lanes", 1) != lanes:
            # Batch and one-by-one integrations agree to rounding, not to the last bit:
            # one dataset is computed one way, so that a resumed sweep equals a straight run.
            raise InputError(
                f"out: {str(out)!r} was computed with heyoka batches of {old.get('lanes', 1)} "
                f"lane(s) and this run would use {lanes}; resume it as it was begun "
                "(batch=False / --no-batch for 1) or choose another directory"
            )
    elif out.exists() and any(out.iterdir()):
        raise InputError(f"out: {str(out)!r} exists and is not a sweep's results directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(
            f"out: cannot create the directory {str(out)!r} ({exc.strerror})"
        ) from None
    atomic_write_text(target, json.dumps(meta, indent=1))
    done = {int(m.group(1)) for p in out.iterdir() if (m := _PART.match(p.name))}
    return {c for c in done if c < sweep.n_chunks}


def _serial(sweep: Sweep, chunks: list[int], lanes: int) -> Chunks:
    for chunk in chunks:
        yield chunk, evaluate_chunk(sweep, chunk, lanes), None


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


@contextlib.contextmanager
def _client(scheduler: str | None, workers: int | None, chunks: int) -> Iterator[Any]:
    """A Dask client of the cluster at ``scheduler``, or of a new local cluster."""
    from dask.distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise InputError(f"scheduler: cannot connect to {scheduler!r} ({exc})") from None
        with client:
            yield client
        return
    # More workers than chunks would only idle.
    n = min(workers or os.cpu_count() or 1, chunks)
    # One thread per worker process: each process holds its own compiled integrators.
    before = _local_clusters()
    try:
        cluster = LocalCluster(
            n_workers=n,
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",  # any free port: two clusters never clash
            silence_logs=logging.CRITICAL,
        )
    except BaseException:  # Ctrl-C while it starts
        # Dask's exit hook would close the half-started cluster and fail on its workers
        # (a traceback after the sweep's own line); its processes end with this one.
        for half in _local_clusters() - before:
            with contextlib.suppress(Exception):  # its processes go, semaphores included
                half.close(timeout=5)
            half.shutdown_on_close = False
        raise
    with cluster, Client(cluster) as client:
        try:
            yield client
        except BaseException:
            _end_local_workers(cluster)
            raise


def _local_clusters() -> set[Any]:
    """The Dask clusters this process has started and not closed (Dask's own registry,
    which its exit hook closes)."""
    from distributed.deploy.spec import SpecCluster

    return set(getattr(SpecCluster, "_instances", ()))


def _end_local_workers(cluster: Any) -> None:
    """A sweep that stops early (Ctrl-C, a part it cannot write) ends its local cluster's
    worker processes at once: a graceful close waits seconds for the chunks under way,
    whose results the stop gives up anyway.  The cluster then closes as usual."""
    for nanny in list(cluster.workers.values()):
        pid = getattr(nanny, "pid", None)
        if pid:
            with contextlib.suppress(OSError):  # ended meanwhile
                os.kill(pid, signal.SIGKILL)


def _dask(
    sweep: Sweep, chunks: list[int], lanes: int, scheduler: str | None, workers: int | None
) -> Chunks:
    from dask.distributed import as_completed

    with _client(scheduler, workers, len(chunks)) as client:
        threads = sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values())
        window = max(8, 4 * threads)  # chunks in flight: the results held stay bounded
        # Batch and one-by-one tasks of one sweep never share a key on the scheduler.
        stem = f"gyrocompass-sweep-{sweep.fingerprint()[:16]}-{lanes}"
        todo = iter(chunks)
        keys: dict[str, int] = {}

        def submit(chunk: int) -> Any:
            key = f"{stem}-{chunk}"
            keys[key] = chunk
            return client.submit(evaluate_chunk, sweep, chunk, lanes, key=key)

        pending = as_completed([submit(c) for _, c in zip(range(window), todo, strict=False)])
        for future in pending:
            chunk = keys.pop(future.key)
            try:
                result = future.result()
            except Exception as exc:  # a chunk that kept killing workers, or the task failed
                yield chunk, None, " ".join(f"{type(exc).__name__}: {exc}".split())
            else:
                yield chunk, result, None
            future.release()
            following = next(todo, None)
            if following is not None:
                pending.add(submit(following))


def sweep(
    spec: Sweep | str | Path,
    out: str | Path,
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    serial: bool = False,
    batch: bool = True,
    progress: bool | None = None,
    on_chunk: Callable[[int, int], None] | None = None,
) -> SweepRun:
    """Compute every point of a sweep and stream the rows to a Parquet dataset at ``out``.

    Parameters
    ----------
    spec
        A :class:`~gyrocompass.sweep.Sweep` or the path of a sweep file.
    out
        Results directory.  If it holds part of the same sweep, only the missing chunks
        are computed (resume); if it holds another sweep, nothing is done.
    scheduler
        Address of a running Dask scheduler (``tcp://host:8786``).  Without it a
        :class:`dask.distributed.LocalCluster` of ``workers`` processes is started.
    workers
        Worker processes of the local cluster (default: one per core).
    serial
        Compute in this process, one chunk after the other (no Dask).
    batch
        Integrate the scenarios of a chunk that share a system shape, tolerance and time
        grid several at a time in heyoka's batch (SIMD) integrator (see
        :func:`lanes_for`); False: one by one.  The two agree to rounding, not to the
        last bit, so a results directory is resumed only the way it was begun.
    progress
        Draw a progress bar with the rate and time left on stderr: True, False, or None
        for only when stderr is a terminal.
    on_chunk
        Called as ``on_chunk(done, total)`` (scenarios) after each chunk is written;
        a :class:`KeyboardInterrupt` raised there stops the sweep as Ctrl-C does.

    Returns
    -------
    SweepRun
        Counts and status; the rows are read with :func:`gyrocompass.sweep.read_sweep`.

    Raises
    ------
    InputError
        A bad sweep file, an ``out`` that holds something else, an unreachable
        scheduler; before any scenario is computed.

    Notes
    -----
    Point ``i``'s inputs depend on the sweep alone (see :class:`Sweep`) and its outputs
    are deterministic, so serial, local and distributed runs write the same rows.
    """
    sw = spec if isinstance(spec, Sweep) else load_sweep(spec)
    check_workers(workers)
    path = Path(out)
    lanes = lanes_for(sw, batch)
    done = _prepare(sw, path, lanes)
    table_schema = schema(sw, lanes)
    todo = [c for c in range(sw.n_chunks) if c not in done]
    resumed = sum(len(sw.chunk_range(c)) for c in done)
    computed = failed = 0
    lost: list[tuple[int, str]] = []
    status: Status = "completed"
    start = time.perf_counter()
    bar = tqdm(
        total=sw.n_points,
        initial=resumed,
        unit="scenario",
        desc=f"sweep {sw.name}",
        disable=None if progress is None else not progress,
        smoothing=0.1,
    )
    # Nothing left (a finished sweep run again): no cluster is started.
    local = serial or not todo
    results = _serial(sw, todo, lanes) if local else _dask(sw, todo, lanes, scheduler, workers)
    try:
        with bar, contextlib.closing(results):
            for chunk, columns, reason in results:
                if columns is None:
                    lost.append((chunk, reason or "unknown failure"))
                    continue
                table = pa.Table.from_pydict(columns, schema=table_schema)
                sink = pa.BufferOutputStream()
                pq.write_table(table, sink)
                atomic_write_bytes(path / part_name(chunk), sink.getvalue().to_pybytes())
                computed += table.num_rows
                failed += sum(e is not None for e in columns[ERROR])
                bar.update(table.num_rows)
                if on_chunk is not None:
                    on_chunk(resumed + computed, sw.n_points)
    except KeyboardInterrupt:
        status = "interrupted"
    if status == "completed" and lost:
        status = "incomplete"
    return SweepRun(
        path=path,
        total=sw.n_points,
        resumed=resumed,
        computed=computed,
        failed=failed,
        status=status,
        lost=tuple(lost),
        wall_time=time.perf_counter() - start,
    )
