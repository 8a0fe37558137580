"""The stability chart's figure draws what it is given: regions, boundaries, predictions."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gyrocompass.analysis import modes
from gyrocompass.analysis.stability import stability_chart
from gyrocompass.paper import example
from gyrocompass.plots import BoundaryCurve, plot_stability_chart, stability_figure


def test_chart_figure_with_predicted_boundaries(tmp_path: Path) -> None:
    sc = example.paper_scenario()
    nu = 2.0 * modes(sc).nutation_angular_frequency
    chart = stability_chart(
        sc, "heave", nu + np.linspace(-6e-4, 6e-4, 4), [0.0, 10.0], workers=1, refine=1e-5
    )
    assert chart.boundaries  # two edges at 10 m/s^2, bracketed to the tolerance
    assert all(abs(b.unstable_frequency - b.stable_frequency) <= 1e-5 for b in chart.boundaries)
    amps = np.array([0.0, 10.0])
    predicted = [BoundaryCurve("predicted edge", nu - 5.3e-5 * amps, amps)]
    fig = stability_figure(chart, predicted)
    labels = [t.get_text() for t in fig.axes[0].texts]
    assert "2ωn" in labels
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "predicted edge" in legend and "Floquet boundary (bisection)" in legend
    path = plot_stability_chart(chart, tmp_path / "chart.png", predicted)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
