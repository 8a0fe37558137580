"""The nutation-averaged model against the exact solution: cost and accuracy.

Run from the repository root::

    python benchmarks/averaged_model.py                  # exact run over 1 h
    python benchmarks/averaged_model.py --exact-hours 6  # every manoeuvre exactly
    python benchmarks/averaged_model.py --exact-hours 24 # the whole day exactly (long)
    python benchmarks/averaged_model.py --quick          # 10 min exact, no manoeuvre table
    python benchmarks/averaged_model.py --no-manoeuvres  # tables 1 and 2 only

The problem is the paper's example (steel cylinder r = 3 cm, h = 2 cm, 0.46 kg,
20000 rpm, l = 0.1 mm, φ = 60°, a = (1, 1, 0) m/s², the paper's Earth, no Coriolis
term, α0 = β0 = 0 at rest) on a 24-hour voyage from 100 km/h on course 30°: three
turns (1, 3 and 2 °/s, one of them 180°) and two speed changes (to 50 km/h and back),
one manoeuvre an hour for five hours, then steady (so that an exact run of six hours
covers every manoeuvre).

Both models run in this process.  The averaged model runs the whole day (output every
0.864 s, 100 001 samples); the exact one runs the first ``--exact-hours`` of the same
voyage, sampled only on averaging windows of one nutation period (32 samples each).
Wall times are the integration alone (compilation excluded, reported apart); each
averaged timing is the median of repeats.  When the exact run is shorter than the day,
its cost is extrapolated linearly in simulated time (the voyage's legs cost alike: the
nutation sets the exact step) and the table says so; the error is measured only where
the exact run went.

Tables
------
1. Cost: averaged 24 h against exact (measured or extrapolated), and their ratio.
2. Accuracy against duration: max |Δα|, |Δβ| between the averaged model and the exact
   solution's nutation mean up to each duration.
3. Accuracy against manoeuvre (not with --quick): turns, a speed change, harmonic heave,
   surge and sway at ship periods, a start with the nutation excited; 10 minutes each.
4. The validity rule's ratio (not with --quick): 1 m/s^2 surge and heave from ship
   periods down to 30 ms, 5 s each; the error against the ratio of the excitation's
   frequency to the nutation's.
"""

from __future__ import annotations

import argparse
import math
import platform
import statistics
import time
from dataclasses import replace

import numpy as np

from gyrocompass import Harmonic, InitialState, Leg, Scenario, choose_model, simulate
from gyrocompass.analysis.marine.averaged_accuracy import compare_averaged
from gyrocompass.paper.example import KMH, paper_scenario

DAY = 86400.0
TARGET_S, TARGET_RAD = 1.0, 1e-8


def voyage() -> Scenario:
    """The paper's example on the benchmark's 24-hour voyage."""
    deg = math.radians
    hour = 3600.0
    legs = (
        Leg.steady(hour),
        Leg.turn(deg(120.0), deg(1.0)),
        Leg.steady(hour),
        Leg.speed_change(50.0 * KMH, 0.1),
        Leg.steady(hour),
        Leg.turn(deg(300.0), deg(3.0)),
        Leg.steady(hour),
        Leg.speed_change(100.0 * KMH, 0.05),
        Leg.steady(hour),
        Leg.turn(deg(30.0), deg(2.0)),
    )
    s = paper_scenario()
    return replace(s, base=replace(s.base, legs=legs), name="paper-voyage")


def manoeuvres() -> list[tuple[str, Scenario]]:
    """One change at a time on the paper's example, 30 s after the start."""
    s = paper_scenario()
    deg = math.radians

    def with_base(**kw: object) -> Scenario:
        return replace(s, base=replace(s.base, **kw))  # type: ignore[arg-type]

    def legs(*legs: Leg) -> Scenario:
        return with_base(legs=(Leg.steady(30.0), *legs))

    def swell(*h: Harmonic) -> Scenario:
        return with_base(harmonics=h)

    return [
        ("steady (the paper's example)", s),
        ("turn 180 deg at 3 deg/s", legs(Leg.turn(deg(210.0), deg(3.0)))),
        ("turn 90 deg at 20 deg/s (HSC)", legs(Leg.turn(deg(120.0), deg(20.0)))),
        ("speed 100 -> 20 km/h at 0.5 m/s^2", legs(Leg.speed_change(20.0 * KMH, 0.5))),
        ("heave 1 m/s^2, period 6 s", swell(Harmonic("heave", 1.0, 6.0))),
        ("heave 1 m/s^2, period 15 s", swell(Harmonic("heave", 1.0, 15.0))),
        (
            "surge 1 m/s^2 8 s + sway 1 m/s^2 10 s",
            swell(Harmonic("surge", 1.0, 8.0), Harmonic("sway", 1.0, 10.0, 0.4)),
        ),
        ("nutation excited (alpha_rate 0.01 rad/s)", replace(s, initial=InitialState(0, 0, 0.01))),
    ]


def _median_time(scenario: Scenario, duration: float, repeats: int) -> tuple[float, float, int]:
    """Median and spread of the averaged model's wall time, and its steps."""
    times, steps = [], 0
    for _ in range(repeats):
        tr = simulate(scenario, duration=duration, model="averaged")
        assert tr.completed, tr.message
        times.append(tr.wall_time)
        steps = tr.steps
    return statistics.median(times), max(times) - min(times), steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--exact-hours", type=float, default=1.0)
    parser.add_argument("--quick", action="store_true", help="10 min exact, no table 3")
    parser.add_argument("--no-manoeuvres", action="store_true", help="leave out table 3")
    args = parser.parse_args()
    exact_span = 600.0 if args.quick else args.exact_hours * 3600.0
    s = voyage()
    print(
        f"# Averaged model benchmark ({platform.python_implementation()} "
        f"{platform.python_version()}, {platform.machine()})\n"
    )

    start = time.perf_counter()
    first = simulate(s, duration=DAY, model="averaged")
    compile_s = time.perf_counter() - start - first.wall_time
    avg, spread, steps = _median_time(s, DAY, 5)
    windows = max(2, int(exact_span / 150.0))
    cmp = compare_averaged(s, exact_span, windows=windows)
    per_s = cmp.exact.wall_time / exact_span
    exact_day = per_s * DAY
    measured = exact_span >= DAY
    print("## 1. Cost of 24 h of the voyage\n")
    print("| model | wall time, s | steps | notes |")
    print("|---|---|---|---|")
    print(
        f"| averaged | {avg:.3f} (spread {spread:.3f}) | {steps} | compile {compile_s:.2f} s, "
        f"{len(first.t)} samples |"
    )
    note = (
        "measured"
        if measured
        else (f"extrapolated from {exact_span / 3600:g} h ({cmp.exact.wall_time:.1f} s)")
    )
    print(f"| exact | {exact_day:.1f} | {cmp.exact.steps * DAY / exact_span:.3g} | {note} |")
    print(
        f"\nratio exact/averaged: {exact_day / avg:.3g}"
        f"  (target: averaged <= {TARGET_S:g} s: {'met' if avg <= TARGET_S else 'NOT met'})\n"
    )

    print(
        f"## 2. Accuracy against duration (exact run {exact_span / 3600:g} h, "
        f"{len(cmp.t)} windows of one nutation period, {cmp.samples_per_period} samples)\n"
    )
    print("| up to | max abs d_alpha, rad | max abs d_beta, rad |")
    print("|---|---|---|")
    da = np.abs(cmp.averaged_alpha - cmp.exact_alpha)
    db = np.abs(cmp.averaged_beta - cmp.exact_beta)
    for limit in (60.0, 600.0, 3600.0, 6 * 3600.0, DAY):
        k = cmp.t <= limit + cmp.nutation_period
        if limit <= exact_span + cmp.nutation_period and k.any():
            label = f"{limit / 60:g} min" if limit < 3600.0 else f"{limit / 3600:g} h"
            print(f"| {label} | {da[k].max():.2e} | {db[k].max():.2e} |")
    worst = max(da.max(), db.max())
    print(
        f"\nover the exact run: {worst:.2e} rad (target {TARGET_RAD:g} rad: "
        f"{'met' if worst <= TARGET_RAD else 'NOT met'}"
        f"{'' if measured else ' where measured; the day was not run exactly'})\n"
    )

    if args.quick or args.no_manoeuvres:
        return
    print("## 3. Accuracy against manoeuvre (10 min each)\n")
    print("| manoeuvre | max abs d_alpha, rad | max abs d_beta, rad | exact, s | averaged, s |")
    print("|---|---|---|---|---|")
    for name, sc in manoeuvres():
        c = compare_averaged(sc, 600.0, windows=20)
        print(
            f"| {name} | {c.max_abs_dalpha:.2e} | {c.max_abs_dbeta:.2e} | "
            f"{c.exact.wall_time:.2f} | {c.averaged.wall_time:.4f} |"
        )

    print("\n## 4. Error against the rule's ratio (1 m/s^2 surge and heave, 5 s each)\n")
    print("| period, s | ratio | max abs d_alpha, rad | max abs d_beta, rad | auto picks |")
    print("|---|---|---|---|---|")
    base = paper_scenario()
    for period in (6.0, 1.0, 0.3, 0.1, 0.03):
        shake = (Harmonic("surge", 1.0, period), Harmonic("heave", 1.0, 1.1 * period))
        sc = replace(base, base=replace(base.base, harmonics=shake))
        choice = choose_model(replace(sc, simulation=replace(sc.simulation, duration=DAY)))
        c = compare_averaged(sc, 5.0, windows=10)
        print(
            f"| {period:g} | {choice.rate_ratio:.2g} | {c.max_abs_dalpha:.2e} | "
            f"{c.max_abs_dbeta:.2e} | {choice.model} |"
        )


if __name__ == "__main__":
    main()
