"""
The slow tongue at twice the north-seeking frequency
====================================================

Heave at ν ≈ 2ωs (ωs = 1.86·10⁻⁴ rad/s in the paper's example: an excitation period of
4.7 h, ten million nutation periods) pumps the north-seeking motion parametrically, as
heave at 2ωn pumps the nutation (the chart of the sixth example).  One period of the
full equations at this frequency would take the better part of an hour, so
:func:`gyrocompass.analysis.stability.stability_chart` with ``slow=True`` decides each
cell by :func:`~gyrocompass.analysis.stability.slow_floquet`'s reduced model
(``slow_method="reduced"``, the default): the precession equations, the full equations
with the nutation averaged out, whose variational system has two states and no nutation
to follow (a few milliseconds a cell).  Its verdicts carry an error bar: a cell is
"unstable" only when its whole interval grows.

In the figure the pale cells are stable, the coloured ones unstable (colour: the largest
characteristic exponent); the lines are the boundaries first-order averaging
(Krylov–Bogolyubov) predicts about 2ωs.  The chart's tongue lies between them to the
resolution of the grid: the reduced model and the averaging agree on where the tongue
is, to about 1 % of its half-width at 1 m/s² (:doc:`/stability`).  They differ in how
fast it grows: at the centre of the tongue at 1 m/s² the averaging's growth rate, first
order in the amplitude, is about 0.1 % above the reduced model's (printed below).

The chart is small (20 × 12 cells, one process); ``gyrocompass stability
examples/paper.toml --frequency "3.3e-4..4.1e-4 rad/s" --amplitude "0..1 m/s^2" --grid
100x100 --axis heave --slow`` computes a 100 × 100 chart on every core (under a minute).
"""

# %%
# The chart
# ---------
import math

import matplotlib.pyplot as plt
import numpy as np
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass import modes
from gyrocompass.analysis.stability import Excitation, slow_floquet, stability_chart
from gyrocompass.analysis.stability.vibration import predicted_boundaries, vibration_analysis
from gyrocompass.io import load_scenario
from gyrocompass.plots import BoundaryCurve, stability_figure

scenario = load_scenario(EXAMPLES / "paper.toml")
ws = modes(scenario).slow_angular_frequency
print(f"ωs = {ws:.6e} rad/s, 2ωs = {2 * ws:.6e} rad/s (period {math.pi / ws / 3600:.2f} h)")
frequencies = np.linspace(3.3e-4, 4.1e-4, 20)
amplitudes = np.linspace(0.0, 1.0, 12)
chart = stability_chart(
    scenario, "heave", frequencies, amplitudes, workers=1, slow=True, slow_method="reduced"
)
print(f"{chart.summary()['cells']} in {chart.wall_time:.1f} s")

# %%
# The averaging's boundaries and growth rate
# ------------------------------------------
analysis = vibration_analysis(scenario, "heave")
predicted = [
    BoundaryCurve(b.label, *b.outline())
    for b in predicted_boundaries(
        analysis, amplitudes[amplitudes > 0], frequency_range=(frequencies[0], frequencies[-1])
    )
]
resonance = next(
    r
    for r in analysis.resonances
    if r.harmonic == 1 and frequencies[0] < r.frequency < frequencies[-1]
)
tongue = resonance.tongue(1.0)
print(
    f"averaging, {resonance.label} at 1 m/s²: {tongue.lower:.7e} .. {tongue.upper:.7e} "
    f"rad/s, centre {tongue.centre:.7e} rad/s, growth rate {tongue.growth_rate:.7e} 1/s"
)
centre = slow_floquet(scenario, Excitation("heave", 1.0, tongue.centre), method="reduced")
print(
    f"reduced model at that centre: exponent {centre.largest_exponent:.7e} "
    f"± {centre.exponent_error:.1e} 1/s ({centre.verdict}); the averaging is "
    f"{100 * (tongue.growth_rate / centre.largest_exponent - 1):+.3f} % off"
)

# %%
# The figure
# ----------
plt.figure(
    stability_figure(chart, predicted, title="paper.toml, heave about 2ωs, reduced model, 20 × 12")
)
