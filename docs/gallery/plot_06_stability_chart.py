"""
A stability chart on a heaving base
===================================

A base that heaves at angular frequency ν with amplitude a pumps the gyrocompass
parametrically: near ν = 2ωn (twice the nutation frequency) a tongue of instability
opens from the quiet base.  :func:`gyrocompass.analysis.stability.stability_chart`
decides each cell of a frequency × amplitude grid from the Floquet multipliers of the
linearised equations over one period of the excitation;
:func:`~gyrocompass.analysis.stability.vibration.predicted_boundaries` gives the
boundaries that first-order averaging (Krylov–Bogolyubov) predicts.

In the figure the pale cells are stable, the coloured ones unstable (colour: the largest
characteristic exponent, log scale); the label at the tongue's tip names its resonance
(2ωn, the principal one); the lines are the averaging's boundaries, and the unstable
cells lie between them to the resolution of the grid.  The chart is small (16 × 11
cells, a few seconds in one process); ``gyrocompass stability examples/paper.toml --frequency
"7296.6024..7296.6042 rad/s" --amplitude "0..10 m/s^2" --grid 40x20 --axis heave``
computes the full chart on every core (:doc:`/stability`).
"""

# %%
# The chart
# ---------
# The paper's example on a heaving base, frequencies across the principal resonance
# 2ωn = 7296.6033 rad/s, amplitudes up to 10 m/s².

import matplotlib.pyplot as plt
import numpy as np
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass.analysis.stability import stability_chart
from gyrocompass.analysis.stability.vibration import predicted_boundaries, vibration_analysis
from gyrocompass.io import load_scenario
from gyrocompass.plots import BoundaryCurve, stability_figure

scenario = load_scenario(EXAMPLES / "paper.toml")
frequencies = np.linspace(7296.6024, 7296.6042, 16)
amplitudes = np.linspace(0.0, 10.0, 11)
chart = stability_chart(scenario, "heave", frequencies, amplitudes, workers=1)
summary = chart.summary()
print(f"{summary['cells']} in {chart.wall_time:.1f} s")
for region in chart.region_info:
    print(
        f"region {region.index}: {region.cells} cells, tip at ν = "
        f"{region.tip_frequency:.4f} rad/s, a = {region.tip_amplitude:g} m/s², "
        f"resonance {region.resonance.label if region.resonance else '?'}, largest "
        f"exponent {region.largest_exponent:.2e} 1/s"
    )

# %%
# The averaging's prediction
# --------------------------
# The boundaries of first-order averaging at the chart's amplitudes, as curves to draw
# over the chart.
analysis = vibration_analysis(scenario, "heave")
predicted = [
    BoundaryCurve(b.label, *b.outline())
    for b in predicted_boundaries(
        analysis, amplitudes[amplitudes > 0], frequency_range=(frequencies[0], frequencies[-1])
    )
]
print([curve.label for curve in predicted])

# %%
# The figure
# ----------
# :func:`~gyrocompass.plots.stability_figure` draws the chart (the figure
# ``gyrocompass stability`` writes); ``plt.figure(fig)`` puts it on the page.
plt.figure(stability_figure(chart, predicted, title="paper.toml, heave, 16 × 11 cells"))
