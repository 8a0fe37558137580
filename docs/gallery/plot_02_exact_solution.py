"""
The exact solution: drift and the 580 Hz nutation
=================================================

The scenario ``examples/paper.toml`` (the paper's example) integrated for one second
with heyoka's Taylor integrator, the nutation resolved.  The spin axis starts on the
meridian with an azimuth rate of 0.01 rad/s: it nutates at about 580 Hz, with an
amplitude of a few tenths of an arcsecond, about a centre that precesses slowly under
the zeroth-order torque and the base's rates.

The first figure is the one ``gyrocompass simulate`` writes
(:func:`gyrocompass.plots.trajectory_figure`): α and β over the second, and a zoom on
the first five nutation periods.  The second draws the path of the spin axis over the
first 0.1 s, β against α: loops, one per nutation period, strung along the slow drift.
"""

# %%
# Load and integrate
# ------------------
# One second of the paper's example, with the scenario's output step of 0.1 ms (17
# samples per nutation period).
import math

import matplotlib.pyplot as plt
import numpy as np
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass import modes, simulate
from gyrocompass.io import load_scenario
from gyrocompass.plots import angle_scale, nutation_period, trajectory_figure

scenario = load_scenario(EXAMPLES / "paper.toml")
trajectory = simulate(scenario, duration=1.0)
linear = modes(scenario)
print(
    f"{trajectory.n_samples} samples, {trajectory.steps} Taylor steps in "
    f"{trajectory.wall_time:.3f} s (+ {trajectory.setup_time:.2f} s to compile)"
)
print(
    f"nutation: {linear.nutation_frequency:.2f} Hz from the linearised equations, "
    f"T = 2π Je/H = {1e3 * nutation_period(trajectory):.4f} ms"
)
print(f"north-seeking period: {linear.slow_period / 60:.1f} min")

# %%
# The simulation's own figure
# ---------------------------
# :func:`~gyrocompass.plots.trajectory_figure` returns a Matplotlib figure;
# ``plt.figure(fig)`` hands it to pyplot so that the page shows it.
plt.figure(trajectory_figure(trajectory, zoom_periods=5))

# %%
# The path of the spin axis
# -------------------------
# A second run of 0.1 s sampled every 10 µs (172 samples per nutation period), drawn
# β against α in arcseconds and coloured by time: each loop is one nutation period,
# and the loops march along the slow motion of the nutation centre.
fine = simulate(scenario, duration=0.1, output_step=1e-5)
scale = angle_scale(fine.alpha, fine.beta)
fig, ax = plt.subplots(figsize=(8, 4.5), layout="constrained")
path = ax.scatter(fine.alpha / scale.per_unit, fine.beta / scale.per_unit, c=1e3 * fine.t, s=0.5)
fig.colorbar(path, ax=ax, label="time, ms")
ax.set_xlabel(f"α, azimuth from the meridian ({scale.unit})")
ax.set_ylabel(f"β, elevation ({scale.unit})")
ax.set_aspect("equal", adjustable="datalim")
ax.grid(alpha=0.3)
ax.set_title(f"{fine.t[-1] / nutation_period(fine):.0f} nutation periods")
plt.show()

# %%
# How far the centre moves
# ------------------------
# The mean over the last ten nutation periods of the second, against the start: the
# nutation's own amplitude is Je/H times the initial rate.
last = trajectory.t >= trajectory.t[-1] - 10 * nutation_period(trajectory)
instrument = scenario.instrument
amplitude = instrument.equatorial_inertia / abs(instrument.angular_momentum)
amplitude *= scenario.initial.alpha_rate
print(
    f"nutation amplitude Je α̇0/H = {math.degrees(amplitude) * 3600:.3f} arcsec; "
    "centre after 1 s: "
    f"α = {math.degrees(np.mean(trajectory.alpha[last])) * 3600:.2f} arcsec, "
    f"β = {math.degrees(np.mean(trajectory.beta[last])) * 3600:.2f} arcsec"
)
