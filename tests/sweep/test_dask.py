"""Sweeps on a real Dask cluster of two worker processes: the same rows as in this
process, also when a worker is killed while it computes a chunk."""

from __future__ import annotations

import logging
import os
import signal
from collections.abc import Iterator
from pathlib import Path

import distributed
import pandas as pd
import pytest

from gyrocompass.sweep import parse_sweep, read_sweep, sweep
from sweep_files import GRID

# More chunks than the two workers hold at once, so that the kill finds work in flight.
SWEEP = GRID.replace("num = 3", "num = 6").replace("chunk = 2", "chunk = 1")


@pytest.fixture(scope="module")
def cluster() -> Iterator[distributed.LocalCluster]:
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.CRITICAL,
    ) as c:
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
