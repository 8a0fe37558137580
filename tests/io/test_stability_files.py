"""A stability chart's CSV holds plain numbers: read back with the csv module, every value
equals the NPZ's."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gyrocompass.analysis.stability import pool as pool_module
from gyrocompass.analysis.stability.chart import STABLE, UNSTABLE, VERDICTS, stability_chart
from gyrocompass.io.stability import CHART_COLUMNS, write_chart_csv, write_chart_npz
from gyrocompass.paper import example


def _stand_in(system: Any, flow: Any, nu: float, amp: float) -> tuple:
    """A Floquet point in no time: unstable above 5 m/s^2, with exponents that need all
    17 digits to read back."""
    unstable = amp > 5.0
    rho = 1.0 + (amp / 7.0 if unstable else 0.0)
    return (
        UNSTABLE if unstable else STABLE,
        np.full(4, rho + 0j),
        rho,
        math.log(rho) / 3.0 if unstable else -1.0 / 3.0,
        0.1 + nu * 1e-5,
        1e-9 * amp,  # the exponent's error bar
    )


def test_the_csv_holds_numbers_equal_to_the_npz(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    # The CSV held "np.float64(7296.6024)" (a NumPy scalar's repr): float() refused it.
    monkeypatch.setattr(pool_module, "_evaluate", _stand_in)
    freqs, amps = np.linspace(7296.6024, 7296.6042, 5), np.linspace(0.0, 10.0, 3)
    chart = stability_chart(example.paper_scenario(), "heave", freqs, amps, workers=1)
    with write_chart_csv(chart, tmp_path / "c.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert tuple(rows[0]) == CHART_COLUMNS
    with np.load(write_chart_npz(chart, tmp_path / "c.npz")) as data:
        arrays = {k: data[k] for k in data.files}
    assert len(rows) == len(freqs) * len(amps)
    for k, row in enumerate(rows):
        i, j = divmod(k, len(freqs))
        # The text is Python's shortest round trip of a double: the same number, bit for bit.
        assert float(row["frequency_rad_s"]) == arrays["frequencies"][j]
        assert float(row["amplitude"]) == arrays["amplitudes"][i]
        assert float(row["spectral_radius"]) == arrays["spectral_radius"][i, j]
        assert float(row["largest_exponent_1_s"]) == arrays["largest_exponent"][i, j]
        assert float(row["margin"]) == arrays["margin"][i, j]
        assert row["verdict"] == VERDICTS[int(arrays["verdicts"][i, j])]
        assert int(row["region"]) == arrays["regions"][i, j]
    assert {r["verdict"] for r in rows} == {"stable", "unstable"}
