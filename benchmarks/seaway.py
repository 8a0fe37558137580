"""A seaway run, exact against nutation-averaged: accuracy and time side by side.

Run from the repository root::

    python benchmarks/seaway.py                    # 6 h, both models (the exact one is long)
    python benchmarks/seaway.py --exact-hours 0.5  # the exact model over the first 30 min
    python benchmarks/seaway.py --averaged-only

The problem is ``examples/seaway.toml``: the certification example's instrument (Schuler
tuned at 45 deg, damped in tilt, with a nutation damper) 2 m above the roll centre of a
ship at 12 kn on course 45 deg in a JONSWAP sea (Hs 3 m, Tp 9 s, bow seas from
starboard, spreading s = 2, 50 components: 150 deck oscillations), started at the quiet
sea's settle point.  Both runs sample the heading error every 0.5 s; the table gives
each model's setup (compilation or cache), integration time, the heading error's mean,
standard deviation and worst 10-minute mean, and the largest difference between the
two runs' heading errors at the same samples (the exact one's nutation included).  With
``--exact-hours`` shorter than ``--hours`` the exact model runs only that first part:
its cost is extrapolated linearly to the whole run (the nutation sets its step, so
every hour costs alike) and the table says so; the accuracy is compared where it ran.
"""

from __future__ import annotations

import argparse
import math
import platform
import time

import numpy as np

from gyrocompass.analysis.marine.seaway import seaway_run
from gyrocompass.io import load_scenario


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hours", type=float, default=6.0)
    parser.add_argument("--scenario", default="examples/seaway.toml")
    parser.add_argument("--exact-hours", type=float, help="default: --hours")
    parser.add_argument("--averaged-only", action="store_true")
    args = parser.parse_args()
    scenario = load_scenario(args.scenario)
    duration = args.hours * 3600.0
    print(f"{platform.processor() or platform.machine()}, python {platform.python_version()}")
    print(
        f"{args.scenario}: {len(scenario.base.oscillations)} deck oscillations, "
        f"{len(scenario.base.harmonics)} harmonics, {args.hours:g} h"
    )
    models = ["averaged"] if args.averaged_only else ["averaged", "exact"]
    runs = {}
    print(
        f"{'model':<9} {'setup s':>8} {'run s':>9} {'total s':>9} {'mean deg':>10} "
        f"{'std deg':>9} {'worst 10 min deg':>17}"
    )
    exact_hours = args.hours if args.exact_hours is None else min(args.exact_hours, args.hours)
    spans = {"averaged": duration, "exact": exact_hours * 3600.0}
    for model in models:
        start = time.perf_counter()
        run = seaway_run(scenario, duration=spans[model], model=model)
        total = time.perf_counter() - start
        runs[model] = run
        tr = run.trajectory
        scale = duration / spans[model]
        note = f"  (ran {spans[model] / 3600:g} h; times x{scale:g})" if scale != 1.0 else ""
        print(
            f"{model:<9} {tr.setup_time:8.2f} {tr.wall_time * scale:9.2f} "
            f"{tr.setup_time + (total - tr.setup_time) * scale:9.2f} "
            f"{math.degrees(run.mean):10.5f} {math.degrees(run.std):9.5f} "
            f"{math.degrees(run.worst_window_mean):17.5f}{note}",
            flush=True,
        )
    if len(runs) == 2:
        a, e = runs["averaged"], runs["exact"]
        n = len(e.t)
        d = np.abs(a.heading_error[:n] - e.heading_error)
        ea, ee = a.heading_error[:n], e.heading_error
        speedup = e.trajectory.wall_time / spans["exact"] / (a.trajectory.wall_time / duration)
        print(
            f"over the first {spans['exact'] / 3600:g} h: max |heading error averaged - exact| "
            f"= {math.degrees(float(np.max(d))):.3g} deg ({float(np.max(d)):.3g} rad); means "
            f"{math.degrees(float(np.mean(ea))):.5f} against {math.degrees(float(np.mean(ee))):.5f}"
            f" deg, standard deviations {math.degrees(float(np.std(ea))):.5f} against "
            f"{math.degrees(float(np.std(ee))):.5f} deg; speed-up {speedup:.0f}x (integration "
            "per simulated hour)"
        )


if __name__ == "__main__":
    main()
