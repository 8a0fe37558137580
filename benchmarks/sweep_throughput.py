"""Throughput of sweeps (scenarios per second): a serial sweep integrating one by one
and in heyoka's batch mode, local worker processes and a running Dask cluster, measured
side by side in one run.

Run from the repository root::

    python benchmarks/sweep_throughput.py            # several minutes
    python benchmarks/sweep_throughput.py --quick    # smaller workloads
    python benchmarks/sweep_throughput.py --cases "sim 100 s" --only-throughput

Four workloads on the paper's example (examples/paper.toml):

* ``modes``: steady position and small oscillations (``equilibrium``, ``modes``) over a
  latitude × course grid: no integration, the cost is reading the scenario and a root.
* ``sim 0.05 s``, ``sim 1 s`` and ``sim 100 s``: runs of the full nonlinear equations
  (``simulate``) for a Monte Carlo sample of spin, pendulum offset and speed.

Ways of running them, each three times in turns (the median kept):

1. ``sweep(..., serial=True, batch=False)``: one process, one compiled scalar integrator
   reused, the scenarios one by one;
2. ``sweep(..., serial=True)``: the same, with the scenarios of a chunk integrated
   together in heyoka's batch integrator (as many as the processor's SIMD lanes);
3. ``sweep(..., workers=N)``: N worker processes forked for the sweep, start-up
   included (batch mode);
4. ``sweep(..., scheduler=ADDRESS)``: a running Dask cluster of N worker processes that
   has computed the same workload once already (imports done, integrators compiled).

Each row gives the machine's load average when it ended (the machine may be shared).

Then the integration alone, with heyoka's scalar integrator reused (as the sweep does) and
with its SIMD batch integrator (``taylor_adaptive_batch``), and the cost of one point by
stage.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import platform
import resource
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import heyoka as hy
import numpy as np
from dask.distributed import LocalCluster

from gyrocompass.analysis import equilibrium, modes
from gyrocompass.equations import System
from gyrocompass.io import parse_scenario, units
from gyrocompass.solvers import recommended_lanes, simulate, simulate_batch
from gyrocompass.sweep import Sweep, parse_sweep, sweep

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "examples" / "paper.toml")


def modes_sweep(n_course: int) -> Sweep:
    return parse_sweep(
        f"""
name = "bench-modes"
scenario = {PAPER!r}
outputs = ["equilibrium", "modes"]
chunk = 8
[grid]
"base.latitude" = {{ start = "0 deg", stop = "70 deg", num = 8 }}
"base.course" = {{ start = "0 deg", stop = "330 deg", num = {n_course} }}
"""
    )


def simulate_sweep(samples: int, duration: str = "0.05 s", chunk: int = 4, seed: int = 1) -> Sweep:
    return parse_sweep(
        f"""
name = "bench-simulate"
scenario = {PAPER!r}
outputs = ["simulate"]
samples = {samples}
seed = {seed}
chunk = {chunk}
[grid]
"simulation.duration" = [{duration!r}]
[random]
"rotor.spin" = {{ distribution = "normal", mean = "20000 rpm", std = "200 rpm" }}
"pendulum.offset" = {{ distribution = "log-uniform", low = "0.05 mm", high = "0.2 mm" }}
"base.speed" = {{ distribution = "uniform", low = "0 km/h", high = "100 km/h" }}
"""
    )


def _cpu() -> float:
    """CPU seconds of this process and of its children that have ended (the local
    workers, once their pool is shut down; not a running Dask cluster's)."""
    own, children = (
        resource.getrusage(resource.RUSAGE_SELF),
        resource.getrusage(resource.RUSAGE_CHILDREN),
    )
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def timed_sweep(sw: Sweep, folder: Path, **kwargs: object) -> tuple[float, float, int, float]:
    """Wall time of the sweep, the time to its first chunk (start-up: the cluster, the
    workers' imports and compilation), the rows in that chunk, and the CPU time of this
    process and its local workers."""
    first: list[tuple[float, int]] = []
    cpu = _cpu()
    start = time.perf_counter()

    def note_first(done: int, total: int) -> None:
        if not first:
            first.append((time.perf_counter() - start, done))

    run = sweep(sw, folder, progress=False, on_chunk=note_first, **kwargs)  # type: ignore[arg-type]
    assert run.status == "completed" and run.computed == sw.n_points, run.message
    return run.wall_time, *first[0], _cpu() - cpu


def throughput(quick: bool, workers: int, cluster_rows: bool, cases: list[str]) -> None:
    known = {
        "modes": (modes_sweep(6 if quick else 12), "modes"),
        "sim 0.05 s": (simulate_sweep(24 if quick else 96, chunk=8), "simulate"),
        "sim 1 s": (simulate_sweep(16 if quick else 48, "1 s", chunk=8), "simulate"),
        "sim 100 s": (simulate_sweep(32 if quick else 96, "100 s", chunk=16), "simulate"),
    }
    chosen = {name: known[name] for name in cases}
    repeats = 3
    print(
        f"\n1. Throughput, scenarios/s ({os.cpu_count()} cores; heyoka batches of "
        f"{recommended_lanes()} lanes; {workers} local worker processes, or a running Dask "
        f"cluster of {workers}; every way of running {repeats} times, in turns, the median "
        "kept)\n"
    )
    header = f"{'workload':<11}{'points':>7}  {'way of running':<36}{'wall, s':>9}{'scen/s':>9}"
    header += f"{'vs serial':>11}{'first part, s':>15}{'spread':>12}{'CPU, s':>9}{'load':>7}"
    print(header)
    print("-" * len(header))
    with (
        tempfile.TemporaryDirectory() as tmp,
        (
            LocalCluster(
                n_workers=workers,
                threads_per_worker=1,
                dashboard_address=":0",
                silence_logs=logging.CRITICAL,
            )
            if cluster_rows
            else contextlib.nullcontext()
        ) as cluster,
    ):
        folder = Path(tmp)
        for k, (name, (sw, command)) in enumerate(chosen.items()):
            n = sw.n_points
            runs: list[tuple[str, dict[str, object]]] = [
                ("sweep, serial, one by one", {"serial": True, "batch": False}),
                ("sweep, serial, batch", {"serial": True}),
                (f"sweep, {workers} local workers, batch", {"workers": workers}),
            ]
            if cluster_rows:
                address = cluster.scheduler_address
                timed_sweep(sw, folder / f"{k}-warm-up", scheduler=address)
                runs.append((f"sweep, running Dask cluster, {workers} w.", {"scheduler": address}))
            if command == "modes":
                del runs[1]  # nothing integrated: batch mode does not apply
            # The ways take turns: a busy machine slows them alike; the median is kept.
            timed: dict[str, list[tuple[float, float, int, float]]] = {}
            loads: dict[str, float] = {}
            for repeat in range(repeats):
                for j, (label, options) in enumerate(runs):
                    out = folder / f"{k}-{j}-{repeat}"
                    timed.setdefault(label, []).append(timed_sweep(sw, out, **options))
                    loads[label] = os.getloadavg()[0]
            serial_wall = statistics.median(t[0] for t in timed[runs[0][0]])
            if command != "modes":
                serial_wall = statistics.median(t[0] for t in timed["sweep, serial, batch"])
            for label, _ in runs:
                walls = [t[0] for t in timed[label]]
                wall = statistics.median(walls)
                first = statistics.median(t[1] for t in timed[label])
                spread = f"{min(walls) / wall - 1:+.0%}/{max(walls) / wall - 1:+.0%}"
                cpu = statistics.median(t[3] for t in timed[label])
                shown = "-" if "Dask" in label else f"{cpu:.3g}"
                print(
                    f"{name:<11}{n:>7}  {label:<36}{wall:>9.3g}{n / wall:>9.3g}"
                    f"{serial_wall / wall:>10.2f}x{first:>15.3g}{spread:>12}{shown:>9}"
                    f"{loads[label]:>7.1f}"
                )
    print(
        "\n   'vs serial': the serial batch sweep's median wall time over this one's (for"
        "\n   'modes', the serial sweep's); first part: the median time to the first part"
        "\n   written (for the local workers: forking them, their compilation, the first"
        "\n   chunk); CPU: the median CPU seconds of this process and its local workers (not"
        "\n   measured for Dask), which the load does not stretch as it does the wall time;"
        "\n   load: the 1-minute load average after the row's last run."
    )


def integration(quick: bool, t_end: float) -> None:
    """heyoka's scalar integrator reused against its batch (SIMD) integrator."""
    sw = simulate_sweep(16 if quick or t_end > 0.1 else 64)
    scenarios = [sw.scenario(i) for i in range(sw.n_points)]
    system = System.of(scenarios[0])
    n_pars = system.n_parameters(scenarios[0])
    y = hy.make_vars(*system.states)
    f = system.rhs(hy, hy.time, y, [hy.par[i] for i in range(n_pars)])
    equations = list(zip(y, f, strict=True))
    lanes = hy.recommended_simd_size()
    start = time.perf_counter()
    scalar = hy.taylor_adaptive(equations, [0.0] * len(y), pars=[0.0] * n_pars, tol=1e-14)
    compile_scalar = time.perf_counter() - start
    start = time.perf_counter()
    batch = hy.taylor_adaptive_batch(
        equations, np.zeros((len(y), lanes)), pars=np.zeros((n_pars, lanes)), tol=1e-14
    )
    compile_batch = time.perf_counter() - start
    states = [system.initial_state(s) for s in scenarios]
    pars = [system.parameters(s) for s in scenarios]

    def run_scalar() -> np.ndarray:
        out = []
        for y0, p in zip(states, pars, strict=True):
            scalar.time = 0.0
            scalar.state[:] = y0
            scalar.pars[:] = p
            scalar.propagate_until(t_end)
            out.append(np.array(scalar.state))
        return np.array(out)

    def run_batch() -> np.ndarray:
        out = []
        for k in range(0, len(states), lanes):
            group = range(k, min(k + lanes, len(states)))
            fill = [group[i % len(group)] for i in range(lanes)]  # pad the last group
            batch.set_time(np.zeros(lanes))
            batch.state[:] = np.array([states[i] for i in fill]).T
            batch.pars[:] = np.array([pars[i] for i in fill]).T
            batch.propagate_until(t_end)
            out.extend(np.array(batch.state).T[: len(group)])
        return np.array(out)

    timings: dict[str, list[float]] = {"scalar": [], "batch": []}
    results: dict[str, np.ndarray] = {}
    jobs: dict[str, Callable[[], np.ndarray]] = {"scalar": run_scalar, "batch": run_batch}
    for _ in range(3 if quick else 5):  # interleaved repeats: a busy machine slows both alike
        for key, job in jobs.items():
            start = time.perf_counter()
            results[key] = job()
            timings[key].append(time.perf_counter() - start)
    diff = np.max(np.abs(results["batch"] - results["scalar"]), axis=0)
    scale = np.max(np.abs(results["scalar"]), axis=0)
    n = len(states)
    print(
        f"\n2. Integration alone: {n} scenarios x {t_end:g} s, tolerance 1e-14, "
        f"{lanes} SIMD lanes\n"
    )
    print(f"{'integrator':<34}{'compile, s':>11}{'ms/scenario':>13}{'spread':>14}")
    print("-" * 72)
    for key, comp in (("scalar", compile_scalar), ("batch", compile_batch)):
        ts = timings[key]
        med = statistics.median(ts)
        label = "taylor_adaptive, reused" if key == "scalar" else "taylor_adaptive_batch"
        spread = f"{min(ts) / med - 1:+.0%}/{max(ts) / med - 1:+.0%}"
        print(f"{label:<34}{comp:>11.3g}{med / n * 1e3:>13.3g}{spread:>14}")
    speedup = statistics.median(timings["scalar"]) / statistics.median(timings["batch"])
    print(
        f"\n   batch speed-up {speedup:.2f}x; largest difference per state, relative to its "
        f"largest value: {float(np.max(diff / scale)):.1e}"
    )


def stages(quick: bool) -> None:
    """Milliseconds per point for each stage of a simulate point."""
    repeats = 10 if quick else 40
    lanes = recommended_lanes()
    sw = simulate_sweep(2 * repeats * lanes, seed=2)  # draws no earlier section has read
    table = sw.table(sw.point(0)[0])
    sc = parse_scenario(table)
    group = [sw.scenario(i) for i in range(lanes)]
    simulate(sc)  # compile once
    simulate_batch(group, lanes=lanes)
    points = iter(range(sw.n_points))

    def uncached() -> object:
        """The loader as it was before it kept its readings of quantity strings."""
        units._text_quantity.cache_clear()
        return sw.scenario(next(points))

    jobs: dict[str, tuple[Callable[[], object], int]] = {
        # The base scenario's strings are read by pint once per process; the three
        # drawn values of each point are new strings.
        "read a point (scenario loader)": (lambda: sw.scenario(next(points)), 1),
        "read a point, every string through pint": (uncached, 1),
        "equilibrium": (lambda: equilibrium(sc), 1),
        "modes (includes equilibrium)": (lambda: modes(sc), 1),
        "simulate 0.05 s (integrator reused)": (lambda: simulate(sc), 1),
        f"simulate 0.05 s, batch of {lanes}, per point": (
            lambda: simulate_batch(group, lanes=lanes),
            lanes,
        ),
    }
    print("\n3. Cost of one point, by stage (mean of repeats)\n")
    print(f"{'stage':<44}{'ms':>9}")
    print("-" * 53)
    for label, (job, per) in jobs.items():
        ts = []
        for _ in range(repeats):
            start = time.perf_counter()
            job()
            ts.append((time.perf_counter() - start) / per)
        print(f"{label:<44}{statistics.mean(ts) * 1e3:>9.3g}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="smaller sweeps, fewer repeats")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument(
        "--no-cluster", action="store_true", help="leave out the Dask rows (a minute to start)"
    )
    parser.add_argument(
        "--cases",
        nargs="+",
        default=["modes", "sim 0.05 s", "sim 1 s", "sim 100 s"],
        help="the workloads of section 1 (default: all four)",
    )
    parser.add_argument("--only-throughput", action="store_true", help="section 1 alone")
    args = parser.parse_args()
    print(
        f"gyrocompass sweep throughput; Python {platform.python_version()}, heyoka "
        f"{hy.__version__}, {platform.machine()}, load average "
        f"{', '.join(f'{x:.1f}' for x in os.getloadavg())}"
    )
    throughput(args.quick, args.workers, not args.no_cluster, args.cases)
    if args.only_throughput:
        return
    for t_end in (0.05, 1.0):
        integration(args.quick, t_end)
    stages(args.quick)


if __name__ == "__main__":
    main()
