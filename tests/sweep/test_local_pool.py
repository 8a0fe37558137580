"""Sweeps on worker processes of this machine (no scheduler given): the rows of a
serial run, a worker that dies, and a stop that ends the workers."""

from __future__ import annotations

import importlib
import os
import signal
from pathlib import Path

import pandas as pd
import psutil
import pytest

from gyrocompass.sweep import parse_sweep, read_sweep, sweep
from sweep_files import GRID, SIMULATE

run_module = importlib.import_module("gyrocompass.sweep.run")
evaluate_module = importlib.import_module("gyrocompass.sweep.evaluate")


def _workers_left() -> list[psutil.Process]:
    """Children of this process that are forked copies of it (the local workers); other
    tests' helpers (a Dask cluster, multiprocessing's trackers) run other commands."""
    me = psutil.Process()
    mine = me.cmdline()
    left = []
    for child in me.children(recursive=True):
        try:
            if child.cmdline() == mine:
                left.append(child)
        except psutil.NoSuchProcess:  # ended meanwhile
            continue
    return left


def test_local_workers_write_the_rows_of_a_serial_run(tmp_path: Path) -> None:
    """Point i's rows depend on the sweep alone: two local workers write, bit for bit,
    what the serial loop writes (batch integration included)."""
    spec = parse_sweep(SIMULATE.replace("chunk = 6", "chunk = 2"))
    serial = sweep(spec, tmp_path / "serial", serial=True)
    local = sweep(spec, tmp_path / "local", workers=2)
    assert serial.status == local.status == "completed"
    assert local.computed == serial.computed == spec.n_points
    pd.testing.assert_frame_equal(
        read_sweep(tmp_path / "local").frame, read_sweep(tmp_path / "serial").frame,
        check_exact=True,
    )  # fmt: skip


def _dies_on_chunk_one(sweep_: object, chunk: int, lanes: int = 1) -> object:
    if chunk == 1:
        os.kill(os.getpid(), signal.SIGKILL)
    return _evaluate(sweep_, chunk, lanes)


_evaluate = evaluate_module.evaluate_chunk


def test_a_chunk_that_kills_its_worker_is_retried_then_reported(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A worker killed by chunk 1 breaks the pool: the other chunks are computed again
    (one at a time, so that only chunk 1 is blamed), chunk 1 is tried three times and
    reported, the sweep is incomplete, and a second run computes it."""
    monkeypatch.setattr(run_module, "evaluate_chunk", _dies_on_chunk_one)
    spec = parse_sweep(GRID)  # 6 chunks of 2
    out = tmp_path / "out"
    run = sweep(spec, out, workers=2)
    assert run.status == "incomplete"
    assert [c for c, _ in run.lost] == [1]
    assert "died 3 times" in run.lost[0][1]
    assert run.computed == spec.n_points - 2
    monkeypatch.undo()
    again = sweep(spec, out, serial=True)
    assert again.status == "completed" and again.computed == 2
    assert _workers_left() == []


def test_a_stop_ends_the_local_workers_at_once(tmp_path: Path) -> None:
    """A KeyboardInterrupt after the first chunk (Ctrl-C as the sweep sees it) keeps
    what was written and leaves no worker behind."""
    spec = parse_sweep(GRID)

    def stop(done: int, total: int) -> None:
        raise KeyboardInterrupt

    run = sweep(spec, tmp_path / "out", workers=2, on_chunk=stop)
    assert run.status == "interrupted" and run.computed >= 2
    assert _workers_left() == []
