"""CSV and JSON export: exact read-back, strict JSON, atomic replacement."""

from __future__ import annotations

import csv
import json
import math
import os
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass import BaseMotion, Scenario, SimulationSettings, Trajectory
from gyrocompass.io import (
    CSV_COLUMNS,
    atomic_write_text,
    scenario_to_dict,
    trajectory_summary,
    write_csv,
    write_summary_json,
)
from gyrocompass.paper.example import paper_instrument


def synthetic(n: int = 50) -> Trajectory:
    """A trajectory with awkward floats (no integration: export must not care)."""
    scenario = Scenario(
        instrument=paper_instrument(),
        base=BaseMotion(latitude=1.0, speed=7.5, course=0.5),
        simulation=SimulationSettings(duration=1.0, output_step=1.0 / 3.0),
        name="synthetic",
    )
    rng = np.random.default_rng(7)
    t = np.arange(n) / 3.0
    cols = [rng.normal(size=n) * 10.0 ** rng.integers(-300, 300, size=n) for _ in range(7)]
    cols[0][0] = 0.1
    cols[1][0] = 5e-324  # the smallest subnormal must survive too
    return Trajectory(
        t=t,
        alpha=cols[0],
        beta=cols[1],
        alpha_rate=cols[2],
        beta_rate=cols[3],
        latitude=cols[4],
        speed=cols[5],
        course=cols[6],
        scenario=scenario,
        solver="taylor",
        tolerance=1e-14,
        steps=123,
        wall_time=0.5,
        setup_time=0.25,
        status="completed",
        message="completed",
        t_reached=float(t[-1]),
    )


def test_csv_reads_back_bit_for_bit(tmp_path: Path) -> None:
    tr = synthetic()
    path = write_csv(tr, tmp_path / "t.csv")
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    assert tuple(rows[0]) == CSV_COLUMNS
    data = np.array([[float(x) for x in row] for row in rows[1:]])
    assert data.shape == (len(tr.t), len(CSV_COLUMNS))
    expected = [tr.t, tr.alpha, tr.beta, tr.alpha_rate, tr.beta_rate]
    expected += [tr.latitude, tr.speed, tr.course]
    for i, column in enumerate(expected):
        # 17 significant digits identify a double uniquely: equality, not closeness.
        assert np.array_equal(data[:, i], column), CSV_COLUMNS[i]


def test_summary_keys_and_values(tmp_path: Path) -> None:
    tr = synthetic()
    s = trajectory_summary(tr)
    assert s["t_end_s"] == 1.0
    assert s["final_time_s"] == tr.t[-1]
    assert s["final_state"] == [tr.alpha[-1], tr.beta[-1], tr.alpha_rate[-1], tr.beta_rate[-1]]
    assert s["state_order"] == ["alpha_rad", "beta_rad", "alpha_rate_rad_s", "beta_rate_rad_s"]
    assert (s["status"], s["message"], s["solver"], s["tolerance"]) == (
        "completed",
        "completed",
        "taylor",
        1e-14,
    )
    assert (s["steps"], s["wall_time_s"], s["setup_time_s"], s["n_samples"]) == (123, 0.5, 0.25, 50)
    assert s["t_reached_s"] == tr.t[-1]
    assert s["max_abs_alpha_rad"] == np.max(np.abs(tr.alpha))
    assert s["inputs"] == scenario_to_dict(tr.scenario)
    path = write_summary_json(tr, tmp_path / "s.json", extra={"files": {"csv": "t.csv"}})
    loaded = json.loads(path.read_text())
    assert loaded == {**s, "files": {"csv": "t.csv"}}


def test_summary_is_strict_json_for_partial_runs(tmp_path: Path) -> None:
    tr = synthetic(3)
    broken = replace(
        tr,
        status="failed",
        message="failed; stopped at t = nan",
        t_reached=math.nan,
        beta_rate=np.array([0.0, 1.0, math.inf]),
    )
    s = trajectory_summary(broken)
    assert s["t_reached_s"] is None
    assert s["final_state"][3] is None
    text = write_summary_json(broken, tmp_path / "s.json").read_text()
    json.loads(text, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}"))

    empty = replace(tr, t=tr.t[:0], alpha=tr.alpha[:0], beta=tr.beta[:0], status="interrupted")
    s = trajectory_summary(empty)
    assert s["n_samples"] == 0
    assert s["final_state"] is None and s["final_time_s"] is None
    assert s["max_abs_alpha_rad"] is None


def test_atomic_write_keeps_the_old_file_on_failure(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    target = tmp_path / "summary.json"
    atomic_write_text(target, "old\n")

    def broken_replace(src: str, dst: str) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        write_summary_json(synthetic(), target)
    monkeypatch.undo()
    assert target.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]  # no temp file left

    write_csv(synthetic(), target.with_name("t.csv"))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json", "t.csv"]


def test_written_files_follow_the_umask(tmp_path: Path) -> None:
    umask = os.umask(0o022)
    os.umask(umask)
    path = atomic_write_text(tmp_path / "a.txt", "x")
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask
