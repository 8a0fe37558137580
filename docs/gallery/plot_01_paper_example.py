"""
The paper's example, row by row
===============================

Levchuk and Tsidylo (2012) close with a numerical example: a 0.46 kg steel rotor spun at
20 000 rpm, on a ship at 60° latitude making 100 km/h on course 30°.
:func:`gyrocompass.paper.reproduce_paper` sets every number the paper prints beside its
recomputation by the paper's own method and, where one applies, the value measured on
the exact numerical solution.  This page prints a few of those rows and draws how far
each printed number is from its reference, section by section.

In the figure, each dot is one printed number: its distance from the line at 1 is its
relative difference from the exact value (or from the recomputed one where the exact
solution has nothing to say).  Green dots agree, orange ones differ within the printed
rounding, red ones differ; the roots printed for (24) and some coefficients of the
second approximation (22) stand far out.  ``gyrocompass paper --report out/report``
writes the whole table with a note per row.
"""

# %%
# Reproduce the example
# ---------------------
# The reproduction recomputes the paper's quantities and runs the short exact
# simulations behind its ``exact`` column (about a second).
import time

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from gyrocompass.paper import reproduce_paper

start = time.perf_counter()
reproduction = reproduce_paper()
print(f"{len(reproduction.rows)} rows in {time.perf_counter() - start:.1f} s")

# %%
# A few rows: printed, recomputed, exact
# --------------------------------------
# The nutation frequency comes out as printed, within its rounding (ω0 = 3640 rad/s was
# computed from the rounded H and Je); the coefficient B3 of (16) inherits the sign
# slip of eq. (11); the first approximation (15) as printed has no drift, where the
# exact solution precesses at 3.9·10⁻⁵ rad/s; the averaged drift printed is about nine
# times the drift measured on the exact solution, which the complete second-order
# average matches.
quantities = [
    "H, kinetic moment",
    "ω0, nutation angular frequency",
    "nutation frequency",
    "Je/H, amplitude of α1 per unit initial rate",
    "B3",
    "C_α1, drift of the first approximation",
    "precession from the zeroth-order torque",
    "⟨α̇2⟩ / α̇0², paper's rule",
    "⟨α̇2⟩ / α̇0², complete second order",
]
table = pd.DataFrame(
    [
        {
            "quantity": row.quantity,
            "eq.": row.equation,
            "printed": row.printed or "",
            "recomputed": row.recomputed,
            "exact": row.exact,
            "unit": row.unit,
            "verdict": row.verdict,
        }
        for row in map(reproduction.row, quantities)
    ]
)
table.style.format({"recomputed": "{:.4g}", "exact": "{:.4g}"}, na_rep="")

# %%
# Every printed number against its reference
# ------------------------------------------
# ``Row.reference`` is the exact value where there is one, else the recomputed one;
# the ratio printed/reference is drawn on a logarithmic axis (its magnitude: a
# printed number of the wrong sign is drawn at the ratio of the magnitudes, as a
# hollow marker).
colours = {"agrees": "tab:green", "differs within rounding": "tab:orange", "differs": "tab:red"}
sections = reproduction.sections
bounds = [index for _, index in sections[1:]] + [len(reproduction.rows)]

fig, ax = plt.subplots(figsize=(9, 6), layout="constrained")
ticks = []
for k, ((title, first), last) in enumerate(zip(sections, bounds, strict=True)):
    ticks.append(title)
    for j, row in enumerate(reproduction.rows[first:last]):
        if row.paper is None or row.reference is None or row.verdict not in colours:
            continue
        if row.paper == 0.0 or row.reference == 0.0:
            continue  # a ratio to zero: listed in the report, not drawn
        ratio = abs(row.paper / row.reference)
        y = k + 0.8 * (j / max(last - first - 1, 1) - 0.5)
        same_sign = np.sign(row.paper) == np.sign(row.reference)
        ax.scatter(
            ratio,
            y,
            s=28,
            color=colours[row.verdict] if same_sign else "none",
            edgecolors=colours[row.verdict],
        )
ax.axvline(1.0, color="grey", lw=0.8)
for k in range(len(ticks) - 1):
    ax.axhline(k + 0.5, color="grey", lw=0.4, alpha=0.5)
ax.set_xscale("log")
ax.set_yticks(range(len(ticks)), ticks, fontsize=8)
ax.invert_yaxis()
ax.set_xlabel("|printed / reference|")
for verdict, colour in colours.items():
    ax.scatter([], [], color=colour, label=verdict)
ax.legend(loc="lower right", fontsize=8)
ax.set_title("Printed numbers against their reference", fontsize=11)
plt.show()
