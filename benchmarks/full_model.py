"""Cost of the full nonlinear model: heyoka's Taylor method against SciPy's DOP853.

Run from the repository root::

    python benchmarks/full_model.py            # about one minute
    python benchmarks/full_model.py --quick    # about fifteen seconds

The problem is the paper's example with the nutation excited: the steel cylinder
(r = 3 cm, h = 2 cm, 0.46 kg, 20000 rpm) with l = 0.1 mm, at φ = 60°, K = 30°,
v = 100 km/h, a = (1, 1, 0) m/s², the paper's Earth, no Coriolis term, and an
initial azimuth rate of 0.01 rad/s.  Its nutation period 2πJe/H is 1.72 ms.

Accuracy is the final-state error against a tight reference (heyoka at 1e-16,
cross-checked by DOP853 at its tightest tolerance), normwise relative:
``max|y - y_ref| / max|y_ref|`` over (α, β, α̇, β̇).  Each timing is repeated, the
runs of all configurations interleaved so that a busy machine slows them alike;
the median is reported with the spread (min–max) of the repeats.  Wall time is the
integration alone (``Trajectory.wall_time``: compilation and set-up excluded).

With ``--instructions``, the instructions executed inside heyoka's propagations of
section 0 (valgrind's callgrind: a count that the machine's load does not change).

Tables
------
0. The paper's example at its default tolerance over 100 s: the solver before (a
   Python step callback at every step) and after (blocks of steps), heyoka on the same
   equations with no Python, heyoka on the minimal equations of the nutation, and
   DOP853; time per period and per step, steps per period, error against a 1e-15 run.
1. heyoka and DOP853 at several tolerances: error, time per simulated second and
   per nutation period, steps (DOP853: function evaluations).
2. The speed ratio at matched accuracy (DOP853's time interpolated, log-log, at
   heyoka's error).
3. The generated form of the equations, previous and current, compiled the same way.
4. heyoka's compile options, and what the output grid costs.
5. One simulated hour (full run only), and the 7-state voyage system.
"""

from __future__ import annotations

import argparse
import importlib.util
import math
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import heyoka as hy
import numpy as np
import scipy

from gyrocompass.equations import PARAMETERS, System
from gyrocompass.equations import _generated as gen
from gyrocompass.equations import rhs as system_rhs
from gyrocompass.model import Harmonic, InitialState, Leg, Scenario
from gyrocompass.paper import example
from gyrocompass.solvers import Trajectory, simulate
from gyrocompass.solvers.taylor import block_steps, propagate_until


def paper_scenario() -> Scenario:
    """The paper's example with the nutation excited (initial azimuth rate 0.01 rad/s)."""
    return example.paper_scenario(InitialState(alpha_rate=0.01))


def voyage_scenario(sc: Scenario) -> Scenario:
    """The same instrument on a voyage (7 states): a turn, a speed change, heave."""
    base = replace(
        sc.base,
        legs=(
            Leg.steady(0.2),
            Leg.turn(course=sc.base.course + 0.02, turn_rate=0.05),
            Leg.speed_change(speed=sc.base.speed + 1.0, acceleration=2.0),
        ),
        harmonics=(Harmonic("heave", 0.5, 0.1),),
        follow_latitude=True,
        coriolis=True,
    )
    return replace(sc, base=base)


def period(sc: Scenario) -> float:
    inst = sc.instrument
    return 2.0 * math.pi * inst.equatorial_inertia / inst.angular_momentum


# --------------------------------------------------------------------------------------
# Measurement.


@dataclass(frozen=True)
class Timing:
    """Repeated wall times of one configuration, s."""

    runs: tuple[float, ...]

    @property
    def median(self) -> float:
        return statistics.median(self.runs)

    @property
    def best(self) -> float:
        return min(self.runs)

    def spread(self) -> str:
        """Fastest and slowest run relative to the median."""
        lo, hi = min(self.runs), max(self.runs)
        return f"{lo / self.median * 100 - 100:+.0f}/{hi / self.median * 100 - 100:+.0f}%"


@dataclass(frozen=True)
class Point:
    """One solver at one tolerance."""

    solver: str
    tolerance: float
    error: float
    steps: int
    timing: Timing


def final_state(tr: Trajectory) -> np.ndarray:
    if not tr.completed:
        raise RuntimeError(f"{tr.solver} at {tr.tolerance:g}: {tr.message}")
    return np.array(tr.final_state)


def relative_error(y: np.ndarray, ref: np.ndarray) -> float:
    return float(np.max(np.abs(y - ref)) / np.max(np.abs(ref)))


def interleaved(jobs: dict[Any, Callable[[], float]], repeats: int) -> dict[Any, Timing]:
    """Run each job ``repeats`` times, round robin; each job returns its wall time."""
    runs: dict[Any, list[float]] = {key: [] for key in jobs}
    for _ in range(repeats):
        for key, job in jobs.items():
            runs[key].append(job())
    return {key: Timing(tuple(r)) for key, r in runs.items()}


def sweep(
    sc: Scenario,
    duration: float,
    ref: np.ndarray,
    tolerances: Mapping[str, Sequence[float]],
    repeats: dict[str, int],
) -> list[Point]:
    """Error, steps and repeated timings of each solver at each tolerance."""
    results: dict[tuple[str, float], tuple[float, int]] = {}
    jobs: dict[tuple[str, float], Callable[[], float]] = {}
    for solver, tols in tolerances.items():
        for tol in tols:
            # Final state only: the integration's cost, not the output's.
            def run(solver: str = solver, tol: float = tol) -> float:
                tr = simulate(
                    sc, duration=duration, output_step=duration, solver=solver, tolerance=tol
                )
                results[solver, tol] = (relative_error(final_state(tr), ref), tr.steps)
                return tr.wall_time

            run()  # compile (heyoka) and warm up, outside the timing
            jobs[solver, tol] = run
    timings: dict[tuple[str, float], Timing] = {}
    for solver in tolerances:
        keys = {k: v for k, v in jobs.items() if k[0] == solver}
        timings.update(interleaved(keys, repeats[solver]))
    return [Point(k[0], k[1], *results[k], timings[k]) for k in jobs]


def matched_ratio(points: list[Point], error: float) -> float | None:
    """DOP853's median time at ``error`` (log-log interpolation between its points)
    over heyoka's, at the same error; None outside DOP853's measured range."""

    def curve(solver: str) -> tuple[np.ndarray, np.ndarray]:
        pts = sorted((p for p in points if p.solver == solver), key=lambda p: p.error)
        return (
            np.log([p.error for p in pts]),
            np.log([p.timing.median for p in pts]),
        )

    out = []
    for solver in ("dop853", "taylor"):
        x, y = curve(solver)
        if not x[0] <= math.log(error) <= x[-1]:
            return None
        out.append(math.exp(float(np.interp(math.log(error), x, y))))
    return out[0] / out[1]


# --------------------------------------------------------------------------------------
# The generated form, compiled directly (same system, same integrator options).


def _previous_module() -> Any:
    path = Path(__file__).with_name("previous_form.py")
    spec = importlib.util.spec_from_file_location("previous_form", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def load_previous_form() -> Callable[..., Any]:
    acc: Callable[..., Any] = _previous_module().accelerations
    return acc


def voyage_integrator(sc: Scenario, rhs: Callable[..., Any], tol: float, n: int) -> Any:
    """The 7-state voyage system of ``sc`` with the right-hand side ``rhs`` (the
    signature of :func:`gyrocompass.equations.system.rhs`) reading ``n`` parameters."""
    system = System.of(sc)
    y = hy.make_vars(*system.states)
    p = [hy.par[i] for i in range(n)]
    sys_ = list(zip(y, rhs(hy, hy.time, y, p, system.layout), strict=True))
    return hy.taylor_adaptive(sys_, [0.0] * len(y), pars=[0.0] * n, tol=tol)


def steady_integrator(acc: Callable[..., Any], tol: float, **options: Any) -> Any:
    """The 4-state steady system of :func:`gyrocompass.equations.system.rhs_steady`
    built from the accelerations function ``acc``."""
    y = hy.make_vars("alpha", "beta", "alpha_rate", "beta_rate")
    p = [hy.par[i] for i in range(10)]
    a = acc(hy, *y, *p[4:7], 0.0, 0.0, 0.0, *p[7:10], *p[:4])
    sys_ = list(zip(y, [y[2], y[3], a[0], a[1]], strict=True))
    return hy.taylor_adaptive(sys_, [0.0] * 4, pars=[0.0] * 10, tol=tol, **options)


def series_products(ta: Any) -> int:
    """Products, quotients and sin/cos of Taylor series in heyoka's decomposition (the
    operations whose cost grows with the square of the order)."""
    count = 0
    for expr, _ in ta.decomposition:
        text = str(expr)
        if text.startswith(("combined_", "sin(", "cos(", "tan(")):
            count += 1
        elif text.count("u_") == 2 and (" * " in text or text.startswith("div(")):
            count += 1
    return count


def time_direct(
    tas: dict[str, Any],
    sc: Scenario,
    duration: float,
    grid: np.ndarray | None,
    repeats: int,
    pars: list[float] | None = None,
) -> tuple[dict[str, Timing], dict[str, np.ndarray], dict[str, int]]:
    system = System.of(sc)
    y0 = system.initial_state(sc)
    if pars is None:
        pars = system.parameters(sc)
    finals: dict[str, np.ndarray] = {}
    steps: dict[str, int] = {}

    def job(key: str) -> Callable[[], float]:
        ta = tas[key]

        def run() -> float:
            ta.time = 0.0
            ta.state[:] = y0
            ta.pars[:] = pars[: len(ta.pars)]
            start = time.perf_counter()
            res = ta.propagate_until(duration) if grid is None else ta.propagate_grid(grid)
            wall = time.perf_counter() - start
            finals[key], steps[key] = np.array(ta.state), int(res[3])
            return wall

        return run

    jobs = {key: job(key) for key in tas}
    for run in jobs.values():
        run()
    return interleaved(jobs, repeats), finals, steps


# --------------------------------------------------------------------------------------
# Report.


def machine() -> str:
    model = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else (math.nan,) * 3
    return (
        f"CPU: {model}; {os.cpu_count()} logical cores; load average "
        f"{load[0]:.2f} {load[1]:.2f} {load[2]:.2f}\n"
        f"Python {platform.python_version()}, heyoka {hy.__version__}, "
        f"SciPy {scipy.__version__}, NumPy {np.__version__}; the integrations run on one "
        "core (heyoka's scalar integrator, SciPy with a Python right-hand side)."
    )


def table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    line = "  ".join(h.rjust(w) for h, w in zip(header, widths, strict=True))
    out = [line, "-" * len(line)]
    out += ["  ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
    return "\n".join(out)


def us(x: float) -> str:
    return f"{x * 1e6:.2f}"


def minimal_integrator(sc: Scenario, tol: float) -> Any:
    """The minimal equations of the nutation: a free gyroscope linearised about its axis,
    Je α̈ = -H β̇, Je β̈ = H α̇ (4 states, no sines, no base motion): the floor of a
    heyoka integration of this motion."""
    inst = sc.instrument
    rate = inst.angular_momentum / inst.equatorial_inertia
    a, b, ad, bd = hy.make_vars("a", "b", "ad", "bd")
    sys_ = [(a, ad), (b, bd), (ad, -rate * bd), (bd, rate * ad)]
    return hy.taylor_adaptive(sys_, [0.0, 0.0, 0.01, 0.0], tol=tol)


def per_step_callback(ta: Any) -> bool:
    """The step callback the solver passed to heyoka so that a signal could stop a run."""
    return True


def default_tolerance(sc: Scenario, duration: float, repeats: int) -> None:
    """Section 0: the paper's example at its default tolerance, before and after the
    step callback left the per-step path, beside the floor and DOP853."""
    tol = sc.simulation.tolerance
    T = period(sc)
    n_periods = duration / T
    ref = final_state(simulate(sc, duration=duration, output_step=duration, tolerance=1e-15))
    system = System.of(sc)
    y0, pars = system.initial_state(sc), system.parameters(sc)
    direct = steady_integrator(gen.accelerations, tol)
    fast = steady_integrator(gen.accelerations, tol, fast_math=True)
    minimal = minimal_integrator(sc, tol)
    finals: dict[str, np.ndarray] = {}
    steps: dict[str, int] = {}

    def before() -> float:  # what simulate() did: the grid [0, T], a callback per step
        direct.time, direct.state[:], direct.pars[:] = 0.0, y0, pars
        start = time.perf_counter()
        res = direct.propagate_grid(np.array([0.0, duration]), callback=per_step_callback)
        wall = time.perf_counter() - start
        finals["before"], steps["before"] = np.asarray(res[-1])[-1], int(res[3])
        return wall

    def after() -> float:
        tr = simulate(sc, duration=duration, output_step=duration)
        finals["after"], steps["after"] = final_state(tr), tr.steps
        return tr.wall_time

    def floor() -> float:
        direct.time, direct.state[:], direct.pars[:] = 0.0, y0, pars
        start = time.perf_counter()
        res = direct.propagate_until(duration)
        wall = time.perf_counter() - start
        finals["heyoka alone"], steps["heyoka alone"] = np.array(direct.state), int(res[3])
        return wall

    def fast_math() -> float:
        fast.time, fast.state[:], fast.pars[:] = 0.0, y0, pars
        start = time.perf_counter()
        res = fast.propagate_until(duration)
        wall = time.perf_counter() - start
        finals["fast_math"], steps["fast_math"] = np.array(fast.state), int(res[3])
        return wall

    def toy() -> float:
        minimal.time, minimal.state[:] = 0.0, [0.0, 0.0, 0.01, 0.0]
        start = time.perf_counter()
        res = minimal.propagate_until(duration)
        steps["minimal"] = int(res[3])
        return time.perf_counter() - start

    jobs = {
        "before": before,
        "after": after,
        "heyoka alone": floor,
        "fast_math": fast_math,
        "minimal": toy,
    }
    for job in jobs.values():
        job()  # compile, warm up
    timing = interleaved(jobs, repeats)
    short = min(duration, 0.2)  # DOP853: 1000 times slower; a shorter run, per period
    sc_short = simulate(sc, duration=short, output_step=short, solver="dop853", tolerance=tol)
    dop = [sc_short.wall_time] + [
        simulate(sc, duration=short, output_step=short, solver="dop853", tolerance=tol).wall_time
        for _ in range(2)
    ]
    labels = {
        "before": "before: a Python callback per step",
        "after": "after: simulate() (blocks of steps)",
        "heyoka alone": "heyoka propagate_until, no Python at all",
        "fast_math": "the same with fast_math (not used: see docs)",
        "minimal": "minimal equations (free gyroscope), heyoka",
    }
    rows = []
    for key, label in labels.items():
        t = timing[key]
        err = f"{relative_error(finals[key], ref):.1e}" if key in finals else "-"
        rows.append(
            [label, us(t.median / n_periods), us(t.best / n_periods),
             f"{t.median / steps[key] * 1e6:.3f}", f"{steps[key] / n_periods:.2f}",
             err, t.spread()]
        )  # fmt: skip
    dt = Timing(tuple(dop))
    dn = short / T
    short_ref = simulate(sc, duration=short, output_step=short, tolerance=1e-15)
    rows.append(
        [f"SciPy DOP853 ({short:g} s, per period)", us(dt.median / dn), us(dt.best / dn),
         f"{dt.median / sc_short.steps * 12e6:.1f}", f"{sc_short.steps / 12 / dn:.1f}",
         f"{relative_error(final_state(sc_short), final_state(short_ref)):.1e}",
         dt.spread()]
    )  # fmt: skip
    print(
        f"0. The paper's example at its default tolerance {tol:g}, {duration:g} s "
        f"({n_periods:.0f} nutation periods), final state only; load "
        f"{os.getloadavg()[0]:.2f} after it"
    )
    header = ["run", "us/period", "best", "us/step", "steps/period", "error", "spread"]
    print(table(header, rows))
    print(
        "   error: final state against heyoka at 1e-15 over the same run (DOP853: over its "
        "own)\n   (max |y - y_ref| / max |y_ref| over α, β, α̇, β̇); us/period, us/step: "
        "median of the\n   repeats, taken in turns; DOP853's steps are evaluations / 12.\n"
    )


COUNTED = ("before", "after", "fast_math", "minimal")


def count_one(variant: str, duration: float) -> None:
    """One integration of ``variant`` (run under valgrind by :func:`instructions`)."""
    sc = paper_scenario()
    tol = sc.simulation.tolerance
    if variant == "minimal":
        ta = minimal_integrator(sc, tol)
        print("steps", int(ta.propagate_until(duration)[3]))
        return
    system = System.of(sc)
    ta = steady_integrator(gen.accelerations, tol, fast_math=variant == "fast_math")
    ta.state[:], ta.pars[:] = system.initial_state(sc), system.parameters(sc)
    if variant == "before":
        res = ta.propagate_grid(np.array([0.0, duration]), callback=per_step_callback)
        print("steps", int(res[3]))
    else:
        print("steps", propagate_until(ta, duration, block_steps(ta)).steps)


def instructions(duration: float) -> None:
    """Instructions executed inside heyoka's propagations (callgrind, so independent of
    the machine's load), per step and per nutation period."""
    n_periods = duration / period(paper_scenario())
    rows = []
    for variant in COUNTED:
        with tempfile.TemporaryDirectory() as tmp:
            done = subprocess.run(
                ["valgrind", "--tool=callgrind", f"--callgrind-out-file={tmp}/out",
                 "--collect-atstart=no", "--toggle-collect=*propagate_*",
                 sys.executable, __file__, "--count", variant, str(duration)],
                capture_output=True, text=True, check=True,
            )  # fmt: skip
        refs = int(re.search(r"I\s+refs:\s+([\d,]+)", done.stderr).group(1).replace(",", ""))  # type: ignore[union-attr]
        n = int(done.stdout.split()[-1])
        rows.append([variant, f"{refs:,}", str(n), f"{refs / n:.0f}", f"{refs / n_periods:.0f}"])
    print(
        f"Instructions inside heyoka's propagations, {duration:g} s, default tolerance "
        "(before: a callback per step; after: blocks of steps, as the solver is now; "
        "fast_math: blocks, compiled with fast_math):"
    )
    print(table(["variant", "instructions", "steps", "per step", "per period"], rows))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="shorter runs, fewer repeats")
    parser.add_argument(
        "--instructions",
        action="store_true",
        help="count the instructions of section 0's integrations under valgrind, and stop",
    )
    parser.add_argument("--only-default", action="store_true", help="section 0 alone")
    parser.add_argument("--count", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.count:
        count_one(args.count[0], float(args.count[1]))
        return
    if args.instructions:
        instructions(0.2)
        return
    quick = args.quick

    sc = paper_scenario()
    T = period(sc)
    duration = 0.2 if quick else 1.0
    n_periods = duration / T
    print("gyrocompass benchmark: the full nonlinear model, paper's example (nutation excited)")
    print(machine())
    print(
        f"Nutation period 2πJe/H = {T * 1e3:.4f} ms; run of {duration:g} s = "
        f"{n_periods:.0f} periods.\n"
    )

    default_tolerance(sc, 20.0 if quick else 100.0, 5 if quick else 9)
    if args.only_default:
        return

    # Reference: heyoka at 1e-16, cross-checked by DOP853 at its tightest tolerance.
    ref_tr = simulate(sc, duration=duration, output_step=duration, tolerance=1e-16)
    ref = final_state(ref_tr)
    check_tr = simulate(
        sc, duration=duration, output_step=duration, tolerance=1e-16, solver="dop853"
    )
    near_tr = simulate(sc, duration=duration, output_step=duration, tolerance=1e-15)
    print(
        "Reference: heyoka at tol 1e-16.  DOP853 at its tightest (rtol 2.2e-14, i.e. 100 "
        f"machine epsilons) differs by {relative_error(final_state(check_tr), ref):.1e}; "
        f"heyoka at 1e-15 by {relative_error(final_state(near_tr), ref):.1e}.\n"
    )

    tolerances = {
        "taylor": [1e-8, 1e-10, 1e-12, 1e-13, 1e-14, 1e-15],
        "dop853": [1e-6, 1e-8, 1e-10, 1e-12, 1e-13] + ([] if quick else [1e-14]),
    }
    repeats = {"taylor": 9 if quick else 15, "dop853": 3}
    points = sweep(sc, duration, ref, tolerances, repeats)
    rows = []
    for p in points:
        med = p.timing.median
        rows.append(
            [
                "heyoka" if p.solver == "taylor" else "DOP853",
                f"{p.tolerance:.0e}",
                f"{p.error:.1e}",
                f"{med / duration * 1e3:.3f}",
                us(med / n_periods),
                us(p.timing.best / n_periods),
                p.timing.spread(),
                f"{p.steps}",
                f"{p.steps / n_periods:.1f}",
            ]
        )
    print("1. Final-state error and cost (integration only, final state output)")
    header = ["solver", "tol", "error", "ms/sim s", "us/period", "best", "spread", "steps"]
    print(table([*header, "per period"], rows))
    print(
        "   ms/sim s, us/period: median of the repeats; best: the fastest repeat; spread: "
        "fastest/slowest vs the median."
    )
    print("   (DOP853 'steps' are right-hand-side evaluations, 12 per step.)\n")

    rows = []
    for p in (q for q in points if q.solver == "taylor"):
        ratio = matched_ratio(points, p.error)
        rows.append(
            [
                f"{p.error:.1e}",
                f"{p.tolerance:.0e}",
                "beyond DOP853's reach" if ratio is None else f"{ratio:.0f}x",
            ]
        )
    best = min(p.error for p in points if p.solver == "dop853")
    print("2. Speed ratio DOP853 / heyoka at the same final-state error")
    print(table(["error", "heyoka tol", "DOP853 time / heyoka time"], rows))
    print(f"   (DOP853's smallest error, at its tightest tolerance measured: {best:.1e}.)\n")

    previous = load_previous_form()
    rows = []
    form_repeats = 7 if quick else 15
    for tol in (1e-13, 1e-15):
        tas = {
            "previous": steady_integrator(previous, tol),
            "current": steady_integrator(gen.accelerations, tol),
        }
        timing, finals, steps = time_direct(tas, sc, duration, None, form_repeats)
        agree = relative_error(finals["current"], finals["previous"])
        for key in ("previous", "current"):
            rows.append(
                [
                    key,
                    f"{tol:.0e}",
                    str(series_products(tas[key])),
                    us(timing[key].median / n_periods),
                    us(timing[key].best / n_periods),
                    timing[key].spread(),
                    str(steps[key]),
                    f"{timing['previous'].median / timing[key].median:.2f}x",
                    f"{agree:.0e}",
                ]
            )
    print("3. The generated accelerations, previous form vs current (heyoka, propagate_until)")
    print(
        table(
            [
                "form",
                "tol",
                "series ops",
                "us/period",
                "best",
                "spread",
                "steps",
                "speed-up",
                "results differ by",
            ],
            rows,
        )
    )
    print(
        "   series ops: products, quotients, sines and cosines of Taylor series per step "
        "(cost ~ order^2).\n"
    )

    grid = np.minimum(np.arange(int(duration / 1e-4 + 1e-9) + 1) * 1e-4, duration)
    tol = 1e-13
    variants: dict[str, dict[str, Any]] = {
        "default (compact_mode off, opt_level 3)": {},
        "fast_math": {"fast_math": True},
        "compact_mode": {"compact_mode": True},
        "opt_level 1": {"opt_level": 1},
    }
    tas = {k: steady_integrator(gen.accelerations, tol, **o) for k, o in variants.items()}
    timing, finals, _ = time_direct(tas, sc, duration, None, form_repeats)
    rows = [
        [
            k,
            us(timing[k].median / n_periods),
            us(timing[k].best / n_periods),
            timing[k].spread(),
            f"{relative_error(finals[k], finals[next(iter(tas))]):.0e}",
        ]
        for k in tas
    ]
    base_ta = {"final state only": tas[next(iter(tas))]}
    t_until = timing[next(iter(tas))]
    t_grid, _, _ = time_direct(
        {"grid": base_ta["final state only"]}, sc, duration, grid, form_repeats
    )
    rows.append(
        [
            f"default, output every 0.1 ms ({len(grid)} samples)",
            us(t_grid["grid"].median / n_periods),
            us(t_grid["grid"].best / n_periods),
            t_grid["grid"].spread(),
            "-",
        ]
    )
    print(f"4. heyoka options and the output grid (tol {tol:g}, propagate_until / propagate_grid)")
    print(table(["variant", "us/period", "best", "spread", "differs by"], rows))
    per_sample = (t_grid["grid"].median - t_until.median) / len(grid)
    print(f"   dense output costs {per_sample * 1e9:.0f} ns per sample.\n")

    rows = []
    if not quick:
        hour = simulate(sc, duration=3600.0, tolerance=1e-13)
        rows.append(
            [
                "one simulated hour, tol 1e-13, default output",
                f"{hour.wall_time:.2f} s",
                us(hour.wall_time / (3600.0 / T)),
                f"{len(hour.t)} samples, {hour.steps} steps",
            ]
        )
    voyage = voyage_scenario(sc)
    v_dur = 0.3 if quick else 1.0
    first = simulate(voyage, duration=v_dur, output_step=v_dur, tolerance=1e-13)  # compiles
    v_runs = []
    for _ in range(3 if quick else 7):
        tr = simulate(voyage, duration=v_dur, output_step=v_dur, tolerance=1e-13)
        v_runs.append(tr.wall_time)
    vt = Timing(tuple(v_runs))
    rows.append(
        [
            "voyage, 7 states (turn, speed change, heave), tol 1e-13",
            f"{vt.median / v_dur * 1e3:.2f} ms/sim s",
            us(vt.median / (v_dur / T)),
            f"{tr.steps} steps, spread {vt.spread()}, compiled in {first.setup_time:.2f} s",
        ]
    )
    print("5. Longer runs and the voyage system (heyoka)")
    print(table(["run", "wall", "us/period", "notes"], rows))

    # The voyage system's two forms side by side, on the turn leg (propagate_until).
    turn_rate = voyage.base.legs[1].turn_rate
    assert turn_rate is not None
    turn_pars = System.of(voyage).parameters(voyage, 0.0, turn_rate)
    n_previous = len(PARAMETERS) + 3 * len(voyage.base.harmonics)
    tas = {
        "previous": voyage_integrator(voyage, _previous_module().voyage_rhs, 1e-13, n_previous),
        "current": voyage_integrator(voyage, system_rhs, 1e-13, len(turn_pars)),
    }
    timing, finals, steps = time_direct(tas, voyage, v_dur, None, form_repeats, turn_pars)
    agree = relative_error(finals["current"][:4], finals["previous"][:4])
    rows = [
        [
            key,
            str(series_products(tas[key])),
            us(timing[key].median / (v_dur / T)),
            us(timing[key].best / (v_dur / T)),
            timing[key].spread(),
            str(steps[key]),
            f"{timing['previous'].median / timing[key].median:.2f}x",
            f"{agree:.0e}",
        ]
        for key in ("previous", "current")
    ]
    print(
        f"\n   The voyage system's kinematics, previous form vs current (tol 1e-13, "
        f"{v_dur:g} s of a turn at {turn_rate:g} rad/s, propagate_until):"
    )
    header = ["form", "series ops", "us/period", "best", "spread", "steps", "speed-up"]
    print(table([*header, "results differ by"], rows))

    taylor13 = next(p for p in points if p.solver == "taylor" and p.tolerance == 1e-13)
    ratio = matched_ratio(points, taylor13.error)
    print(
        "\nSummary: heyoka at tol 1e-13 takes "
        f"{taylor13.timing.median / n_periods * 1e6:.2f} us per nutation period (median; "
        f"best {taylor13.timing.best / n_periods * 1e6:.2f}; target <= 5), error "
        f"{taylor13.error:.1e}; DOP853 at the same error is "
        + ("not reached" if ratio is None else f"{ratio:.0f}x slower (target >= 300x).")
    )
    sys.stdout.flush()


if __name__ == "__main__":
    main()
