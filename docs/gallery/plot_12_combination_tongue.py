"""
The sum combination tongue, located about the forced response
=============================================================

Sway at ν ≈ ωn + ωs couples the nutation and the north-seeking motion: a combination
tongue.  It lies only ωs (1.9·10⁻⁴ rad/s) above the direct resonance at ν = ωn, where the
forced response itself is large, and the response speeds the nutation up: the tongue is
a resonance between the modes of the motion linearised about that forced periodic
response, not about the rest point.  First-order averaging about the rest point
(:mod:`gyrocompass.analysis.stability.vibration`) has the coupling right but not that
shift.  :func:`gyrocompass.analysis.stability.combination_tongue` predicts the tongue by
averaging about the forced response (harmonic balance for the response, the Hill matrix
of the linearisation about it) and locates it by the Floquet exponent of the periodic
motion continued from the rest point.

The first figure draws the largest Floquet exponent over ν at 10⁻³ m/s² of sway on the
paper's example, in two windows: about first-order averaging's tongue (left: the growth
that averaging predicts there; the exact exponent is zero, the motion stable) and about
the tongue located 5.7·10⁻⁵ rad/s, several hundred first-order widths, higher (right:
the exponents, and the tongue averaging about the response predicts, its edges shaded).
The growth rate at the centre is about the same in the three (4.1 to 4.6·10⁻⁸ 1/s).

Next to the direct resonance several periodic motions coexist.
:func:`~gyrocompass.analysis.stability.periodic_motions` finds them by shooting from the
rest point and continuing in amplitude from the quiet base, through the response curve's
fold; the table lists them at the located tongue's centre: the small response inside the
tongue (unstable, slowly), a saddle, and a large stable response beyond the fold.

``gyrocompass stability examples/paper.toml --axis sway --combination sum --amplitude
"1e-3 m/s^2"`` prints the same tongues (:doc:`/stability`).
"""

# %%
# The tongue, three ways
# ----------------------

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass.analysis.stability import (
    Excitation,
    PeriodicSystem,
    combination_tongue,
    periodic_motions,
)
from gyrocompass.analysis.stability.vibration import vibration_analysis
from gyrocompass.io import load_scenario

scenario = load_scenario(EXAMPLES / "paper.toml")
AMPLITUDE = 1e-3  # m/s² of sway
ct = combination_tongue(scenario, "sway", AMPLITUDE)
first, predicted, located = ct.first_order, ct.predicted, ct.floquet
for name, t in (
    ("first order about the rest point", first),
    ("averaging about the forced response", predicted),
    ("Floquet, located", located),
):
    print(
        f"{name:36s} centre {t.centre:.10f} rad/s, width {t.width:.3g} rad/s, "
        f"growth {t.growth_rate:.3g} 1/s"
    )
print(
    f"located − first order: {ct.displacement:+.1f} first-order widths "
    f"({located.centre - first.centre:+.3g} rad/s); about the response − located: "
    f"{ct.prediction_error:+.2f} Floquet widths"
)
print(
    f"about the response: ωn' = {ct.nutation_frequency:.10f} rad/s, "
    f"ωs' = {ct.slow_frequency:.6e} rad/s"
)

# %%
# The exponents in the two windows
# --------------------------------
# The largest Floquet exponent of the periodic motion continued from the rest point,
# across each tongue; first-order averaging's growth rate across its own.
resonance = vibration_analysis(scenario, "sway").resonance("combination (ω[nutation] + ω[slow])")
system = PeriodicSystem.of(scenario, Excitation("sway", AMPLITUDE, located.centre))
flow = system.flow()


def exponent(nu: float) -> float:
    """The largest Floquet exponent at ν, 1/s (NaN where no periodic motion is found)."""
    return system.with_excitation(Excitation("sway", AMPLITUDE, nu)).floquet(flow).largest_exponent


fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), layout="constrained", sharey=True)
for ax, tongue, title in (
    (axes[0], first, "about first-order averaging's tongue"),
    (axes[1], located, "about the located tongue"),
):
    nu = np.linspace(tongue.centre - 1.5 * tongue.width, tongue.centre + 1.5 * tongue.width, 17)
    ax.plot(
        (nu - tongue.centre) * 1e9, [exponent(f) for f in nu], "o-", ms=3, label="Floquet exponent"
    )
    ax.set_title(f"{title}\nν − {tongue.centre:.9f} rad/s", fontsize=9)
    ax.set_xlabel("ν − centre, 10⁻⁹ rad/s")
    ax.grid(alpha=0.3)
fine = np.linspace(first.centre - 1.5 * first.width, first.centre + 1.5 * first.width, 201)
axes[0].plot(
    (fine - first.centre) * 1e9,
    [resonance.growth_rate(f, AMPLITUDE) for f in fine],
    color="tab:orange",
    label="first-order averaging\nabout the rest point",
)
axes[1].axvspan(
    (predicted.lower - located.centre) * 1e9,
    (predicted.upper - located.centre) * 1e9,
    color="tab:green",
    alpha=0.15,
    label="averaging about\nthe response: its tongue",
)
axes[1].plot(
    (predicted.centre - located.centre) * 1e9,
    predicted.growth_rate,
    "*",
    color="tab:green",
    ms=10,
    label="its growth at the centre",
)
axes[0].set_ylabel("largest exponent, 1/s")
for ax in axes:
    ax.legend(fontsize=7, loc="upper right")
plt.show()

# %%
# The periodic motions at the located centre
# ------------------------------------------
found = periodic_motions(scenario, Excitation("sway", AMPLITUDE, located.centre))
print(
    f"{found.verdict}; the continuation turns at "
    f"{', '.join(f'{x:.3f}' for x in found.continuation.turning_points)} times the amplitude"
)
table = pd.DataFrame(
    [
        {
            "α amplitude, rad": m.alpha_amplitude,
            "β amplitude, rad": m.beta_amplitude,
            "largest exponent, 1/s": m.floquet.largest_exponent,
            "real multiplier": bool(np.any(np.abs(m.floquet.multipliers.imag) < 1e-12)),
            "verdict": m.verdict,
        }
        for m in found.motions
    ]
)
print(table.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
