"""
The compass on the bridge: headings and NMEA sentences
======================================================

What a bridge sees of the simulated compass: the ship's heading as this compass reads
it, ψ + α (the card follows the spin axis, at azimuth α positive west), beside the true
heading ψ, and the rate of turn.
:func:`gyrocompass.analysis.marine.bridge.compass_readings` turns a run's samples into
those readings, :func:`gyrocompass.io.nmea.gyro_sentences` into the NMEA 0183 sentences
(``$HEHDT``, ``$HETHS``, ``$HEROT``) that ``gyrocompass stream`` sends to an autopilot
or an ECDIS (:doc:`/nmea`).

The run is ``examples/voyage.toml`` on the model :func:`gyrocompass.choose_model`
picks (here the averaged one), sampled once a second.  In the figure the top panel is
the true and the compass heading through the turn, the middle one the compass error
(true minus compass, −α) in arcminutes: the spin axis starts on the meridian, not at its
settle point, and begins its north-seeking swing (a period of hours), which the turn
hastens; the sentences carry that error uncorrected.  The shading marks the turn and
the speed change; the bottom panel is the rate of turn the ROT sentence sends.
"""

# %%
# The readings
# ------------
import math

import matplotlib.pyplot as plt
import numpy as np
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass import simulate
from gyrocompass.analysis.marine.bridge import compass_readings
from gyrocompass.io import load_scenario
from gyrocompass.io.nmea import THS_MODES, gyro_sentences

voyage = load_scenario(EXAMPLES / "voyage.toml")
run = simulate(voyage, model="auto", output_step=1.0)
print(run.model_reason)
readings = compass_readings(voyage, run.t, np.column_stack(run.columns()))

# %%
# The sentences of a few readings
# -------------------------------
# One reading every 30 s: THS's mode is ``A`` (autonomous), and ``E`` (estimated) while
# the turn or the speed change is under way, as ``gyrocompass stream`` sends it.
for i in range(0, len(readings.t), 30):
    mode = THS_MODES["estimated" if readings.manoeuvring[i] else "autonomous"]
    text = gyro_sentences(float(readings.heading[i]), float(readings.rate_of_turn[i]), mode)
    print(f"t = {readings.t[i]:5.0f} s  " + "  ".join(text.split()))

# %%
# Headings, compass error and rate of turn
# ----------------------------------------
minutes = readings.t / 60.0
fig, (heading, error, rate) = plt.subplots(
    3, 1, figsize=(9, 7.5), sharex=True, layout="constrained", height_ratios=(2, 2, 1)
)
heading.plot(minutes, np.degrees(readings.true_heading), label="true heading ψ", lw=2.5)
heading.plot(minutes, np.degrees(readings.heading), label="compass ψ + α", lw=1.0)
heading.set_ylabel("heading, deg")
heading.legend(fontsize=8)
error.plot(minutes, np.degrees(readings.compass_error) * 60.0, color="tab:red")
error.set_ylabel("compass error −α, arcmin")
rate.plot(minutes, np.degrees(readings.rate_of_turn) * 60.0, color="tab:green")
rate.set_ylabel("rate of turn, deg/min")
rate.set_xlabel("time, min")
for ax in (heading, error, rate):
    ax.fill_between(
        minutes,
        0,
        1,
        where=readings.manoeuvring,
        transform=ax.get_xaxis_transform(),
        color="grey",
        alpha=0.15,
        lw=0,
    )
    ax.grid(alpha=0.3)
fig.suptitle(f"voyage.toml on the {run.model} model: what the compass sends")
plt.show()

# %%
# The last reading
# ----------------
print(
    f"true {math.degrees(readings.true_heading[-1]):.3f}°, compass "
    f"{math.degrees(readings.heading[-1]):.3f}°, error "
    f"{math.degrees(readings.compass_error[-1]) * 60:.2f}′"
)
