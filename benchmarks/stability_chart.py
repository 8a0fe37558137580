"""Cost of a Floquet stability chart: heyoka's variational equations against SciPy.

Run from the repository root::

    python benchmarks/stability_chart.py            # 100 x 100 chart, a few minutes
    python benchmarks/stability_chart.py --quick    # 30 x 30 chart

The problem is the paper's example (20000 rpm steel cylinder, l = 0.1 mm, φ = 60°,
K = 30°, v = 100 km/h, a = (1, 1, 0) m/s², the paper's Earth) shaken in heave around its
principal nutation resonance ν = 2ωn, ±8e-4 rad/s, amplitudes 0..10 m/s².

Tables
------
1. One grid point: heyoka (variational equations compiled once, reused) against SciPy
   (DOP853 on the same right-hand side with its Jacobian by forward-mode automatic
   differentiation, rtol 1e-13), the time per point and the multipliers' agreement.
2. Where a point's time goes (heyoka): the integrations over one period, the
   eigen-decomposition with condition numbers, building the excited parameter vector.
3. The chart: wall time of ``stability_chart`` (all cores, process start and
   compilation included) against the SciPy time extrapolated from table 1 (SciPy's
   chart is not run: it would take the time printed).
4. A low-frequency excitation, ν = 2ωs (one period ≈ 4.7 h ≈ 1e7 nutation periods):
   the cost of integrating one period, extrapolated from a measured stretch, and the
   cost of the slow analysis ``slow_floquet`` at the same point by each method (the
   reduced model and the scaled inertia).
5. The slow chart: the principal north-seeking heave tongue (ν = 3.3e-4..4.1e-4 rad/s,
   0..1 m/s²) by the reduced model on every core, and by the scaled route a small chart
   whose time per point is extrapolated to the full grid.

``--slow-only`` runs tables 4 and 5 alone.

The machine is shared: each timing is the median of repeats, with the spread shown.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable

import numpy as np
import scipy
from scipy.integrate import solve_ivp

from gyrocompass.analysis import modes
from gyrocompass.analysis.stability import (
    Excitation,
    PeriodicSystem,
    classify,
    slow_floquet,
    stability_chart,
)
from gyrocompass.analysis.stability.periodic import TOLERANCE
from gyrocompass.model import Scenario
from gyrocompass.paper import example


def _repeat(fn: Callable[[], object], n: int) -> tuple[float, float, float]:
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times), max(times)


def scipy_monodromy(ps: PeriodicSystem, start: np.ndarray) -> tuple[np.ndarray, int]:
    """Monodromy by DOP853 on the state and its 4x4 variational matrix."""

    def fun(t: float, z: np.ndarray) -> np.ndarray:
        f, jac = ps.jacobian(t, z[:4])
        return np.concatenate([f, (jac @ z[4:].reshape(4, 4)).ravel()])

    z0 = np.concatenate([start, np.eye(4).ravel()])
    sol = solve_ivp(fun, (0.0, ps.excitation.period), z0, method="DOP853", rtol=1e-13, atol=1e-16)
    return sol.y[4:, -1].reshape(4, 4), int(sol.nfev)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="30 x 30 chart")
    parser.add_argument("--slow-only", action="store_true", help="tables 4 and 5 alone")
    args = parser.parse_args()
    n_grid = 30 if args.quick else 100

    sc = example.paper_scenario()
    m = modes(sc)
    wn, ws = m.nutation_angular_frequency, m.slow_angular_frequency
    nu0 = 2.0 * wn
    print(f"python {sys.version.split()[0]}, numpy {np.__version__}, scipy {scipy.__version__}")
    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores")
    if hasattr(os, "getloadavg"):
        print("load average at start: " + ", ".join(f"{x:.2f}" for x in os.getloadavg()))
    print(f"paper example: wn = {wn:.9g} rad/s, ws = {ws:.6g} rad/s")

    if not args.slow_only:
        _fast_tables(sc, nu0, n_grid)
    _slow_tables(sc, wn, ws, n_grid)
    return 0


def _fast_tables(sc: Scenario, nu0: float, n_grid: int) -> None:
    """Tables 1 to 3: the principal nutation tongue."""
    # 1. One point -------------------------------------------------------------
    ex = Excitation("heave", 5.0, nu0)
    ps = PeriodicSystem.of(sc, ex)
    t0 = time.perf_counter()
    flow = ps.flow()
    compile_time = time.perf_counter() - t0
    res = ps.floquet(flow)
    points = [ps.with_excitation(Excitation("heave", 5.0, nu0 + 1e-6 * k)) for k in range(50)]

    def heyoka_points() -> None:
        for p in points:
            p.floquet(flow)

    hy_med, hy_lo, hy_hi = _repeat(heyoka_points, 5)
    hy_point = hy_med / len(points)
    sp_m, nfev = scipy_monodromy(ps, res.orbit_start)
    sp_res = classify(sp_m, ex.period, tolerance=1e-13, steps=nfev)

    def scipy_points() -> None:
        for p in points[:5]:
            scipy_monodromy(p, res.orbit_start)

    sp_med, sp_lo, sp_hi = _repeat(scipy_points, 3)
    sp_point = sp_med / 5
    print("\n1. One grid point (nu = 2wn, heave 5 m/s^2; SciPy on the orbit heyoka found)")
    print(f"   {'':10} {'time/point':>12} {'spread':>20} {'rho - 1':>14} {'|det M - 1|':>12}")
    print(
        f"   {'heyoka':10} {hy_point * 1e3:9.3f} ms "
        f"{hy_lo / 50 * 1e3:8.3f}-{hy_hi / 50 * 1e3:.3f} ms"
        f" {res.spectral_radius - 1:14.6e} {res.determinant_error:12.1e}"
    )
    print(
        f"   {'SciPy':10} {sp_point * 1e3:9.3f} ms "
        f"{sp_lo / 5 * 1e3:8.3f}-{sp_hi / 5 * 1e3:.3f} ms"
        f" {sp_res.spectral_radius - 1:14.6e} {sp_res.determinant_error:12.1e}"
    )
    print(
        f"   heyoka compile (once per process): {compile_time:.2f} s; "
        f"SciPy {nfev} evaluations per period; ratio {sp_point / hy_point:.0f}x; "
        f"rho - 1 agree to {abs(res.spectral_radius - sp_res.spectral_radius):.1e}"
    )

    # 2. Where the time goes ---------------------------------------------------
    ex2 = [Excitation("heave", 5.0, nu0 + 1e-6 * k) for k in range(50)]
    build = _repeat(lambda: [ps.with_excitation(e) for e in ex2], 5)[0] / 50
    one = points[0]
    integ = _repeat(
        lambda: flow(np.array(one.rest), 0.0, one.excitation.period, one.parameters), 50
    )
    eig_t = _repeat(
        lambda: classify(res.monodromy, ex.period, tolerance=TOLERANCE, steps=res.steps), 50
    )[0]
    print("\n2. Where a point's time goes (heyoka, median per call)")
    print(f"   build excited parameters  {build * 1e3:8.3f} ms")
    print(
        f"   one period, 20 states     {integ[0] * 1e3:8.3f} ms  ({res.steps} Taylor steps; "
        "the shooting takes 2 such integrations)"
    )
    print(f"   multipliers + margin      {eig_t * 1e3:8.3f} ms  (eig with left/right vectors)")

    # 3. The chart -----------------------------------------------------------------
    freqs = nu0 + np.linspace(-8e-4, 8e-4, n_grid)
    amps = np.linspace(0.0, 10.0, n_grid)
    t0 = time.perf_counter()
    chart = stability_chart(sc, "heave", freqs, amps)
    wall = time.perf_counter() - t0
    n_points = n_grid * n_grid
    print(f"\n3. {n_grid} x {n_grid} chart ({n_points} points, {os.cpu_count()} processes)")
    print(f"   heyoka: {wall:.1f} s wall ({wall / n_points * 1e3:.2f} ms per point, all included)")
    print(
        f"   SciPy (extrapolated from table 1, one process): {sp_point * n_points:.0f} s, "
        f"{sp_point * n_points / (os.cpu_count() or 1):.0f} s on {os.cpu_count()} cores"
    )
    s = chart.summary()
    print(
        f"   cells: {s['cells']['stable']} stable, {s['cells']['unstable']} unstable; regions: "
        + ", ".join(f"{r['resonance']} ({r['cells']} cells)" for r in s["regions"])
    )
    if n_grid == 100:
        print(f"   target 100 x 100 in < 120 s: {'met' if wall < 120 else 'NOT met'}")


def _slow_tables(sc: Scenario, wn: float, ws: float, n_grid: int) -> None:
    """Tables 4 and 5: one slow period, and the slow chart by both methods."""
    # 4. One slow period -------------------------------------------------------------
    slow = Excitation("heave", 1.0, 2.0 * ws)
    ps_slow = PeriodicSystem.of(sc, slow)
    flow_slow = ps_slow.flow()
    stretch = 2.0
    t0 = time.perf_counter()
    _, _, steps = flow_slow(np.array(ps_slow.rest), 0.0, stretch, ps_slow.parameters)
    cost = time.perf_counter() - t0
    per_period = cost / stretch * slow.period
    n_nut = slow.period * wn / (2 * math.pi)
    print(f"\n4. Low frequency: nu = 2ws, T = {slow.period:.4g} s = {n_nut:.3g} nutation periods")
    print(
        f"   {steps} steps in {stretch:g} s simulated took {cost:.3f} s: one period "
        f"= {per_period:.0f} s ({per_period / 60:.1f} min) per chart point"
    )
    for method in ("reduced", "scaled"):
        slow_floquet(sc, slow, method=method)  # compiled once per process
        t0 = time.perf_counter()
        res_slow = slow_floquet(sc, slow, method=method)
        cost = time.perf_counter() - t0
        how = (
            "reduced model, two flows"
            if method == "reduced"
            else f"J_e x {res_slow.inertia_scale:.3g}, three runs"
        )
        print(
            f"   slow_floquet {method} ({how}): {cost:.3f} s; exponent "
            f"{res_slow.largest_exponent:.7e} +- {res_slow.exponent_error:.1e} 1/s, "
            f"{res_slow.verdict}"
        )

    # 5. The slow chart --------------------------------------------------------------
    freqs = np.linspace(3.3e-4, 4.1e-4, n_grid)
    amps = np.linspace(0.0, 1.0, n_grid)
    cores = os.cpu_count()
    if hasattr(os, "getloadavg"):
        print("\n   load average now: " + ", ".join(f"{x:.2f}" for x in os.getloadavg()))
    t0 = time.perf_counter()
    chart = stability_chart(sc, "heave", freqs, amps, slow=True)
    wall = time.perf_counter() - t0
    n_points = n_grid * n_grid
    print(f"\n5. Slow {n_grid} x {n_grid} chart, heave 2ws tongue ({cores} processes)")
    print(f"   reduced: {wall:.1f} s wall ({wall / n_points * 1e3:.2f} ms per point, all included)")
    cells = chart.summary()["cells"]
    print(
        f"   cells: {cells['stable']} stable, {cells['unstable']} unstable, "
        f"{cells['undecided']} undecided"
    )
    if n_grid == 100:
        print(f"   target 100 x 100 in < 120 s: {'met' if wall < 120 else 'NOT met'}")
    small = 6
    t0 = time.perf_counter()
    stability_chart(
        sc,
        "heave",
        np.linspace(3.3e-4, 4.1e-4, small),
        np.linspace(0.0, 1.0, small),
        slow=True,
        slow_method="scaled",
    )
    per_point = (time.perf_counter() - t0) / small**2
    print(
        f"   scaled: {small} x {small} chart {per_point:.3f} s per point (wall, {cores} "
        f"processes): {n_points} points would take {per_point * n_points:.0f} s"
    )


if __name__ == "__main__":
    sys.exit(main())
