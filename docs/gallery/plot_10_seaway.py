"""
The gyrocompass in an irregular sea
===================================

A ship in a seaway rolls and pitches in a sum of waves, not in one sine wave.
``examples/seaway.toml`` puts the certification example's instrument (a 3 cm rotor at
20000 rpm, Schuler-tuned at 45°) 2 m above the roll centre of a ship at 12 kn in a
JONSWAP sea of 3 m significant height and 9 s peak period, travelling 135° off the bow
(bow seas from starboard) with cos²ˢ spreading (s = 2); the ship's roll, pitch and yaw
answer it as damped oscillators (RAOs of natural period 12, 7 and 40 s).  The scenario's
base turns the sea into 50 random-phase components of each degree of freedom
(:func:`gyrocompass.model.sea.sea_components`), and
:func:`gyrocompass.analysis.marine.seaway.seaway_run` (what ``gyrocompass seaway`` runs)
simulates the compass from the quiet sea's settle point and reads its heading error.

The first figure is the sea and the ship: the wave spectrum and the RAOs' squared gains
at the mean heading.  The second is an hour in that sea: the deck's roll and pitch (a
few degrees), the heading error (the nutation-averaged model, which holds here: the
waves are a thousandth of the nutation's frequency) with its 10-minute running mean,
the mean a helmsman steering by the compass would follow.  The third checks the
synthesis: the spectrum of the deck's roll over the hour (Welch's estimate) against the
target, the wave spectrum times the roll RAO's squared gain, spread over the wave
directions and mapped to the frequencies the ship meets; their areas are the roll's
variance.  One sea is one draw: a few components near the roll resonance carry most of
its roll, so one seed's spectrum is spiky and its variance well off the target's, while
the mean over 20 seeds follows the target.  The synthesis sets its band on the motion
averaged over the spreading, so the target's roll over that band and over all
frequencies agree to a few parts in a thousand (the printed variances).

An hour is short: the compass is still swinging from the quiet sea's settle point to the
seaway's (its damping time is 1.5 h), so the statistics printed here hold that swing.
``gyrocompass seaway examples/seaway.toml --duration "6 h" --run-in "3 h" --plot
out/seaway.png`` runs the full 6 hours and leaves the first 3 out of the statistics, and
``--courses "45 135" --seeds 8`` averages over seas (:doc:`/seaway`).
"""

# %%
# The sea and the ship
# --------------------
import math
from dataclasses import replace

import matplotlib.pyplot as plt
import numpy as np
from _examples import EXAMPLES  # the project's examples/ folder
from scipy.signal import welch

from gyrocompass.analysis.marine.seaway import WINDOW, seaway_run
from gyrocompass.io import load_scenario
from gyrocompass.model.sea import GRAVITY, bin_edges, sea_components

DEG2 = math.degrees(1.0) ** 2  # rad² to deg²
scenario = load_scenario(EXAMPLES / "seaway.toml")
sea, speed = scenario.base.sea, scenario.base.speed
spectrum = sea.spectrum
print(
    f"{spectrum.kind}: Hs {spectrum.hs:g} m, Tp {spectrum.tp:g} s, heading "
    f"{math.degrees(sea.heading):g} deg, spreading s = {sea.spreading:g}, "
    f"{sea.components} components, ship at {speed / 0.514444:g} kn"
)
components = sea_components(sea, speed)
print(
    f"deck motion: {len(scenario.base.oscillations)} oscillations; rms roll "
    f"{math.degrees(math.sqrt(components.variance('roll'))):.2f} deg, pitch "
    f"{math.degrees(math.sqrt(components.variance('pitch'))):.2f} deg, yaw "
    f"{math.degrees(math.sqrt(components.variance('yaw'))):.2f} deg"
)

w = np.linspace(0.2, 2.5, 800)
we = w - w**2 * speed * np.cos(sea.heading) / GRAVITY  # met at the encounter frequency
beta = np.full_like(w, sea.heading)
fig, ax = plt.subplots(figsize=(8, 3.5), layout="constrained")
ax.plot(w, spectrum.density(w), color="k", label="wave spectrum S(ω), m² s/rad")
ax.set_xlabel("wave frequency ω, rad/s")
ax.set_ylabel("S(ω), m² s/rad")
gains = ax.twinx()
for dof, colour in (("roll", "tab:blue"), ("pitch", "tab:orange"), ("yaw", "tab:green")):
    rao = np.abs(sea.response.transfer(dof, w, we, beta))
    gains.plot(w, np.degrees(rao) ** 2, color=colour, label=f"|RAO|² {dof}")
gains.set_ylabel("|RAO|², deg²/m²")
handles = ax.get_legend_handles_labels()[0] + gains.get_legend_handles_labels()[0]
ax.legend(handles=handles, loc="center right", fontsize=8)
ax.set_title("the sea and the ship's response at the mean heading (135°)", fontsize=10)
ax.grid(alpha=0.3)
plt.show()

# %%
# An hour in the seaway
# ---------------------
# The averaged model from the quiet sea's settle point, sampled every second.
run = seaway_run(scenario, duration=3600.0, model="averaged", step=1.0)
print(
    f"{run.trajectory.model} model, {run.trajectory.wall_time:.1f} s: heading error mean "
    f"{math.degrees(run.mean):+.2f} deg, std {math.degrees(run.std):.2f} deg, worst 10-min "
    f"mean {math.degrees(run.worst_window_mean):+.2f} deg"
)

minutes = run.t / 60.0
fig, (deck, error) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True, layout="constrained")
deck.plot(minutes, np.degrees(run.roll), lw=0.5, label="roll")
deck.plot(minutes, np.degrees(run.pitch), lw=0.5, label="pitch")
deck.set_ylabel("deck angle, deg")
deck.legend(fontsize=8, loc="upper right")
error.plot(minutes, np.degrees(run.heading_error), lw=0.8, color="tab:grey", label="α − α*")
error.plot(
    minutes,
    np.degrees(run.running_mean),
    lw=1.8,
    color="tab:red",
    label=f"{WINDOW / 60:g}-minute running mean",
)
error.axhline(0.0, color="k", lw=0.6)
error.set_ylabel("heading error, deg")
error.set_xlabel("time, min")
error.legend(fontsize=8, loc="upper right")
for ax in (deck, error):
    ax.grid(alpha=0.3)
plt.show()

# %%
# The synthesised roll against its target
# ---------------------------------------
# The target: :math:`S(\omega)\,D(\theta)\,|H_{roll}(\omega, \theta)|^2` over the wave
# frequencies ω and directions θ (D the cos²ˢ spreading about the mean heading, H the
# roll RAO), gathered at the encounter frequency :math:`|\omega_e|` the ship meets each
# at.  The synthesis draws its components between the wave frequencies that hold all but
# a sliver of the motion averaged over the spreading (:func:`~gyrocompass.model.sea.bin_edges`);
# the target is taken over the same band, and over all frequencies for comparison.
# Beside the hour's roll (this sea, seed 1), Welch's estimate averaged over the rolls of
# 20 seeds of the same sea (the components alone, no simulation), per rad/s.
edges = bin_edges(sea, speed)
theta = np.linspace(-math.pi, math.pi, 721)
spread = np.cos(theta / 2.0) ** (2.0 * sea.spreading)
spread /= np.trapezoid(spread, theta)


def roll_target(band: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """|ωe| and the roll variance of each (ω, θ) cell of ``band`` × ``theta``, rad²."""
    ww, tt = np.meshgrid(band, theta, indexing="ij")
    direction = sea.heading + tt
    wwe = ww - ww**2 * speed * np.cos(direction) / GRAVITY
    gain = np.abs(sea.response.transfer("roll", ww.ravel(), wwe.ravel(), direction.ravel()))
    cell = np.gradient(band)[:, None] * (spread * np.gradient(theta))[None, :]
    return np.abs(wwe.ravel()), spectrum.density(ww.ravel()) * cell.ravel() * gain**2


bins = np.linspace(0.0, 3.0, 151)
at, variance = roll_target(np.linspace(edges[0], edges[-1], 1500))
target = np.histogram(at, bins=bins, weights=variance)[0] / np.diff(bins)
everywhere = roll_target(np.linspace(0.05, 20.0 * spectrum.peak_frequency, 6000))[1].sum()

fs = 1.0 / (run.t[1] - run.t[0])
f, psd = welch(run.roll, fs=fs, nperseg=600)
omega = 2.0 * math.pi * f  # one-sided, per Hz -> per rad/s below
seeds = [
    welch(sea_components(replace(sea, seed=seed), speed).series("roll", run.t), fs=fs, nperseg=600)[
        1
    ]
    for seed in range(1, 21)
]
print(
    f"roll variance, deg²: this sea {DEG2 * np.var(run.roll):.2f} over the hour "
    f"({DEG2 * components.variance('roll'):.2f} in its components), 20 seas' mean "
    f"{DEG2 * np.mean([np.sum(p) * f[1] for p in seeds]):.2f}; target over the synthesis's "
    f"band {DEG2 * variance.sum():.2f}, over all frequencies {DEG2 * everywhere:.2f}"
)

fig, ax = plt.subplots(figsize=(8, 3.5), layout="constrained")
ax.plot(omega, DEG2 * psd / (2.0 * math.pi), lw=0.9, label="roll of the hour (seed 1)")
ax.plot(
    omega,
    DEG2 * np.mean(seeds, axis=0) / (2.0 * math.pi),
    lw=1.4,
    label="mean of 20 seeds",
)
ax.stairs(DEG2 * target, bins, color="k", label="target S(ω) D(θ) |RAO|², the synthesis's band")
ax.set_xlim(0.0, 2.0)
ax.set_xlabel("encounter frequency |ωe|, rad/s")
ax.set_ylabel("roll spectrum, deg² s/rad")
ax.legend(fontsize=8)
ax.grid(alpha=0.3)
plt.show()
