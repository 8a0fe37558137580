"""Sweeps on a real Dask cluster of two worker processes: the same rows as in this
process, also when a worker is killed while it computes a chunk."""

from __future__ import annotations

import json
import logging
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import dask
import distributed
import pandas as pd
import pytest

from gyrocompass import InputError, Scenario
from gyrocompass.sweep import Column, Output, Selection, parse_sweep, read_sweep, sweep
from sweep_files import GRID, SIMULATE

# More chunks than the two workers hold at once, so that the kill finds work in flight.
SWEEP = GRID.replace("num = 3", "num = 6").replace("chunk = 2", "chunk = 1")


@pytest.fixture(scope="module")
def cluster() -> Iterator[distributed.LocalCluster]:
    # A chunk may be on a worker that dies once and still be computed; the second time
    # it is given up (Dask's default is three times: fewer worker restarts to wait for).
    with (
        dask.config.set({"distributed.scheduler.allowed-failures": 1}),
        distributed.LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address="127.0.0.1:0",
            silence_logs=logging.CRITICAL,
        ) as c,
    ):
        yield c


@pytest.mark.slow
def test_killed_worker_chunks_are_recomputed_and_rows_equal_the_serial_run(
    cluster: distributed.LocalCluster, tmp_path: Path
) -> None:
    spec = parse_sweep(SWEEP)
    assert spec.n_chunks == 24
    serial = sweep(spec, tmp_path / "serial", serial=True)
    assert serial.status == "completed"

    killed: list[tuple[int, int]] = []  # (pid, chunks it was computing)
    with distributed.Client(cluster) as watcher:

        def kill_a_busy_worker(done: int, total: int) -> None:
            if killed or done >= total:
                return
            busy = {w: tasks for w, tasks in watcher.processing().items() if tasks}
            if not busy:
                return
            address, tasks = next(iter(busy.items()))
            pid = watcher.run(os.getpid, workers=[address])[address]
            os.kill(pid, signal.SIGKILL)
            killed.append((pid, len(tasks)))

        run = sweep(
            spec,
            tmp_path / "dask",
            scheduler=cluster.scheduler_address,
            on_chunk=kill_a_busy_worker,
        )
    assert killed and killed[0][1] >= 1, "a worker with chunks in flight was killed"
    assert (run.status, run.computed, run.lost) == ("completed", spec.n_points, ())
    # Identical row for row, to the last bit: the points and the outputs are
    # deterministic wherever they are computed.
    pd.testing.assert_frame_equal(
        read_sweep(tmp_path / "dask").frame, read_sweep(tmp_path / "serial").frame, check_exact=True
    )


@pytest.mark.slow
def test_batch_integration_gives_the_same_rows_on_the_cluster_as_serially(
    cluster: distributed.LocalCluster, tmp_path: Path
) -> None:
    # The batch size is chosen where the sweep starts and sent with the chunks, and a
    # chunk's batches depend on the chunk alone: the workers form the same batches.
    spec = parse_sweep(SIMULATE.replace("chunk = 6", "chunk = 3"))
    serial = sweep(spec, tmp_path / "serial", serial=True)
    run = sweep(spec, tmp_path / "dask", scheduler=cluster.scheduler_address)
    assert (serial.failed, run.status, run.computed) == (3, "completed", spec.n_points)
    frame = read_sweep(tmp_path / "serial").frame
    pd.testing.assert_frame_equal(read_sweep(tmp_path / "dask").frame, frame, check_exact=True)
    # One by one the same points differ in the last bits: the equality above shows the
    # workers integrated in batches as this process did.
    sweep(spec, tmp_path / "single", serial=True, batch=False)
    single = read_sweep(tmp_path / "single").frame
    assert not frame["simulate.alpha"].equals(single["simulate.alpha"])


@pytest.mark.slow
def test_a_cluster_started_with_dask_scheduler_and_dask_worker(tmp_path: Path) -> None:
    # As docs/sweeps.md starts one on several machines, here on this one.
    dask = Path(sys.executable).with_name("dask")
    info = tmp_path / "scheduler.json"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    local = ["--host", "127.0.0.1", "--no-dashboard"]  # reachable from this machine only
    scheduler = subprocess.Popen(
        [dask, "scheduler", *local, "--port", "0", "--scheduler-file", info], **quiet
    )
    worker = None
    try:
        deadline = time.monotonic() + 120.0
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        address = json.loads(info.read_text())["address"]
        worker = subprocess.Popen(
            [dask, "worker", address, *local, "--nworkers", "1", "--nthreads", "1"],
            **quiet,
        )
        spec = parse_sweep(GRID)
        run = sweep(spec, tmp_path / "cluster", scheduler=address)
        assert (run.status, run.computed) == ("completed", spec.n_points)
        sweep(spec, tmp_path / "serial", serial=True)
        pd.testing.assert_frame_equal(
            read_sweep(tmp_path / "cluster").frame,
            read_sweep(tmp_path / "serial").frame,
            check_exact=True,
        )
    finally:
        for process in (worker, scheduler):
            if process is not None:
                process.terminate()
                process.wait(timeout=60)


@pytest.mark.slow  # the client tries for 10 s before it gives up
def test_an_unreachable_scheduler_is_one_line(grid_file: Path, tmp_path: Path) -> None:
    with pytest.raises(InputError, match=r"^scheduler: cannot connect to 'tcp://127.0.0.1:9'"):
        sweep(grid_file, tmp_path / "out", scheduler="tcp://127.0.0.1:9")


def _die_in_a_worker(scenario: Scenario) -> dict[str, float]:
    """Kills the Dask worker process that computes point 0 (as a crash in compiled code
    would); elsewhere, and at any other point, returns the number of the scenario."""
    number = int(scenario.name.rsplit("[", 1)[1].rstrip("]"))
    try:
        distributed.get_worker()
    except ValueError:  # not in a worker
        return {"point": float(number)}
    if number == 0:
        os._exit(1)
    return {"point": float(number)}


@pytest.mark.slow
def test_a_chunk_that_kills_its_workers_is_reported_and_retried_by_the_next_run(
    cluster: distributed.LocalCluster, tmp_path: Path
) -> None:
    lethal = Output("lethal", "test", (Column("point", "", "the point"),), _die_in_a_worker)
    base = parse_sweep(GRID)
    spec = replace(base, outputs=Selection(((lethal, ("point",)),)))
    out = tmp_path / "out"
    run = sweep(spec, out, scheduler=cluster.scheduler_address)
    lost = dict(run.lost)
    assert run.status == "incomplete" and 0 in lost and "KilledWorker" in lost[0]
    assert "incomplete" in run.message and "run again" in run.message
    assert run.computed == spec.n_points - sum(len(spec.chunk_range(c)) for c in lost)
    # The next run (here in this process, where the output does not crash) computes
    # only the chunks that were lost.
    again = sweep(spec, out, serial=True)
    assert (again.status, again.resumed + again.computed) == ("completed", spec.n_points)
    assert again.computed == sum(len(spec.chunk_range(c)) for c in lost)
    frame = read_sweep(out).frame
    assert list(frame["lethal.point"]) == [float(i) for i in range(spec.n_points)]
