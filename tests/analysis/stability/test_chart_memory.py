"""A stability chart's memory does not grow with its grid beyond its own arrays: the
points not handed out are indices, a few tasks per worker are queued, the files are
streamed; a grid too large for its arrays is refused before any work."""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gyrocompass import InputError
from gyrocompass.analysis.stability import pool as pool_module
from gyrocompass.analysis.stability.chart import (
    MAX_CHART_CELLS,
    STABLE,
    UNSTABLE,
    stability_chart,
)
from gyrocompass.cli.main import main
from gyrocompass.io.stability import write_chart_csv, write_chart_npz
from gyrocompass.paper import example

PAPER = Path(__file__).resolve().parents[3] / "examples" / "paper.toml"


def _stand_in(system: Any, flow: Any, nu: float, amp: float) -> tuple:
    """A Floquet point in no time: unstable above 5 m/s^2 (the files' content follows)."""
    unstable = amp > 5.0
    rho = 1.5 if unstable else 1.0
    code = UNSTABLE if unstable else STABLE
    return (code, np.full(4, rho + 0j), rho, math.log(rho), 0.1, 1e-3)


def test_a_pool_gets_a_few_tasks_per_worker_at_a_time(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.setattr(pool_module, "_evaluate", _stand_in)  # inherited by the fork
    pending: list[int] = []
    outstanding: set[Any] = set()
    submit = ProcessPoolExecutor.submit

    def counting(self: ProcessPoolExecutor, fn: Any, /, *args: Any) -> Any:
        future = submit(self, fn, *args)
        outstanding.add(future)
        future.add_done_callback(outstanding.discard)
        pending.append(len(outstanding))
        return future

    monkeypatch.setattr(ProcessPoolExecutor, "submit", counting)
    freqs, amps = np.linspace(7000.0, 7600.0, 40), np.linspace(0.0, 10.0, 20)
    chart = stability_chart(
        example.paper_scenario(), "heave", freqs, amps, workers=2, checkpoint=tmp_path / "c.npz"
    )
    # 800 points in 50 tasks of 16; never more than IN_FLIGHT per worker waiting.
    assert len(pending) == 50
    assert max(pending) <= pool_module.IN_FLIGHT * 2
    assert chart.complete and chart.computed == 800
    assert int(np.sum(chart.verdicts == UNSTABLE)) == 40 * 10  # amplitudes 5.26..10
    # The streamed files hold every cell.
    csv = write_chart_csv(chart, tmp_path / "c.csv").read_text().splitlines()
    assert len(csv) == 801 and csv[0].startswith("frequency_rad_s,amplitude,verdict")
    with np.load(write_chart_npz(chart, tmp_path / "c.npz.out.npz")) as data:
        np.testing.assert_array_equal(data["verdicts"], chart.verdicts)


def test_a_grid_beyond_the_cell_limit_is_refused_before_any_work(
    capsys: pytest.CaptureFixture[str],
) -> None:
    # 5000 x 5000 with a limit of 1000 days took 23 GB: now one line naming --grid.
    argv = ["stability", str(PAPER), "--frequency", "7296.6..7296.7 rad/s"]
    argv += ["--amplitude", "0..10 m/s^2", "--grid", "5000x5000", "--max-run-time", "1000 d"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err == (
        "gyrocompass stability: error: --grid: a chart may have at most 4,000,000 cells "
        "(about 0.4 GB of arrays; e.g. 2000x2000); got 5000x5000 = 25,000,000; use a coarser "
        "grid or chart a narrower range"
    )
    # The API refuses it too, before any Floquet work.
    freqs = np.linspace(7000.0, 7600.0, MAX_CHART_CELLS // 10 + 1)
    with pytest.raises(InputError, match=r"^frequencies x amplitudes must be at most 4,000,000"):
        stability_chart(example.paper_scenario(), "heave", freqs, np.linspace(0.0, 1.0, 10))
