"""
Steady state: the speed error and the modes
===========================================

Where does the spin axis come to rest on a ship under way, and how does it oscillate
about that position?  :func:`gyrocompass.equilibrium` solves the full nonlinear
equations for their steady position, :func:`gyrocompass.modes` linearises them there.
The paper's instrument (``examples/paper.toml``) at 100 km/h is set on every course at
four latitudes.

In the first panel the markers are the equilibrium's azimuth α* and the lines the
classical speed error :math:`\\tan\\delta = v\\cos K/(R\\omega\\cos\\varphi + v\\sin K)`:
on a ship at steady speed they coincide (to rounding).  The second panel adds the
paper's steady base acceleration of 1 m/s² east and north: the pendulum hangs off the
vertical and the axis settles away from δ, by degrees.  The table after it gives the
two frequencies of the small oscillations: the nutation, set by the rotor alone, and the
slow north-seeking period, which grows with latitude.
"""

# %%
# The scenario, on a steady course
# --------------------------------
# ``examples/paper.toml`` without its steady acceleration; every other input is the
# paper's.  A small grid (4 latitudes × 25 courses, a second or two): widen
# ``latitudes`` and ``courses`` for a finer chart, each point takes milliseconds.
import dataclasses
import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass import equilibrium, modes
from gyrocompass.io import load_scenario

paper = load_scenario(EXAMPLES / "paper.toml")
latitudes = np.radians([0.0, 30.0, 60.0, 70.0])
courses = np.radians(np.linspace(0.0, 360.0, 25))


def on(latitude: float, course: float, acceleration: tuple[float, float, float]):
    """The paper's scenario at another latitude and course and a steady acceleration."""
    base = dataclasses.replace(
        paper.base, latitude=latitude, course=course, acceleration=acceleration
    )
    return dataclasses.replace(paper, base=base)


steady = {lat: [equilibrium(on(lat, k, (0.0, 0.0, 0.0))) for k in courses] for lat in latitudes}
accelerated = {
    lat: [equilibrium(on(lat, k, paper.base.acceleration)) for k in courses] for lat in latitudes
}
largest = max(abs(e.difference) for row in steady.values() for e in row)
print(f"steady ship: largest |α* − δ| = {largest:.2g} rad")

# %%
# The speed error, and what an acceleration does to it
# ----------------------------------------------------
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.5), sharex=True, layout="constrained")
for lat in latitudes:
    label = f"φ = {math.degrees(lat):.0f}°"
    alpha = np.degrees([e.alpha for e in steady[lat]])
    delta = np.degrees([e.classical_speed_error for e in steady[lat]])
    (line,) = left.plot(np.degrees(courses), delta, lw=1.2, label=label)
    left.plot(np.degrees(courses), alpha, "o", ms=3.5, color=line.get_color())
    shift = np.degrees([e.difference for e in accelerated[lat]])
    right.plot(np.degrees(courses), shift, "o-", ms=3, color=line.get_color(), label=label)
left.set_title("steady ship: α* (markers) and δ (lines)", fontsize=10)
left.set_ylabel("speed error, deg (+ west)")
right.set_title("with a = (1, 1, 0) m/s² east, north, up: α* − δ", fontsize=10)
right.set_ylabel("deg")
for ax in (left, right):
    ax.set_xlabel("course K, deg")
    ax.set_xticks(range(0, 361, 90))
    ax.grid(alpha=0.3)
left.legend(fontsize=8)
plt.show()

# %%
# The small oscillations about the steady position
# ------------------------------------------------
# On course north at each latitude (the paper's 100 km/h, no acceleration): the nutation
# does not depend on where the ship is; the north-seeking period does.
rows = []
for lat in latitudes:
    m = modes(on(lat, 0.0, (0.0, 0.0, 0.0)))
    rows.append(
        {
            "latitude, deg": round(math.degrees(lat)),
            "α*, deg": math.degrees(m.equilibrium.alpha),
            "β*, deg": math.degrees(m.equilibrium.beta),
            "nutation, Hz": m.nutation_frequency,
            "north-seeking period, min": m.slow_period / 60.0,
            "stable": m.stable,
        }
    )
pd.DataFrame(rows).style.format(precision=4).hide(axis="index")
