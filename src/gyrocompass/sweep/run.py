"""Running a sweep: chunks computed in this process or on Dask, streamed to Parquet.

The results are a directory that pandas and pyarrow read as one table (xarray through
``read_sweep(OUT).to_xarray()``)::

    OUT/_sweep.json            what the sweep is (its fingerprint, inputs, outputs, units,
                               and the installation that computes it)
    OUT/part-000000.parquet    one file per chunk, written atomically when it finishes
    OUT/part-000001.parquet    ...

Every row is one scenario; every column an input or an output in SI, its unit in the
Parquet field's metadata (``unit``).  A chunk's file exists only once all its rows are
computed, so a sweep that stops (Ctrl-C, a lost cluster) keeps every finished chunk, and
running it again computes only the missing ones; a part that does not read back with the
sweep's columns and points (a damaged file) is removed, said so in a warning and computed
again.  Dask recomputes the chunks of a worker that dies; a chunk that still cannot be
computed is reported and left for the next run.  A part that cannot be written (a full
disk) stops the sweep, keeping the parts written before it.  While a sweep runs, its
directory is locked (``OUT/.gyrocompass.lock``): a second run into it is refused.
"""

from __future__ import annotations

import contextlib
import json
import multiprocessing
import os
import re
import time
import warnings
from collections.abc import Callable, Generator
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import pyarrow as pa
import pyarrow.parquet as pq
from tqdm import tqdm

from gyrocompass._files import (
    DirectoryBusyError,
    DirectoryLock,
    LockFileError,
    atomic_write_bytes,
    atomic_write_text,
    remove_dead_temporaries,
)
from gyrocompass._processes import end_workers, worker_setup
from gyrocompass.model import InputError
from gyrocompass.solvers.taylor import import_heyoka
from gyrocompass.sweep.cluster import (
    SCHEMES as SCHEMES,
)
from gyrocompass.sweep.cluster import (
    WORKER_TIMEOUT,
    ChunkResult,
    Chunks,
    ClusterError,
    check_scheduler,
    check_worker_timeout,
    check_workers,
    dask_chunks,
)
from gyrocompass.sweep.cluster import (
    WORKERS_PER_CORE as WORKERS_PER_CORE,
)
from gyrocompass.sweep.evaluate import ERROR, INDEX, WARNINGS, evaluate_chunk
from gyrocompass.sweep.identity import Identity, identity
from gyrocompass.sweep.spec import Sweep, load_sweep

MANIFEST = "_sweep.json"
FORMAT = "gyrocompass-sweep/1"
_PART = re.compile(r"^part-(\d{6})\.parquet$")
_TYPES = {"float64": pa.float64(), "bool": pa.bool_(), "string": pa.string()}

Status = Literal["completed", "interrupted", "incomplete"]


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
        **_identity_fields(identity()),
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


def _identity_fields(ident: Identity) -> dict[str, Any]:
    return {
        "gyrocompass": ident.version,
        "model": ident.model,
        "libraries": dict(ident.libraries),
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
    write_error
        Why a part could not be written (a full disk, a directory turned read-only),
        which stopped the sweep (``status`` ``"incomplete"``); None if every part was.
    recomputed
        ``(chunk, reason)`` of the parts found damaged when the call began, removed and
        computed again.
    """

    path: Path
    total: int
    resumed: int
    computed: int
    failed: int
    status: Status
    lost: tuple[tuple[int, str], ...]
    wall_time: float
    write_error: str | None = None
    recomputed: tuple[tuple[int, str], ...] = ()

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
        if self.write_error is not None:
            return f"incomplete: {text}; stopped: {self.write_error}; run again once it can be"
        if self.status == "incomplete":
            chunks = ", ".join(str(c) for c, _ in self.lost)
            return f"incomplete: {text}; chunks {chunks} failed ({self.lost[0][1]}); run again"
        return f"completed: {text}"


def _check_resumed_identity(out: Path, old: dict[str, Any]) -> None:
    """Refuse to resume rows computed by another gyrocompass or other libraries: the
    new rows would not be those of the same code."""
    mine = _identity_fields(identity())
    keys = ("gyrocompass", "model", "libraries")
    if all(old.get(key) == mine[key] for key in keys):
        return
    libraries = old.get("libraries")
    was = Identity(
        str(old.get("gyrocompass", "unknown")),
        str(old.get("model") or "unknown"),
        tuple(libraries.items()) if isinstance(libraries, dict) else (),
    )
    raise InputError(
        f"out: {str(out)!r} was begun by {was} and this is {identity()}; resume it with "
        "the installation that began it or choose another directory"
    )


def _prepare(sweep: Sweep, out: Path, lanes: int) -> DirectoryLock:
    """Create or check the results directory and lock it against a second run; returns
    the held lock."""
    meta = manifest(sweep, lanes)
    target = out / MANIFEST
    if out.exists() and not out.is_dir():
        raise InputError(f"out: {str(out)!r} is a file; the results need a directory")
    if out.is_dir():
        remove_dead_temporaries(out)  # a run killed before its manifest was written
    if target.exists():
        try:
            old = json.loads(target.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise InputError(f"out: cannot read {target} ({exc})") from None
        if not isinstance(old, dict):
            raise InputError(f"out: cannot read {target} (not a sweep's manifest)")
        if old.get("fingerprint") != meta["fingerprint"]:
            raise InputError(
                f"out: {str(out)!r} holds the results of a different sweep (the sweep file, "
                "its base scenario or its chunk size changed); choose another directory or "
                "delete it"
            )
        _check_resumed_identity(out, old)
        if old.get("lanes", 1) != lanes:
            # Batch and one-by-one integrations agree to rounding, not to the last bit:
            # one dataset is computed one way, so that a resumed sweep equals a straight run.
            raise InputError(
                f"out: {str(out)!r} was computed with heyoka batches of {old.get('lanes', 1)} "
                f"lane(s) and this run would use {lanes}; resume it as it was begun "
                "(batch=False / --no-batch for 1) or choose another directory"
            )
    elif out.exists() and any(p.name != DirectoryLock.NAME for p in out.iterdir()):
        raise InputError(f"out: {str(out)!r} exists and is not a sweep's results directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(
            f"out: cannot create the directory {str(out)!r} ({exc.strerror})"
        ) from None
    try:
        lock = DirectoryLock(out).acquire()
    except DirectoryBusyError as exc:
        raise InputError(
            f"out: {str(out)!r} is in use by another gyrocompass run ({exc}); wait for it to end"
        ) from None
    except LockFileError as exc:
        raise InputError(f"out: {str(out)!r} cannot be locked: {exc.strerror}") from None
    except OSError as exc:
        raise InputError(f"out: {str(out)!r} cannot be locked ({exc.strerror})") from None
    text = json.dumps(meta, indent=1)
    try:
        if not target.is_file() or target.read_text(encoding="utf-8") != text:
            atomic_write_text(target, text)
    except OSError as exc:
        lock.release()
        raise InputError(f"out: cannot write {target} ({exc.strerror})") from None
    return lock


def _part_problem(path: Path, expected: pa.Schema, rows: range) -> str | None:
    """Why a part file cannot be trusted, or None: it must read, with the sweep's
    columns and types, and hold its chunk's points in order."""
    try:
        table = pq.read_table(path)
    except (OSError, pa.ArrowException) as exc:
        return " ".join(str(exc).split())
    if [(f.name, f.type) for f in table.schema] != [(f.name, f.type) for f in expected]:
        return "its columns are not the sweep's"
    if table.column(INDEX).to_pylist() != list(rows):
        return f"it does not hold points {rows.start}-{rows.stop - 1}"
    return None


def _valid_parts(
    sweep: Sweep, out: Path, expected: pa.Schema
) -> tuple[set[int], list[tuple[int, str]]]:
    """The chunks whose parts can be resumed from, and the damaged parts, which are
    removed (and said so in one warning) so that they are computed again."""
    done: set[int] = set()
    damaged: list[tuple[int, str]] = []
    parts = {int(m.group(1)): p for p in sorted(out.iterdir()) if (m := _PART.match(p.name))}
    for p in parts.values():  # before any is removed
        if p.is_dir() or p.is_symlink():  # not a file the sweep wrote: the user's to remove
            raise InputError(
                f"out: {str(p)!r} is not a part file but takes a part's name; remove it"
            )
    for chunk, p in parts.items():
        if chunk >= sweep.n_chunks:
            continue
        problem = _part_problem(p, expected, sweep.chunk_range(chunk))
        if problem is None:
            done.add(chunk)
        else:
            damaged.append((chunk, problem))
            p.unlink(missing_ok=True)
    if damaged:
        listed = "; ".join(f"{part_name(c)} ({why})" for c, why in damaged)
        warnings.warn(
            f"{len(damaged)} damaged part(s) in {out} are computed again: {listed}",
            UserWarning,
            stacklevel=3,
        )
    return done, damaged


def _serial(sweep: Sweep, chunks: list[int], lanes: int) -> Chunks:
    for chunk in chunks:
        yield chunk, evaluate_chunk(sweep, chunk, lanes), None


#: Times a chunk is given to a fresh pool after its worker died (as Dask's
#: ``allowed-failures``) before it is reported lost.
LOCAL_RETRIES = 3


def _local_pool(workers: int) -> ProcessPoolExecutor:
    """A pool of ``workers`` processes forked from this one, so that they start with its
    imports (heyoka's among them) at once; where fork is not available, spawned."""
    import_heyoka()  # before the fork: each worker would spend a second on it
    method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
    return ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context(method),
        initializer=worker_setup,
        initargs=(os.getpid(),),
    )


def _local(sweep: Sweep, chunks: list[int], lanes: int, workers: int | None) -> Chunks:
    """The chunks computed by a pool of worker processes on this machine, as each
    finishes.  A worker that dies breaks the pool: the chunks not back are given to a
    new pool of one worker, one at a time, so that a chunk that kills its worker is
    known; it is tried :data:`LOCAL_RETRIES` times, then reported lost.  The workers are
    ended at once when the sweep stops early (Ctrl-C, a part that cannot be written)."""
    size = max(1, min(workers or os.cpu_count() or 1, len(chunks)))
    tries = dict.fromkeys(chunks, 0)
    todo, alone = list(chunks), False
    while todo:
        pool = _local_pool(1 if alone else size)
        ended = False
        try:
            todo = yield from _pooled(pool, sweep, todo, lanes, alone, tries)
            ended = True
        finally:
            if ended:
                pool.shutdown(wait=True)
            else:
                end_workers(pool)
        alone = alone or bool(todo)


def _pooled(
    pool: ProcessPoolExecutor,
    sweep: Sweep,
    chunks: list[int],
    lanes: int,
    alone: bool,
    tries: dict[int, int],
) -> Generator[ChunkResult, None, list[int]]:
    """The chunks computed by ``pool`` (``alone``: one at a time), as each finishes;
    returns those to give to a new pool once a worker died."""
    waiting = list(chunks)
    while waiting:
        batch, waiting = (waiting[:1], waiting[1:]) if alone else (waiting, [])
        futures = {pool.submit(evaluate_chunk, sweep, c, lanes): c for c in batch}
        again: list[int] = []
        broken = False
        for future in as_completed(futures):
            chunk = futures[future]
            try:
                columns = future.result()
            except BrokenProcessPool:
                broken = True
                if alone:
                    tries[chunk] += 1
                if tries[chunk] < LOCAL_RETRIES:
                    again.append(chunk)
                else:
                    yield chunk, None, f"its worker process died {LOCAL_RETRIES} times"
                continue
            yield chunk, columns, None
        if broken:
            return sorted(again + waiting)
    return []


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
    worker_timeout: float = WORKER_TIMEOUT,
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
        Address of a running Dask scheduler (``tcp://host:8786``).  Without it the
        chunks are computed by a pool of ``workers`` processes on this machine, forked
        from this one (no Dask: they start at once, with its imports).
    workers
        Worker processes on this machine (default: one per core).
    serial
        Compute in this process, one chunk after the other (no worker processes).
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
    worker_timeout
        Seconds to wait for a worker on Dask, at the start and whenever every worker
        has left, before giving up with :class:`ClusterError`.

    Returns
    -------
    SweepRun
        Counts and status; the rows are read with :func:`gyrocompass.sweep.read_sweep`.

    Raises
    ------
    InputError
        A bad sweep file, an ``out`` that holds something else, that another run is
        writing (locked) or that cannot be written, an unreachable scheduler, a malformed
        scheduler address; before any scenario is computed.
    ClusterError
        No worker within ``worker_timeout``; the scheduler or a worker runs another
        gyrocompass version, model code or libraries than this process (see
        :mod:`gyrocompass.sweep.identity`; checked before any chunk is sent, and by every
        chunk); the scheduler was lost.  The chunks written are kept; the message says
        how many scenarios are in ``out``.

    Notes
    -----
    Point ``i``'s inputs depend on the sweep alone (see :class:`Sweep`) and its outputs
    are deterministic, so serial, local and distributed runs write the same rows.
    """
    sw = spec if isinstance(spec, Sweep) else load_sweep(spec)
    check_workers(workers)
    check_scheduler(scheduler)
    check_worker_timeout(worker_timeout)
    path = Path(out)
    lanes = lanes_for(sw, batch)
    table_schema = schema(sw, lanes)
    lock = _prepare(sw, path, lanes)
    try:
        done, damaged = _valid_parts(sw, path, table_schema)
        return _compute(
            sw,
            path,
            lanes,
            table_schema,
            done,
            damaged,
            scheduler=scheduler,
            workers=workers,
            worker_timeout=worker_timeout,
            serial=serial,
            progress=progress,
            on_chunk=on_chunk,
        )
    finally:
        lock.release()


@dataclass
class _Tally:
    """What the chunks received so far came to, kept as they come in (an interruption
    keeps it)."""

    computed: int = 0
    failed: int = 0
    lost: list[tuple[int, str]] = field(default_factory=list)
    write_error: str | None = None


def _collect(
    results: Chunks,
    path: Path,
    table_schema: pa.Schema,
    tally: _Tally,
    advance: Callable[[int], object],
    reached: Callable[[int], None],
) -> None:
    """Write each chunk of ``results`` to its part as it comes in, counting it in
    ``tally``; ``advance`` is told the rows written, ``reached`` the rows in ``path``."""
    for chunk, columns, reason in results:
        if columns is None:
            tally.lost.append((chunk, reason or "unknown failure"))
            continue
        table = pa.Table.from_pydict(columns, schema=table_schema)
        sink = pa.BufferOutputStream()
        pq.write_table(table, sink)
        try:
            atomic_write_bytes(path / part_name(chunk), sink.getvalue().to_pybytes())
        except OSError as exc:  # what follows could not be kept either
            tally.write_error = f"{part_name(chunk)} could not be written ({exc.strerror})"
            break
        tally.computed += table.num_rows
        tally.failed += sum(e is not None for e in columns[ERROR])
        advance(table.num_rows)
        reached(tally.computed)


def _bar(sw: Sweep, resumed: int, progress: bool | None) -> Any:
    """The sweep's progress bar, the ``resumed`` scenarios already counted."""
    return tqdm(
        total=sw.n_points,
        initial=resumed,
        unit="scenario",
        desc=f"sweep {sw.name}",
        disable=None if progress is None else not progress,
        smoothing=0.1,
    )


def _chunks(
    sw: Sweep,
    todo: list[int],
    lanes: int,
    scheduler: str | None,
    workers: int | None,
    worker_timeout: float,
    serial: bool,
) -> Chunks:
    """The chunks ``todo``, computed in this process, by local worker processes, or on
    the Dask cluster at ``scheduler``."""
    # Nothing left (a finished sweep run again): no worker is started.
    if serial or not todo:
        return _serial(sw, todo, lanes)
    if scheduler is None:
        return _local(sw, todo, lanes, workers)
    return dask_chunks(sw, todo, lanes, scheduler, worker_timeout)


def _compute(
    sw: Sweep,
    path: Path,
    lanes: int,
    table_schema: pa.Schema,
    done: set[int],
    damaged: list[tuple[int, str]],
    *,
    scheduler: str | None,
    workers: int | None,
    worker_timeout: float,
    serial: bool,
    progress: bool | None,
    on_chunk: Callable[[int, int], None] | None,
) -> SweepRun:
    """The chunks not in ``done``, each written to its part as it comes in."""
    todo = [c for c in range(sw.n_chunks) if c not in done]
    resumed = sum(len(sw.chunk_range(c)) for c in done)
    tally = _Tally()
    status: Status = "completed"
    start = time.perf_counter()
    bar = _bar(sw, resumed, progress)
    results = _chunks(sw, todo, lanes, scheduler, workers, worker_timeout, serial)

    def reached(computed: int) -> None:
        if on_chunk is not None:
            on_chunk(resumed + computed, sw.n_points)

    try:
        with bar, contextlib.closing(results):
            _collect(results, path, table_schema, tally, bar.update, reached)
    except KeyboardInterrupt:
        status = "interrupted"
    except ClusterError as exc:
        raise ClusterError(
            f"{exc}; {resumed + tally.computed} of {sw.n_points} scenarios are in {path}: run "
            "the same sweep again to resume"
        ) from None
    if status == "completed" and (tally.lost or tally.write_error is not None):
        status = "incomplete"
    return SweepRun(
        path=path,
        total=sw.n_points,
        resumed=resumed,
        computed=tally.computed,
        failed=tally.failed,
        status=status,
        lost=tuple(tally.lost),
        wall_time=time.perf_counter() - start,
        write_error=tally.write_error,
        recomputed=tuple(damaged),
    )
