"""A seaway run as a figure: the deck's roll and pitch, the heading error with its
10-minute running mean, and what the run measured (nothing is computed here)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from gyrocompass._files import atomic_write_bytes
from gyrocompass.analysis.marine.seaway import WINDOW, SeawayRun
from gyrocompass.plots.certification import png_bytes

#: The deck panel shows the run's last this many seconds (a whole run of waves is a band).
DECK_EXCERPT = 300.0


def seaway_figure(run: SeawayRun, title: str = "", sine_error: float | None = None) -> Figure:
    """Three panels: roll and pitch (deg) over the run's last :data:`DECK_EXCERPT` s;
    then on one time axis (minutes) the heading error (deg, + west) with its running
    mean over :data:`WINDOW` s and its mean, and the running mean alone on its own
    scale with the worst window marked, beside the sine-wave rolling error of the same
    variance (``sine_error``, rad) when given; the run-in shaded."""
    fig = Figure(figsize=(8.0, 8.0))
    FigureCanvasAgg(fig)
    deck, error, mean = fig.subplots(3, 1)
    mean.sharex(error)
    minutes = run.t / 60.0
    last = run.t >= run.t[-1] - DECK_EXCERPT
    deck.plot(
        run.t[last], np.degrees(run.roll[last]), lw=0.9, color="C0", label="roll (starboard down)"
    )
    deck.plot(run.t[last], np.degrees(run.pitch[last]), lw=0.9, color="C1", label="pitch (bow up)")
    deck.set_ylabel("deck angle (deg)")
    deck.set_xlabel("time (s)", fontsize=8)
    deck.legend(fontsize=8, loc="upper right", ncols=2)
    roll_rms, pitch_rms = (
        math.degrees(float(np.sqrt(np.mean(x**2)))) for x in (run.roll, run.pitch)
    )
    deck.set_title(
        (title + "\n" if title else "")
        + f"deck motion, the last {DECK_EXCERPT / 60.0:g} min (rms over the run: roll "
        f"{roll_rms:.2f} deg, pitch {pitch_rms:.2f} deg)",
        fontsize=10,
    )
    error.plot(minutes, np.degrees(run.heading_error), lw=0.5, color="0.55", label="heading error")
    error.plot(
        minutes,
        np.degrees(run.running_mean),
        lw=1.6,
        color="C3",
        label=f"{WINDOW / 60:g}-min running mean",
    )
    error.axhline(math.degrees(run.mean), color="k", ls="--", lw=1.0, label="mean of the run")
    error.set_ylabel("heading error (deg, + west)")
    error.legend(fontsize=8, loc="lower right", ncols=3)
    error.set_title(
        f"mean {math.degrees(run.mean):+.3f} deg, standard deviation "
        f"{math.degrees(run.std):.3f} deg, worst {WINDOW / 60:g}-min mean "
        f"{math.degrees(run.worst_window_mean):+.3f} deg ({run.trajectory.model} model)",
        fontsize=9,
    )
    mean.plot(minutes, np.degrees(run.running_mean), lw=1.4, color="C3")
    mean.axhline(math.degrees(run.mean), color="k", ls="--", lw=1.0, label="mean of the run")
    finite = np.isfinite(run.running_mean) & (run.t >= run.run_in + WINDOW - 1e-9)
    if np.any(finite):
        i = int(np.flatnonzero(finite)[np.argmax(np.abs(run.running_mean[finite]))])
        mean.plot(
            minutes[i], math.degrees(run.running_mean[i]), "o", color="C3", label="worst window"
        )
    if sine_error is not None and math.isfinite(sine_error):
        mean.axhline(
            math.degrees(sine_error),
            color="C2",
            ls=":",
            lw=1.4,
            label="sine-wave rolling error, same variance",
        )
    mean.set_ylabel(f"{WINDOW / 60:g}-min mean (deg)")
    mean.set_xlabel("time (min)")
    mean.legend(fontsize=8, loc="lower right")
    deck.grid(alpha=0.3)
    for ax in (error, mean):
        ax.grid(alpha=0.3)
        if run.run_in > 0.0:
            ax.axvspan(0.0, run.run_in / 60.0, color="0.9", zorder=0)
    if run.run_in > 0.0:
        mean.annotate(
            "run-in (not in the statistics)",
            (run.run_in / 120.0, 0.9),
            xycoords=("data", "axes fraction"),
            ha="center",
            fontsize=8,
            color="0.4",
        )
    fig.tight_layout()
    return fig


def plot_seaway(
    run: SeawayRun, path: str | Path, title: str = "", sine_error: float | None = None
) -> Path:
    """Write :func:`seaway_figure` as a PNG, atomically."""
    return atomic_write_bytes(path, png_bytes(seaway_figure(run, title, sine_error)))
