r"""Stability charts: Floquet verdicts over a grid of excitation frequency and amplitude.

Every grid point is one :func:`~gyrocompass.analysis.stability.floquet` analysis of the
exact equations.  The points are shared among worker processes, each of which compiles
the variational system once and reuses it for all its points.  A checkpoint file,
rewritten atomically as results come in, lets an interrupted chart resume where it
stopped.  Unstable cells are grouped into connected regions (the instability tongues),
each labelled with the resonance nearest to its tip, from the quiet base's mode
frequencies :math:`\omega_n` (nutation) and :math:`\omega_s` (north-seeking):

* principal :math:`\nu \approx 2\omega_k/n`,
* combination :math:`\nu \approx (\omega_n \pm \omega_s)/n`,
* direct :math:`\nu \approx \omega_k/n` (a forcing that has no periodic response).
"""

from __future__ import annotations

import hashlib
import io
import json
import math
import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass._files import atomic_write_bytes
from gyrocompass._processes import end_workers, worker_setup
from gyrocompass.analysis.stability.floquet import FloquetError, FloquetResult, VariationalFlow
from gyrocompass.analysis.stability.periodic import (
    EXCITATION_AXES,
    SEPARATION,
    TOLERANCE,
    Excitation,
    PeriodicSystem,
)
from gyrocompass.model import InputError, Scenario

Progress = Callable[[int, int], None]

# Verdict codes of the chart's cells.
NOT_COMPUTED, STABLE, UNSTABLE, NO_PERIODIC_MOTION, FAILED = -1, 0, 1, 2, 3
VERDICTS = {
    NOT_COMPUTED: "not computed",
    STABLE: "stable",
    UNSTABLE: "unstable",
    NO_PERIODIC_MOTION: "no periodic motion",
    FAILED: "integration failed",
}
# Points per task handed to a worker, and the least time between checkpoint writes.
CHUNK = 16
LOCAL_CHUNK = 4  # in this process: progress (and Ctrl-C) seen every few points
CHECKPOINT_EVERY = 2.0
MAX_ORDER = 3


@dataclass(frozen=True)
class Resonance:
    r"""One resonance of the quiet base's modes.

    Attributes
    ----------
    kind
        ``"principal"``, ``"combination"`` or ``"direct"``.
    label
        For instance ``"2wn/1"``, ``"(wn+ws)/2"``, ``"ws/1"``.
    angular_frequency
        Its excitation frequency, rad/s.
    order
        :math:`n`.
    """

    kind: str
    label: str
    angular_frequency: float
    order: int


def resonances(nutation: float, slow: float, max_order: int = MAX_ORDER) -> tuple[Resonance, ...]:
    """The candidate resonances of modes at ``nutation`` and ``slow`` (rad/s)."""
    out: list[Resonance] = []
    for n in range(1, max_order + 1):
        for name, w in (("wn", nutation), ("ws", slow)):
            if w > 0.0:
                out.append(Resonance("principal", f"2{name}/{n}", 2.0 * w / n, n))
                out.append(Resonance("direct", f"{name}/{n}", w / n, n))
        if slow > 0.0:
            out.append(Resonance("combination", f"(wn+ws)/{n}", (nutation + slow) / n, n))
            out.append(Resonance("combination", f"(wn-ws)/{n}", (nutation - slow) / n, n))
    return tuple(out)


def nearest_resonance(nu: float, candidates: Sequence[Resonance]) -> Resonance | None:
    """The candidate nearest to ``nu`` in relative frequency."""
    if not candidates:
        return None
    return min(candidates, key=lambda r: abs(nu - r.angular_frequency) / r.angular_frequency)


@dataclass(frozen=True)
class Region:
    """One connected region of unstable cells (an instability tongue, as far as the grid
    shows it).

    Attributes
    ----------
    index
        Its number in :attr:`StabilityChart.regions` (1, 2, ...).
    cells
        How many grid cells it covers.
    tip_frequency, tip_amplitude
        The frequency and amplitude of its cell with the smallest amplitude (the tongue's
        tip, where the resonance is read).
    resonance
        The resonance nearest to the tip (None if there is no candidate).
    largest_exponent
        The largest characteristic exponent inside it, 1/s.
    """

    index: int
    cells: int
    tip_frequency: float
    tip_amplitude: float
    resonance: Resonance | None
    largest_exponent: float


@dataclass(frozen=True)
class Boundary:
    """A stability boundary located by bisection in frequency at one amplitude.

    ``stable_frequency`` and ``unstable_frequency`` bracket it (their distance is at most
    the tolerance asked for); ``frequency`` is their midpoint.
    """

    amplitude: float
    frequency: float
    stable_frequency: float
    unstable_frequency: float
    evaluations: int


@dataclass(frozen=True)
class StabilityChart:
    r"""A stability chart over excitation frequency × amplitude.

    Arrays are indexed ``[amplitude, frequency]``.

    Attributes
    ----------
    axis
        The excitation's axis.
    frequencies
        :math:`\nu`, rad/s (the chart's columns).
    amplitudes
        :math:`A`, m/s² or rad (rows).
    multipliers
        Floquet multipliers, complex, shape (rows, columns, 4), largest modulus first;
        NaN where not computed.
    spectral_radius, largest_exponent, margin
        :math:`\rho`, :math:`\ln\rho/T` (1/s) and the verdict's margin, per cell.
    verdicts
        Codes per cell (:data:`VERDICTS`).
    regions
        Connected unstable regions numbered from 1 (0: stable or not computed).
    region_info
        One :class:`Region` per region.
    nutation_frequency, slow_frequency
        :math:`\omega_n, \omega_s` of the quiet base, rad/s.
    resonances
        The candidate resonances the regions are labelled from.
    boundaries
        Boundaries refined by bisection (empty unless asked for).
    boundary_tolerance
        The bisection's tolerance, rad/s (NaN when not refined).
    tolerance
        heyoka's tolerance of the Floquet integrations.
    complete
        False if the chart was interrupted; the missing cells are ``NOT_COMPUTED``.
    wall_time
        Seconds spent on this run (not counting points resumed from a checkpoint).
    resumed
        Cells taken from a checkpoint.
    inputs
        Everything the chart depends on, as JSON-ready values (the checkpoint's key).
    """

    axis: str
    frequencies: NDArray[np.float64]
    amplitudes: NDArray[np.float64]
    multipliers: NDArray[np.complex128]
    spectral_radius: NDArray[np.float64]
    largest_exponent: NDArray[np.float64]
    margin: NDArray[np.float64]
    verdicts: NDArray[np.int64]
    regions: NDArray[np.int64]
    region_info: tuple[Region, ...]
    nutation_frequency: float
    slow_frequency: float
    resonances: tuple[Resonance, ...]
    tolerance: float
    complete: bool
    wall_time: float
    resumed: int
    inputs: dict[str, Any] = field(default_factory=dict)
    boundaries: tuple[Boundary, ...] = ()
    boundary_tolerance: float = math.nan

    @property
    def computed(self) -> int:
        return int(np.sum(self.verdicts != NOT_COMPUTED))

    def summary(self) -> dict[str, Any]:
        """A JSON-ready summary: counts, regions with their resonances, boundaries."""
        counts = {name: int(np.sum(self.verdicts == code)) for code, name in VERDICTS.items()}
        return {
            "axis": self.axis,
            "grid": [len(self.amplitudes), len(self.frequencies)],
            "complete": self.complete,
            "cells": counts,
            "nutation_frequency_rad_s": self.nutation_frequency,
            "slow_frequency_rad_s": self.slow_frequency,
            "largest_exponent_1_s": float(np.nanmax(self.largest_exponent))
            if self.computed
            else None,
            "regions": [
                {
                    "index": r.index,
                    "cells": r.cells,
                    "tip_frequency_rad_s": r.tip_frequency,
                    "tip_amplitude": r.tip_amplitude,
                    "resonance": None if r.resonance is None else r.resonance.label,
                    "resonance_kind": None if r.resonance is None else r.resonance.kind,
                    "resonance_frequency_rad_s": None
                    if r.resonance is None
                    else r.resonance.angular_frequency,
                    "largest_exponent_1_s": r.largest_exponent,
                }
                for r in self.region_info
            ],
            "boundaries": [
                {
                    "amplitude": b.amplitude,
                    "frequency_rad_s": b.frequency,
                    "stable_frequency_rad_s": b.stable_frequency,
                    "unstable_frequency_rad_s": b.unstable_frequency,
                }
                for b in self.boundaries
            ],
            "boundary_tolerance_rad_s": None
            if math.isnan(self.boundary_tolerance)
            else self.boundary_tolerance,
            "tolerance": self.tolerance,
            "wall_time_s": self.wall_time,
            "resumed_cells": self.resumed,
        }


def _grid(
    name: str, values: Sequence[float] | NDArray[np.float64], positive: bool
) -> NDArray[np.float64]:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1 or len(arr) == 0:
        raise InputError(f"{name} must be a non-empty list of numbers; got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must be finite numbers; got {arr.tolist()!r}")
    if positive and np.any(arr <= 0.0):
        raise InputError(f"{name} must be positive; got {float(arr.min()):g}")
    if len(arr) > 1 and np.any(np.diff(arr) <= 0.0):
        raise InputError(f"{name} must increase strictly; got {arr.tolist()!r}")
    return arr


def chart_grid(lower: float, upper: float, count: int, name: str) -> NDArray[np.float64]:
    """``count`` evenly spaced values from ``lower`` to ``upper`` (a single value when
    ``count`` is 1, then ``lower`` must equal ``upper`` or ``upper`` is ignored)."""
    if isinstance(count, bool) or not isinstance(count, int | np.integer) or count < 1:
        raise InputError(f"{name} grid size must be a positive integer; got {count!r}")
    if not (math.isfinite(lower) and math.isfinite(upper)):
        raise InputError(f"{name} range must be finite; got {lower!r}..{upper!r}")
    if count > 1 and not upper > lower:
        raise InputError(
            f"{name} range must increase (lower < upper); got {lower:.9g}..{upper:.9g}"
        )
    return np.linspace(lower, upper, count) if count > 1 else np.array([float(lower)])


# --- worker side -------------------------------------------------------------------

_WORKER: dict[str, Any] = {}


def _worker_init(
    template: PeriodicSystem, tolerance: float, slow: tuple[float, float] | None = None
) -> None:
    _WORKER["system"] = template
    _WORKER["flow"] = template.flow(tolerance)
    _WORKER["slow"] = slow


def _pool_worker_init(
    parent: int, template: PeriodicSystem, tolerance: float, slow: tuple[float, float] | None
) -> None:
    """A worker process of the chart: stops with the chart's process (it leaves the
    signals to it), then is set up as :func:`_worker_init`."""
    worker_setup(parent)
    _worker_init(template, tolerance, slow)


def _evaluate(system: PeriodicSystem, flow: VariationalFlow, nu: float, amp: float) -> tuple:
    ps = system.with_excitation(Excitation(system.axis, amp, nu))
    slow = _WORKER.get("slow")
    try:
        if slow is None:
            res: FloquetResult = ps.floquet(flow)
            lam, stable, converged = res.largest_exponent, res.stable, res.converged
        else:
            reduced = ps.slow_floquet(flow, *slow)
            res, lam, stable = reduced.scaled, reduced.largest_exponent, reduced.stable
            converged = reduced.converged
    except FloquetError:
        return (FAILED, np.full(4, np.nan + 0j), math.nan, math.nan, math.nan)
    code = STABLE if stable else (UNSTABLE if converged else NO_PERIODIC_MOTION)
    return (code, res.multipliers, res.spectral_radius, lam, res.margin)


def _work(points: list[tuple[int, int, float, float]]) -> list[tuple[int, int, tuple]]:
    system, flow = _WORKER["system"], _WORKER["flow"]
    return [(i, j, _evaluate(system, flow, nu, amp)) for i, j, nu, amp in points]


def _bisect_work(task: tuple[float, float, float, float]) -> tuple[float, float, float, int]:
    """Bisect between a stable and an unstable frequency at one amplitude."""
    amp, stable_nu, unstable_nu, tol = task
    system, flow = _WORKER["system"], _WORKER["flow"]
    n = 0
    while abs(unstable_nu - stable_nu) > tol:
        mid = 0.5 * (stable_nu + unstable_nu)
        code = _evaluate(system, flow, mid, amp)[0]
        n += 1
        if code == STABLE:
            stable_nu = mid
        else:
            unstable_nu = mid
    return amp, stable_nu, unstable_nu, n


# --- checkpoint --------------------------------------------------------------------


def _inputs(
    scenario: Scenario, axis: str, freqs: NDArray[np.float64], amps: NDArray[np.float64], tol: float
) -> dict[str, Any]:
    return {
        "scenario": json.loads(json.dumps(asdict(scenario), default=str)),
        "axis": axis,
        "frequencies_rad_s": freqs.tolist(),
        "amplitudes": amps.tolist(),
        "tolerance": tol,
    }


def _key(inputs: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(inputs, sort_keys=True).encode()).hexdigest()


def _save(path: Path, key: str, arrays: dict[str, NDArray[Any]]) -> None:
    buf = io.BytesIO()
    payload: dict[str, Any] = {"key": np.array(key), **arrays}
    np.savez(buf, **payload)
    atomic_write_bytes(path, buf.getvalue())


def _load(path: Path, key: str) -> dict[str, NDArray[Any]] | None:
    if not path.exists():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            stored = {name: data[name] for name in data.files}
    except (OSError, ValueError) as exc:
        raise InputError(f"checkpoint {path} cannot be read ({exc}); delete it") from None
    if str(stored.get("key")) != key:
        raise InputError(
            f"checkpoint {path} belongs to another chart (other scenario, grid or tolerance); "
            "delete it or name another checkpoint"
        )
    return stored


# --- the chart ---------------------------------------------------------------------


def stability_chart(
    scenario: Scenario,
    axis: str,
    frequencies: Sequence[float] | NDArray[np.float64],
    amplitudes: Sequence[float] | NDArray[np.float64],
    *,
    workers: int | None = None,
    tolerance: float = TOLERANCE,
    checkpoint: str | Path | None = None,
    refine: float | None = None,
    progress: Progress | None = None,
    slow: bool = False,
) -> StabilityChart:
    r"""Floquet verdicts over ``frequencies`` × ``amplitudes`` of an excitation along ``axis``.

    Parameters
    ----------
    scenario
        Instrument, Earth and a ship on a steady course and speed; its own harmonics and
        oscillations are replaced by the excitation.
    axis
        ``"surge"``, ``"sway"``, ``"heave"`` (amplitudes in m/s²) or ``"roll"``,
        ``"pitch"``, ``"yaw"`` (amplitudes in rad).
    frequencies
        Excitation angular frequencies :math:`\nu`, rad/s, increasing.
    amplitudes
        Amplitudes, increasing (zero allowed: the quiet base).
    workers
        Processes (default: every core).  ``1`` computes in this process.
    tolerance
        heyoka's tolerance of each integration over a period.
    checkpoint
        A file (``.npz``) rewritten atomically as results come in; a chart run again
        with the same inputs and file resumes from it.
    refine
        If given, locate every stable/unstable edge along the frequency axis by
        bisection to this tolerance, rad/s.
    progress
        Called as ``progress(done, total)`` as points finish.
    slow
        Analyse every point by :func:`~gyrocompass.analysis.stability.slow_floquet` (an
        equatorial inertia scaled up, the exponent extrapolated back), for excitations far
        below the nutation; ``largest_exponent`` is then the extrapolated one, the
        multipliers those of the scaled instrument.

    Returns
    -------
    StabilityChart
        Interrupted by Ctrl-C, it returns the points computed so far with
        ``complete = False`` (and the checkpoint holds them).
    """
    if axis not in EXCITATION_AXES:
        raise InputError(f"axis must be one of {', '.join(EXCITATION_AXES)}; got {axis!r}")
    freqs = _grid("frequencies", frequencies, positive=True)
    amps = _grid("amplitudes", amplitudes, positive=False)
    if np.any(amps < 0.0):
        raise InputError(f"amplitudes must not be negative; got {float(amps.min()):g}")
    if refine is not None and not (math.isfinite(refine) and refine > 0.0):
        raise InputError(f"refine must be a positive tolerance in rad/s; got {refine!r}")
    if workers is None:
        workers = multiprocessing.cpu_count()
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise InputError(f"workers must be a positive integer; got {workers!r}")
    # Validates the scenario and the excitation's axis and units before any work.
    template = PeriodicSystem.of(scenario, Excitation(axis, float(amps[-1]), float(freqs[0])))  # type: ignore[arg-type]
    w_n, w_s = template.mode_frequencies()
    slow_modes = (w_n, w_s) if slow else None
    if slow and w_n <= SEPARATION * max(float(freqs[-1]), w_s):
        raise InputError(
            f"slow charts need every frequency {SEPARATION:g} times below the nutation "
            f"({w_n:.6g} rad/s); got up to {float(freqs[-1]):.6g} rad/s"
        )

    shape = (len(amps), len(freqs))
    arrays: dict[str, NDArray[Any]] = {
        "verdicts": np.full(shape, NOT_COMPUTED, dtype=np.int64),
        "multipliers": np.full((*shape, 4), np.nan + 0j, dtype=np.complex128),
        "spectral_radius": np.full(shape, np.nan),
        "largest_exponent": np.full(shape, np.nan),
        "margin": np.full(shape, np.nan),
    }
    inputs = {**_inputs(scenario, axis, freqs, amps, tolerance), "slow": slow}
    key = _key(inputs)
    path = None if checkpoint is None else Path(checkpoint)
    resumed = 0
    if path is not None:
        stored = _load(path, key)
        if stored is not None:
            for name in arrays:
                arrays[name] = stored[name].copy()
            resumed = int(np.sum(arrays["verdicts"] != NOT_COMPUTED))

    todo = [
        (i, j, float(freqs[j]), float(amps[i]))
        for i in range(shape[0])
        for j in range(shape[1])
        if arrays["verdicts"][i, j] == NOT_COMPUTED
    ]
    total = shape[0] * shape[1]
    start = time.perf_counter()
    done = total - len(todo)
    last_save = time.perf_counter()

    def store(batch: list[tuple[int, int, tuple]]) -> None:
        nonlocal done, last_save
        for i, j, (code, mu, rho, lam, margin) in batch:
            arrays["verdicts"][i, j] = code
            arrays["multipliers"][i, j] = mu
            arrays["spectral_radius"][i, j] = rho
            arrays["largest_exponent"][i, j] = lam
            arrays["margin"][i, j] = margin
        done += len(batch)
        if progress is not None:
            progress(done, total)
        if path is not None and time.perf_counter() - last_save >= CHECKPOINT_EVERY:
            _save(path, key, arrays)
            last_save = time.perf_counter()

    complete, ended = True, False
    boundaries: tuple[Boundary, ...] = ()
    pool: ProcessPoolExecutor | None = None
    try:
        if workers == 1 or len(todo) <= CHUNK:
            _worker_init(template, tolerance, slow_modes)
            for k in range(0, len(todo), LOCAL_CHUNK):
                store(_work(todo[k : k + LOCAL_CHUNK]))
        else:
            # Compile here, then fork: the workers inherit the imported modules and the
            # compiled code (a fresh interpreter would spend seconds importing heyoka
            # and compiling, per worker).  Without fork, they start afresh.
            template.flow(tolerance)
            method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
            pool = ProcessPoolExecutor(
                max_workers=workers,
                mp_context=multiprocessing.get_context(method),
                initializer=_pool_worker_init,
                initargs=(os.getpid(), template, tolerance, slow_modes),
            )
            futures: set[Future[Any]] = {
                pool.submit(_work, todo[k : k + CHUNK]) for k in range(0, len(todo), CHUNK)
            }
            while futures:
                finished, futures = wait(futures, return_when=FIRST_COMPLETED)
                for fut in finished:
                    store(fut.result())
        if refine is not None:
            boundaries = _refine(arrays["verdicts"], freqs, amps, refine, pool)
        ended = True
    except KeyboardInterrupt:
        complete = False
    finally:
        if pool is not None:
            if ended:
                pool.shutdown(wait=True)
            else:  # stop now: the points under way are lost, those sent back are kept
                end_workers(pool)
        if path is not None:
            _save(path, key, arrays)

    regions, info = _regions(arrays["verdicts"], arrays["largest_exponent"], freqs, amps, w_n, w_s)
    return StabilityChart(
        axis=axis,
        frequencies=freqs,
        amplitudes=amps,
        multipliers=arrays["multipliers"],
        spectral_radius=arrays["spectral_radius"],
        largest_exponent=arrays["largest_exponent"],
        margin=arrays["margin"],
        verdicts=arrays["verdicts"],
        regions=regions,
        region_info=info,
        nutation_frequency=w_n,
        slow_frequency=w_s,
        resonances=resonances(w_n, w_s),
        tolerance=tolerance,
        complete=complete and not np.any(arrays["verdicts"] == NOT_COMPUTED),
        wall_time=time.perf_counter() - start,
        resumed=resumed,
        inputs=inputs,
        boundaries=boundaries,
        boundary_tolerance=math.nan if refine is None else refine,
    )


def _refine(
    verdicts: NDArray[np.int64],
    freqs: NDArray[np.float64],
    amps: NDArray[np.float64],
    tol: float,
    pool: ProcessPoolExecutor | None,
) -> tuple[Boundary, ...]:
    """Bisect every stable/unstable pair of neighbouring cells along the frequency axis."""
    tasks = []
    for i in range(len(amps)):
        for j in range(len(freqs) - 1):
            a, b = verdicts[i, j], verdicts[i, j + 1]
            if {int(a), int(b)} == {STABLE, UNSTABLE}:
                s, u = (freqs[j], freqs[j + 1]) if a == STABLE else (freqs[j + 1], freqs[j])
                tasks.append((float(amps[i]), float(s), float(u), tol))
    if pool is None:  # this process was set up by the chart itself
        results = [_bisect_work(t) for t in tasks]
    else:
        results = list(pool.map(_bisect_work, tasks))
    return tuple(Boundary(a, 0.5 * (s + u), s, u, n) for a, s, u, n in results)


def _regions(
    verdicts: NDArray[np.int64],
    exponents: NDArray[np.float64],
    freqs: NDArray[np.float64],
    amps: NDArray[np.float64],
    w_n: float,
    w_s: float,
) -> tuple[NDArray[np.int64], tuple[Region, ...]]:
    # Loaded here: the package's other users (the paper's claims) never label regions,
    # and scipy.ndimage takes a tenth of a second to import.
    from scipy import ndimage

    unstable = (verdicts == UNSTABLE) | (verdicts == NO_PERIODIC_MOTION)
    labels, count = ndimage.label(unstable)
    candidates = resonances(w_n, w_s)
    info = []
    for k in range(1, count + 1):
        rows, cols = np.nonzero(labels == k)
        i = int(rows.min())
        at_tip = np.sort(cols[rows == i])
        j = int(at_tip[len(at_tip) // 2])
        nu = float(freqs[j])
        lam = exponents[rows, cols]
        info.append(
            Region(
                index=k,
                cells=len(rows),
                tip_frequency=nu,
                tip_amplitude=float(amps[i]),
                resonance=nearest_resonance(nu, candidates),
                largest_exponent=float(np.nanmax(lam)) if np.any(np.isfinite(lam)) else math.nan,
            )
        )
    return labels.astype(np.int64), tuple(info)
