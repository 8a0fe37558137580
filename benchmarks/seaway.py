"""A seaway run, exact against nutation-averaged: accuracy and time side by side.

Run from the repository root::

    python benchmarks/seaway.py               # 6 h, both models (the exact one is long)
    python benchmarks/seaway.py --hours 1     # 1 h
    python benchmarks/seaway.py --averaged-only

The problem is ``examples/seaway.toml``: the certification example's instrument (Schuler
tuned at 45 deg, damped in tilt, with a nutation damper) 2 m above the roll centre of a
ship at 12 kn on course 45 deg in a JONSWAP sea (Hs 3 m, Tp 9 s, bow seas from
starboard, spreading s = 2, 50 components: 150 deck oscillations), started at the quiet
sea's settle point.  Both runs sample the heading error every 0.5 s; the table gives
each model's setup (compilation or cache), integration time, the heading error's mean,
standard deviation and worst 10-minute mean, and the largest difference between the
two runs' heading errors at the same samples (the exact one's nutation included).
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
    for model in models:
        start = time.perf_counter()
        run = seaway_run(scenario, duration=duration, model=model)
        total = time.perf_counter() - start
        runs[model] = run
        tr = run.trajectory
        print(
            f"{model:<9} {tr.setup_time:8.2f} {tr.wall_time:9.2f} {total:9.2f} "
            f"{math.degrees(run.mean):10.5f} {math.degrees(run.std):9.5f} "
            f"{math.degrees(run.worst_window_mean):17.5f}",
            flush=True,
        )
    if len(runs) == 2:
        a, e = runs["averaged"], runs["exact"]
        n = min(len(a.t), len(e.t))
        d = np.abs(a.heading_error[:n] - e.heading_error[:n])
        print(
            f"max |heading error averaged - exact| = {math.degrees(float(np.max(d))):.3g} deg "
            f"({float(np.max(d)):.3g} rad); difference of the means "
            f"{math.degrees(a.mean - e.mean):.3g} deg, of the worst 10-minute means "
            f"{math.degrees(a.worst_window_mean - e.worst_window_mean):.3g} deg; "
            f"speed-up {e.trajectory.wall_time / a.trajectory.wall_time:.0f}x (integration)"
        )


if __name__ == "__main__":
    main()
