"""Sweeps that integrate in heyoka's batch mode: the rows mean what the one-by-one rows
mean, failed lanes are rows with their error, and resuming still equals a straight run."""

from __future__ import annotations

import json
import signal
import time
import warnings
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from types import FrameType
from typing import Any

import numpy as np
import pandas as pd
import pytest

from gyrocompass import InputError, Scenario, solvers
from gyrocompass.solvers import batch as batch_module
from gyrocompass.sweep import (
    MANIFEST,
    Column,
    Output,
    Selection,
    evaluate_chunk,
    parse_sweep,
    read_sweep,
    sweep,
)
from gyrocompass.sweep.outputs import Value
from gyrocompass.sweep.run import lanes_for
from sweep_files import GRID, SIMULATE

RUN = ["alpha", "beta", "alpha_rate", "beta_rate", "max_abs_alpha", "max_abs_beta"]


def test_batch_rows_mean_what_the_one_by_one_rows_mean(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    spec = parse_sweep(SIMULATE)
    assert lanes_for(spec) > 1 and lanes_for(spec, batch=False) == 1
    # Batches of 4 whatever this processor's SIMD width, so that they are known here.
    monkeypatch.setattr(solvers, "recommended_lanes", lambda: 4)
    sizes: list[int] = []
    integrate = batch_module._integrate

    def spy(group: list[Scenario], lanes: int, keep: int | None) -> Any:
        sizes.append(len(group))
        return integrate(group, lanes, keep)

    monkeypatch.setattr(batch_module, "_integrate", spy)
    batched = sweep(spec, tmp_path / "batch", serial=True)
    # Points 3-5 (1e160 rad/s) are refused before any integration, as simulate refuses
    # such a run: one batch of the three others.  (A lane failing inside a batch:
    # tests/solvers/test_batch_integrator.py.)
    assert sizes == [3]
    monkeypatch.undo()
    single = sweep(spec, tmp_path / "single", serial=True, batch=False)
    assert (batched.status, batched.failed, single.failed) == ("completed", 3, 3)
    a, b = read_sweep(tmp_path / "batch").frame, read_sweep(tmp_path / "single").frame
    # Inputs, errors (the failed lanes' own scalar messages), warnings and the outputs
    # that are not integrated: identical.
    same = [c for c in a.columns if not c.startswith("simulate.")]
    pd.testing.assert_frame_equal(a[same], b[same], check_exact=True)
    bad = a["initial.alpha_rate"] > 1.0
    assert (
        a.loc[bad, "error"]
        .str.startswith("simulate: initial.alpha_rate: the run is estimated at")
        .all()
    )
    assert a.loc[bad, [f"simulate.{c}" for c in RUN]].isna().all().all()
    assert a.loc[~bad, "error"].isna().all()
    # The integrated columns agree within twice the global error either integrator may
    # make, 2 n tol of the value's scale (see tests/solvers/test_batch_integrator.py): the scale of
    # the angles is their largest value over the run, of the rates the initial rate.
    good = a.loc[~bad]
    steps = good["simulate.steps"].to_numpy()
    assert np.all(np.abs(steps - b.loc[~bad, "simulate.steps"].to_numpy()) <= 0.01 * steps + 1)
    bound = 2 * steps * 1e-14
    scale = {
        "alpha": good["simulate.max_abs_alpha"],
        "beta": good["simulate.max_abs_beta"],
        "alpha_rate": good["initial.alpha_rate"],
        "beta_rate": good["initial.alpha_rate"],
        "max_abs_alpha": good["simulate.max_abs_alpha"],
        "max_abs_beta": good["simulate.max_abs_beta"],
    }
    for c in RUN:
        diff = np.abs(good[f"simulate.{c}"] - b.loc[~bad, f"simulate.{c}"]).to_numpy()
        assert np.all(diff <= bound * scale[c].to_numpy()), c


def test_an_interrupted_batch_sweep_resumes_to_the_straight_run(tmp_path: Path) -> None:
    spec = parse_sweep(SIMULATE.replace("chunk = 6", "chunk = 2"))
    whole = tmp_path / "whole"
    sweep(spec, whole, serial=True)

    def stop(done: int, total: int) -> None:
        raise KeyboardInterrupt

    out = tmp_path / "out"
    first = sweep(spec, out, serial=True, on_chunk=stop)
    assert (first.status, first.computed) == ("interrupted", 2)
    lanes = json.loads((out / MANIFEST).read_text())["lanes"]
    assert lanes == lanes_for(spec) > 1
    # Resumed one by one it would mix two ways of integrating: refused in one line.
    with pytest.raises(InputError, match=rf"^out: .* batches of {lanes} lane\(s\) and this run"):
        sweep(spec, out, serial=True, batch=False)
    second = sweep(spec, out, serial=True)
    assert (second.status, second.resumed, second.computed) == ("completed", 2, 4)
    pd.testing.assert_frame_equal(read_sweep(out).frame, read_sweep(whole).frame, check_exact=True)


def test_ctrl_c_in_a_batch_integration_stops_the_sweep_and_keeps_the_chunks(
    tmp_path: Path,
) -> None:
    # A short chunk first (it also compiles the batch integrator), then runs of 300 s
    # (15 s of work or more) that a SIGALRM turned into Ctrl-C interrupts within steps.
    text = SIMULATE.replace('["0.02 s"]', '["0.02 s", "300 s"]').replace("chunk = 6", "chunk = 3")
    text = text.replace('["0.01 rad/s", "1e160 rad/s"]', '["0.01 rad/s"]')
    spec = parse_sweep(text)
    assert spec.n_points == 6 and spec.n_chunks == 2

    def interrupt(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt

    def arm(done: int, total: int) -> None:  # once the first chunk is written
        signal.setitimer(signal.ITIMER_REAL, 0.3)

    previous = signal.signal(signal.SIGALRM, interrupt)
    try:
        start = time.perf_counter()
        run = sweep(spec, tmp_path / "out", serial=True, on_chunk=arm)
        elapsed = time.perf_counter() - start
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, previous)
    assert (run.status, run.computed) == ("interrupted", 3)
    assert elapsed < 10.0  # not the whole second chunk (the margin: a busy machine)
    assert len(read_sweep(tmp_path / "out").frame) == 3


def test_a_batch_that_raises_or_warns_is_computed_point_by_point(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(solvers, "recommended_lanes", lambda: 4)
    calls: list[int] = []

    def compute(sc: Scenario) -> dict[str, Value]:
        warnings.warn(f"point {sc.name}", stacklevel=1)
        return {"x": sc.base.latitude}

    def raising(scenarios: Sequence[Scenario], lanes: int) -> list[dict[str, Value]]:
        calls.append(len(scenarios))
        raise RuntimeError("the batch broke")

    def warning(scenarios: Sequence[Scenario], lanes: int) -> list[dict[str, Value]]:
        calls.append(len(scenarios))
        warnings.warn("a warning of the whole batch", stacklevel=1)
        return [{"x": -1.0}] * len(scenarios)

    for batch in (raising, warning):
        probe = Output("probe", "test", (Column("x", "rad", "latitude"),), compute, batch)
        spec = replace(parse_sweep(GRID), outputs=Selection(((probe, ("x",)),)))
        sweep(spec, tmp_path / batch.__name__, serial=True)
        frame = read_sweep(tmp_path / batch.__name__).frame
        # Every row is the point's own: its value, no error, its own warning only.
        assert (frame["probe.x"] == frame["base.latitude"]).all()
        assert frame["error"].isna().all()
        assert list(frame["warnings"]) == [f"point grid[{i}]" for i in range(12)]
    assert calls == [2] * 12  # 6 chunks of 2, each tried as a batch first


def test_a_bug_in_the_batch_path_is_raised_and_a_failure_is_the_rows_error(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(solvers, "recommended_lanes", lambda: 4)
    spec = parse_sweep(SIMULATE)

    def bug(group: list[Scenario], lanes: int, keep: int | None) -> Any:
        raise TypeError("a bug in the batch integrator")

    # A TypeError is a bug, not a point that cannot be batched: it must not be hidden by
    # a silent fall-back to the one-by-one path.
    monkeypatch.setattr(batch_module, "_integrate", bug)
    with pytest.raises(TypeError, match="a bug in the batch integrator"):
        evaluate_chunk(spec, 0, lanes=4)

    def failing(scenarios: Sequence[Scenario], lanes: int) -> list[dict[str, Value]]:
        raise RuntimeError("the batch broke")

    def compute(sc: Scenario) -> dict[str, Value]:
        if sc.base.course > 4.0:  # 4.5 rad
            raise RuntimeError("this point failed")
        return {"x": sc.base.latitude}

    # A batch that fails is computed point by point, and a point that fails there is
    # its row's error, the other rows untouched.
    probe = Output("probe", "test", (Column("x", "rad", "latitude"),), compute, failing)
    grid = replace(parse_sweep(GRID), outputs=Selection(((probe, ("x",)),)))
    rows = evaluate_chunk(grid, 1, lanes=4)  # points 2 and 3: courses 180 deg and 4.5 rad
    assert rows["probe.x"] == [rows["base.latitude"][0], None]
    assert rows["error"] == [None, "probe: RuntimeError: this point failed"]
