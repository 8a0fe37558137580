"""
Certification against IMO A.821
===============================

:func:`gyrocompass.analysis.marine.certification.certify` runs every performance clause
of a standard (IMO A.424, A.821 or ISO 22090-1) on an instrument: the run-ups from
switch-on, the settle point and its spread, repeatability, settling while rolling and
pitching, the error after a speed change and after a 180° course change, the residual
error after the speed and course correction.  Each clause reports its conditions,
limit, measured value, margin, verdict and the model its simulations used.

``examples/certify-small.toml`` is a real gyrocompass's slow dynamics (Schuler-tuned at
45°, damped in tilt, with a nutation damper) on a small rotor spun at 10 rad/s, so
that the whole suite runs in seconds.  The figure draws each clause's heading-error
record inside the band its limit allows (red dashes), with the settling time marked
in green: the envelope of the standard against what the instrument does.  It passes
every clause but settling while rolling, where the readings at a 15-s roll leave the
settle-point band.  ``gyrocompass certify examples/certify.toml --standard a821
--report out/cert`` certifies the full-size instrument (the paper's rotor); :doc:`/certification`
says where each clause and its limit come from.
"""

# %%
# Run the suite
# -------------
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from gyrocompass.analysis.marine.certification import certify
from gyrocompass.io import load_scenario


def examples_folder() -> Path:
    """The project's ``examples/`` folder, found upward from this script (or from the
    working directory when the script runs without a file, as in a notebook)."""
    try:
        start = Path(__file__).resolve().parent
    except NameError:
        start = Path.cwd()
    for folder in (start, *start.parents):
        if (folder / "examples" / "paper.toml").is_file():
            return folder / "examples"
    raise FileNotFoundError(f"no examples/paper.toml above {start}")


EXAMPLES = examples_folder()
instrument = load_scenario(EXAMPLES / "certify-small.toml")
result = certify(instrument, "a821")
print(f"{result.standard.title}: {'PASS' if result.passed else 'FAIL'} ({result.wall_time:.1f} s)")
for check in result.stability:
    print(check.line())

# %%
# Every clause
# ------------
pd.DataFrame(
    [
        {
            "clause": c.title,
            "source": c.source,
            "measured": c.measured,
            "limit": c.limit,
            "margin": c.margin,
            "unit": c.unit,
            "verdict": c.verdict,
            "model": c.model,
        }
        for c in result.clauses
    ]
).style.format(precision=3).hide(axis="index")

# %%
# The records inside their limits
# -------------------------------
recorded = [c for c in result.clauses if len(c.t)]
fig, axes = plt.subplots(
    (len(recorded) + 2) // 3,
    3,
    figsize=(11, 2.6 * ((len(recorded) + 2) // 3)),
    layout="constrained",
)
for ax, clause in zip(axes.flat, recorded, strict=False):
    colour = "tab:red" if clause.verdict == "fail" else "tab:blue"
    if clause.key == "residual":  # one reading per course
        ax.plot(clause.t, clause.error, "o-", color=colour)
        ax.set_xlabel("course, deg")
    else:
        ax.plot(clause.t / 3600.0, clause.error, color=colour, lw=0.9)
        ax.set_xlabel("time, h")
        if clause.marker is not None and np.isfinite(clause.marker):
            ax.axvline(clause.marker / 3600.0, color="tab:green", lw=1.0)
    if clause.band is not None:
        for sign in (1.0, -1.0):
            ax.axhline(sign * clause.band, color="tab:red", ls="--", lw=0.9)
    ax.set_ylabel("heading error, deg")
    ax.set_title(f"{clause.key}: {clause.verdict}", fontsize=9)
    ax.grid(alpha=0.3)
for ax in axes.flat[len(recorded) :]:
    ax.set_axis_off()
plt.show()
