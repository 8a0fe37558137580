"""The stability chart's figure reads as the analysis says: the detuning from the
resonance named in the title, one notation for regions and predictions, the predicted
curve from the tongue's tip, the legend off the tongue, the colour as exponent or
e-folding time, and a note where a prediction is absent (on a vibration table too)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gyrocompass.analysis.stability import pool as pool_module
from gyrocompass.analysis.stability.chart import STABLE, UNSTABLE, stability_chart
from gyrocompass.analysis.stability.regions import chart_resonance
from gyrocompass.analysis.stability.vibration import predicted_boundaries, vibration_analysis
from gyrocompass.cli.main import main
from gyrocompass.paper import example
from gyrocompass.plots import BoundaryCurve, stability_figure

ROOT = Path(__file__).resolve().parents[2]
NU = 7296.6032737  # about 2 omega_n of the paper's example


def _stand_in(system: Any, flow: Any, nu: float, amp: float) -> tuple:
    """A Floquet point in no time: a wedge-shaped tongue about NU, exponent 1e-4 amp."""
    unstable = abs(nu - NU) < 5e-5 * amp
    lam = 1e-4 * amp if unstable else 0.0
    rho = math.exp(lam * 2 * math.pi / nu)
    return (UNSTABLE if unstable else STABLE, np.full(4, rho + 0j), rho, lam, 0.1, 0.0)


@pytest.fixture
def chart(monkeypatch: pytest.MonkeyPatch) -> Any:
    monkeypatch.setattr(pool_module, "_evaluate", _stand_in)
    freqs = NU + np.linspace(-8e-4, 8e-4, 33)
    return stability_chart(
        example.paper_scenario(), "heave", freqs, np.linspace(0.0, 10.0, 11), workers=1
    )


def test_the_figure_reads_as_the_analysis_says(chart: Any) -> None:
    va = vibration_analysis(example.paper_scenario(), "heave")
    bounds = predicted_boundaries(
        va, chart.amplitudes, frequency_range=(chart.frequencies[0], chart.frequencies[-1])
    )
    curves = [BoundaryCurve(b.legend, *b.outline()) for b in bounds]
    reference = chart_resonance(chart.frequencies, chart.resonances)
    assert reference is not None and reference.symbol == "2ωn"
    fig = stability_figure(chart, curves, title="paper", reference=reference)
    fig.canvas.draw()
    ax = fig.axes[0]
    # The detuning, without matplotlib's offset ("+7.2966e3") on the frequency axis.
    assert ax.get_xlabel() == "detuning ν − 2ωn [rad/s]"
    assert ax.xaxis.get_offset_text().get_text() == ""
    centre = reference.angular_frequency
    span = (chart.frequencies[0] - centre, chart.frequencies[-1] - centre)
    assert ax.get_xlim() == pytest.approx(span, abs=1e-12)
    # The title names the scenario, the axis, the tongue and its frequency.
    title = ax.get_title()
    assert title.startswith("paper: heave excitation, tongue 2ωn = 7296.6032")
    # One notation: the region's label is the prediction's symbol.
    assert [t.get_text() for t in ax.texts] == ["2ωn"]
    assert curves[0].label == "averaging, first order: 2ωn"
    # The label sits above the tip, inside the axes (it overlapped the axis below it).
    (label,) = ax.texts
    assert label.get_window_extent().y0 > ax.get_window_extent().y0
    # The predicted curve starts at the tip: zero amplitude at the resonance frequency.
    line = ax.get_lines()[0]
    x, y = line.get_xdata(), line.get_ydata()
    assert y[0] == 0.0 and x[0] == pytest.approx(
        va.resonance("principal 2ω[nutation]").frequency - reference.angular_frequency,
        abs=1e-9,
    )
    # The legend is the figure's, outside the axes: it covers no edge of the tongue.
    assert ax.get_legend() is None
    (legend,) = fig.legends
    box, axes_box = legend.get_window_extent(), ax.get_window_extent()
    assert box.y1 <= axes_box.y0
    # The colour bar: the exponent by default.
    assert fig.axes[1].get_ylabel() == "log10 largest exponent λ [1/s]"


def test_the_chart_is_centred_on_its_largest_region(chart: Any) -> None:
    # The middle of a chart may lie nearer a closed tongue (omega_n - omega_s beside
    # omega_n + omega_s): the detuning is measured from the resonance of the largest
    # unstable region, and a combination is bracketed in the axis label.
    (region,) = chart.region_info
    assert chart_resonance(chart.frequencies, chart.resonances, chart.region_info) is (
        region.resonance
    )
    comb = next(r for r in chart.resonances if r.label == "(wn+ws)/1")
    far = chart.frequencies - chart.frequencies.mean() + comb.angular_frequency
    far = far - 2.0 * chart.slow_frequency + 1e-5  # nearest omega_n - omega_s
    assert chart_resonance(far, chart.resonances).label == "(wn-ws)/1"  # type: ignore[union-attr]
    fig = stability_figure(chart, reference=comb)
    assert fig.axes[0].get_xlabel() == "detuning ν − (ωn+ωs) [rad/s]"


def test_the_colour_bar_as_e_folding_time_and_notes_on_the_figure(chart: Any) -> None:
    fig = stability_figure(
        chart, colour="e-folding", notes=["no averaging prediction: the instrument is damped"]
    )
    assert fig.axes[1].get_ylabel() == "log10 e-folding time 1/λ [s]"
    # The largest exponent 1e-3 1/s is the shortest e-folding time, 1000 s.
    image = fig.axes[0].get_images()[-1]
    assert np.nanmin(image.get_array()) == pytest.approx(math.log10(1.0 / 1e-3), abs=1e-9)
    assert fig.axes[0].get_title().splitlines()[-1] == (
        "no averaging prediction: the instrument is damped"
    )
    with pytest.raises(ValueError, match="colour must be one of exponent, e-folding"):
        stability_figure(chart, colour="growth")  # type: ignore[arg-type]


def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> dict[str, Any]:
    assert main(argv) == 0
    return dict(json.loads(capsys.readouterr().out))


def test_a_vibration_table_chart_draws_the_averaging(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # earth.rate = 0: the averaging was refused ("the steady position ... is undefined")
    # and only stderr said so.  Now both orders are drawn about the level rest point.
    argv = ["stability", str(ROOT / "examples" / "vibration-table.toml"), "--axis", "heave"]
    argv += ["--frequency", "7296.6030..7296.6036 rad/s", "--amplitude", "0..10 m/s^2"]
    argv += ["--grid", "6x2", "--workers", "1", "--out", str(tmp_path), "--json"]
    argv += ["--colour", "e-folding"]
    summary = _run(argv, capsys)
    assert summary["predicted_boundaries"] == ["principal 2ω[nutation]"]
    assert summary["predicted_boundaries_second_order"] == ["principal 2ω[nutation]"]
    # The two orders differ by rounding here: the figure says by how much.
    (note,) = summary["prediction_notes"]
    assert note.startswith("the second order moves the first order's edges by at most")
    assert (tmp_path / "stability.png").read_bytes()[:4] == b"\x89PNG"


def test_an_absent_prediction_is_explained_on_the_figure(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # A damped instrument: no averaging (its A0 is not conservative); the note, on
    # stderr only before, is now in the summary and under the figure's title.
    text = (ROOT / "examples" / "paper.toml").read_text()
    text += '\n[damping]\ninner_viscous = "5e-5 N*m*s/rad"\n'
    scenario = tmp_path / "damped.toml"
    scenario.write_text(text)
    argv = ["stability", str(scenario), "--axis", "heave", "--frequency"]
    argv += ["7296.6030..7296.6036 rad/s", "--amplitude", "0..10 m/s^2", "--grid", "4x2"]
    argv += ["--workers", "1", "--out", str(tmp_path / "out"), "--json"]
    summary = _run(argv, capsys)
    assert summary["predicted_boundaries"] == []
    (note,) = summary["prediction_notes"]
    assert note.startswith("no averaging prediction: vibration_analysis needs the conservative")
