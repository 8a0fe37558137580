"""
A voyage: the exact and the nutation-averaged model
===================================================

``examples/voyage.toml`` is five minutes of a ship in a swell: two minutes on course
30°, a turn to 120° at 3°/s, a minute steady, then a speed increase from 15 to 20 kn,
with the latitude following the track and the full Coriolis and transport acceleration.
The exact model resolves the 580 Hz nutation over all of it; the averaged model
integrates only its guiding centre, with steps set by the slow motion and the swell.
:func:`gyrocompass.choose_model` says which model a run may use, and why.

The figure's top panel is the ship's course and speed, the middle one the azimuth α of
the spin axis: the averaged model (line) and the mean of the exact solution over
windows of one nutation period (dots), computed by
:func:`gyrocompass.analysis.compare_averaged`; the bottom panel is their difference, on a
logarithmic axis: it grows during the turn and stays below 10⁻¹² rad (a millionth of an
arcsecond) while α moves by more than a degree.
"""

# %%
# Which model, and why
# --------------------

import matplotlib.pyplot as plt
import numpy as np
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass import choose_model, simulate
from gyrocompass.analysis import compare_averaged
from gyrocompass.io import load_scenario

voyage = load_scenario(EXAMPLES / "voyage.toml")
choice = choose_model(voyage, "auto")
print(choice.model, "--", choice.reason)

# %%
# Both models over the voyage
# ---------------------------
# The whole five minutes (a few seconds for the exact run); a 24-h voyage is the same
# call with ``duration=86400.0`` on the averaged model (``model="auto"``), where the
# exact one would take 288 times as long as the exact run here (:doc:`/voyages`).
duration = voyage.simulation.duration
averaged = simulate(voyage, model="averaged", output_step=0.5)
comparison = compare_averaged(voyage, duration, windows=60)
print(
    f"exact: {comparison.exact.steps} steps in {comparison.exact.wall_time:.2f} s; "
    f"averaged: {comparison.averaged.steps} steps in {comparison.averaged.wall_time:.3f} s "
    f"(speed-up {comparison.speedup:.0f})"
)
print(
    f"largest difference over {len(comparison.t)} windows: "
    f"|Δα| = {comparison.max_abs_dalpha:.2e} rad, |Δβ| = {comparison.max_abs_dbeta:.2e} rad"
)

# %%
# The figure
# ----------
minutes = averaged.t / 60.0
fig, (ship, azimuth, gap) = plt.subplots(
    3, 1, figsize=(9, 8), sharex=True, layout="constrained", height_ratios=(1, 2, 1)
)
ship.plot(minutes, np.degrees(averaged.course), color="tab:blue")
ship.set_ylabel("course, deg", color="tab:blue")
knots = ship.twinx()
knots.plot(minutes, averaged.speed * 3600.0 / 1852.0, color="tab:orange")
knots.set_ylabel("speed, kn", color="tab:orange")
azimuth.plot(minutes, np.degrees(averaged.alpha), label="averaged model")
azimuth.plot(
    comparison.t / 60.0,
    np.degrees(comparison.exact_alpha),
    "o",
    ms=3,
    color="black",
    label="exact, mean over a nutation period",
)
azimuth.set_ylabel("α, deg")
azimuth.legend(fontsize=8)
for name, marker in (("alpha", "o-"), ("beta", "s-")):
    difference = getattr(comparison, f"averaged_{name}") - getattr(comparison, f"exact_{name}")
    gap.semilogy(
        comparison.t / 60.0,
        np.abs(difference),
        marker,
        ms=3,
        label="|Δα|" if name == "alpha" else "|Δβ|",
    )
gap.set_ylabel("|averaged − exact|, rad")
gap.set_xlabel("time, min")
gap.legend(fontsize=8)
for ax in (ship, azimuth, gap):
    ax.grid(alpha=0.3)
fig.suptitle("voyage.toml: turn at 2 min, speed change at 3.5 min, heave swell of 8 s")
plt.show()
