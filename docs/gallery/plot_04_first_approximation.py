"""
The first approximation against the exact solution
==================================================

The paper solves its equations by successive approximations: the first approximation
(15) is the linear nutation about the initial position, and its closed form (19)–(21)
neglects the stiffness terms.  They are compared here with the exact solution of the
paper's example over 50 ms (29 nutation periods).

As printed, (15) is homogeneous: it leaves out the zeroth-order torque at the initial
state, which makes the spin axis precess at 3.9·10⁻⁵ rad/s.  The corrected first
approximation (``corrected=True``) expands about that precession.  In the figure the
top row shows α and β, the bottom row each approximation's error on a logarithmic
axis: the paper's (15) and its closed form (dashed; it lies on (15) at this scale) drift
off linearly with time, the corrected approximation stays nine orders of magnitude
closer.
"""

# %%
# The exact solution and three approximations
# -------------------------------------------

import matplotlib.pyplot as plt
import numpy as np
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass import simulate
from gyrocompass.analysis.approximation import closed_form, first_approximation
from gyrocompass.io import load_scenario
from gyrocompass.plots import angle_scale

scenario = load_scenario(EXAMPLES / "paper.toml")
exact = simulate(scenario, duration=0.05, output_step=2e-5)
paper = first_approximation(scenario)
corrected = first_approximation(scenario, corrected=True)
approximations = {
    "(15) as printed": paper.evaluate(exact.t),
    "closed form (19)-(21)": closed_form(scenario).evaluate(exact.t),
    "(15) about the precession": corrected.evaluate(exact.t),
}
print(f"ω0 of (15): {paper.nutation_frequency:.4f} rad/s")
print(f"drift of the corrected approximation's centre: {corrected.first_order_drift}")

# %%
# α, β and the errors
# -------------------
scale = angle_scale(exact.alpha, exact.beta)
ms = 1e3 * exact.t
fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True, layout="constrained")
for col, name in enumerate(("alpha", "beta")):
    symbol = "α" if name == "alpha" else "β"
    reference = getattr(exact, name)
    top, bottom = axes[0, col], axes[1, col]
    top.plot(ms, reference / scale.per_unit, color="black", lw=2.0, label="exact")
    for (label, motion), style in zip(approximations.items(), ("-", "--", "-"), strict=True):
        value = getattr(motion, name)
        top.plot(ms, value / scale.per_unit, style, lw=0.9, label=label)
        # The errors start at zero (same initial state): floor them for the log axis.
        error = np.abs(value - reference) / scale.per_unit
        bottom.semilogy(ms, np.maximum(error, 1e-13), style, lw=0.8, label=label)
    top.set_ylabel(f"{symbol}, {scale.unit}")
    bottom.set_ylabel(f"|{symbol} − exact|, {scale.unit}")
    bottom.set_ylim(1e-13, None)
    bottom.set_xlabel("time, ms")
    top.grid(alpha=0.3)
    bottom.grid(alpha=0.3, which="both")
axes[0, 0].legend(fontsize=8)
fig.suptitle("Paper's example, α̇0 = 0.01 rad/s: first approximation against the exact solution")
plt.show()

# %%
# The error at the end of the window
# ----------------------------------
for label, motion in approximations.items():
    error = np.hypot(motion.alpha[-1] - exact.alpha[-1], motion.beta[-1] - exact.beta[-1])
    print(f"{label:28s} {error / scale.per_unit:9.2e} {scale.unit} after 50 ms")
