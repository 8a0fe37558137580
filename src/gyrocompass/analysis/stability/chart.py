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

import contextlib
import math
import multiprocessing
import os
import time
import warnings
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass._processes import end_workers, worker_setup
from gyrocompass.analysis.stability.checkpoint import (
    FAILED,
    NO_PERIODIC_MOTION,
    NOT_COMPUTED,
    STABLE,
    UNSTABLE,
    VERDICTS,
    CheckpointError,
    _inputs,
    _key,
    _load,
    _save,
    _UnsavedError,
)
from gyrocompass.analysis.stability.monodromy import FloquetError, FloquetResult, VariationalFlow
from gyrocompass.analysis.stability.periodic import (
    EXCITATION_AXES,
    SEPARATION,
    TOLERANCE,
    Excitation,
    PeriodicSystem,
)
from gyrocompass.model import InputError, Scenario

Progress = Callable[[int, int], None]

# Points per task handed to a worker, and the least time between checkpoint writes.
CHUNK = 16
LOCAL_CHUNK = 4  # in this process: progress (and Ctrl-C) seen every few points
CHECKPOINT_EVERY = 2.0
# A checkpoint is written again only after this many times as long as the last write
# took, so that a large chart spends at most a tenth of its time rewriting it.
CHECKPOINT_SHARE = 10.0
# Tasks waiting per worker: the pool is kept fed while the points not yet handed out
# stay indices into the chart's arrays, not queued Python objects.
IN_FLIGHT = 2
MAX_ORDER = 3
#: Most cells of a chart: its arrays take about :data:`CELL_BYTES` each (2000 x 2000
#: cells, 0.4 GB), finer than any figure of it shows.
MAX_CHART_CELLS = 4_000_000
#: Bytes of the chart's arrays per cell: four complex multipliers, three reals, the
#: verdict and the region label.
CELL_BYTES = 4 * 16 + 3 * 8 + 8 + 8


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


def finest_refinement(frequency: float) -> float:
    """The finest bisection tolerance at ``frequency`` (rad/s): four units in the last
    place, below which the midpoint of a bracket is one of its ends."""
    return 4.0 * math.ulp(abs(frequency))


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


def _tasks(
    verdicts: NDArray[np.int64], freqs: NDArray[np.float64], amps: NDArray[np.float64], size: int
) -> Iterator[list[tuple[int, int, float, float]]]:
    """The cells not computed yet, ``size`` at a time, as ``(i, j, nu, amplitude)``,
    made as they are asked for (a row of the grid at a time)."""
    batch: list[tuple[int, int, float, float]] = []
    for i in range(len(amps)):
        for j in np.flatnonzero(verdicts[i] == NOT_COMPUTED):
            batch.append((i, int(j), float(freqs[j]), float(amps[i])))
            if len(batch) == size:
                yield batch
                batch = []
    if batch:
        yield batch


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
        with the same inputs and file resumes from it.  A damaged one (unreadable, or
        arrays of the wrong shape or content) is said so in a :class:`UserWarning` and
        its points are computed again.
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

    Raises
    ------
    InputError
        Bad inputs, or a checkpoint of another chart; before any work.
    CheckpointError
        The checkpoint could not be written: the chart stops there (the message says
        how many points the file holds).  Only its last write failing, once every
        point is computed, is a :class:`UserWarning` and the chart is returned.
    """
    if axis not in EXCITATION_AXES:
        raise InputError(f"axis must be one of {', '.join(EXCITATION_AXES)}; got {axis!r}")
    freqs = _grid("frequencies", frequencies, positive=True)
    amps = _grid("amplitudes", amplitudes, positive=False)
    if np.any(amps < 0.0):
        raise InputError(f"amplitudes must not be negative; got {float(amps.min()):g}")
    if refine is not None and not (math.isfinite(refine) and refine > 0.0):
        raise InputError(f"refine must be a positive tolerance in rad/s; got {refine!r}")
    if refine is not None and refine < finest_refinement(float(freqs[-1])):
        # Finer than the numbers can tell apart: the bisection would never end.
        raise InputError(
            f"refine must be at least {finest_refinement(float(freqs[-1])):.3g} rad/s, what "
            f"floating point resolves at {float(freqs[-1]):.9g} rad/s; got {refine:.3g}"
        )
    cells = len(freqs) * len(amps)
    if cells > MAX_CHART_CELLS:
        raise InputError(
            f"frequencies x amplitudes must be at most {MAX_CHART_CELLS:,} cells (about "
            f"{MAX_CHART_CELLS * CELL_BYTES / 1e9:.1f} GB of arrays); got {len(freqs):,} x "
            f"{len(amps):,} = {cells:,}"
        )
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
        stored = _load(path, key, arrays)
        if stored is not None:
            for name in arrays:
                arrays[name] = stored[name].copy()
            resumed = int(np.sum(arrays["verdicts"] != NOT_COMPUTED))

    total = shape[0] * shape[1]
    start = time.perf_counter()
    done = resumed
    remaining = total - done
    last_save, save_interval = time.perf_counter(), CHECKPOINT_EVERY
    saved = resumed  # points the checkpoint holds
    save_error: OSError | None = None

    def save() -> None:
        nonlocal saved, save_error
        assert path is not None
        try:
            _save(path, key, arrays)
        except OSError as exc:
            save_error = save_error or exc
            raise _UnsavedError from None
        saved = int(np.sum(arrays["verdicts"] != NOT_COMPUTED))

    def store(batch: list[tuple[int, int, tuple]]) -> None:
        nonlocal done, last_save, save_interval
        for i, j, (code, mu, rho, lam, margin) in batch:
            arrays["verdicts"][i, j] = code
            arrays["multipliers"][i, j] = mu
            arrays["spectral_radius"][i, j] = rho
            arrays["largest_exponent"][i, j] = lam
            arrays["margin"][i, j] = margin
        done += len(batch)
        if progress is not None:
            progress(done, total)
        if path is not None and time.perf_counter() - last_save >= save_interval:
            took = time.perf_counter()
            save()
            last_save = time.perf_counter()
            save_interval = max(CHECKPOINT_EVERY, CHECKPOINT_SHARE * (last_save - took))

    complete, ended = True, False
    boundaries: tuple[Boundary, ...] = ()
    pool: ProcessPoolExecutor | None = None
    try:
        if workers == 1 or remaining <= CHUNK:
            _worker_init(template, tolerance, slow_modes)
            for points in _tasks(arrays["verdicts"], freqs, amps, LOCAL_CHUNK):
                store(_work(points))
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
            tasks = _tasks(arrays["verdicts"], freqs, amps, CHUNK)
            futures: set[Future[Any]] = set()
            while True:
                # A few tasks per worker at a time: memory does not grow with the grid.
                for points in tasks:
                    futures.add(pool.submit(_work, points))
                    if len(futures) >= IN_FLIGHT * workers:
                        break
                if not futures:
                    break
                finished, futures = wait(futures, return_when=FIRST_COMPLETED)
                for fut in finished:
                    store(fut.result())
        if refine is not None:
            boundaries = _refine(arrays["verdicts"], freqs, amps, refine, pool)
        ended = True
    except (KeyboardInterrupt, _UnsavedError):
        complete = False
    finally:
        if pool is not None:
            if ended:
                pool.shutdown(wait=True)
            else:  # stop now: the points under way are lost, those sent back are kept
                end_workers(pool)
        if path is not None:
            with contextlib.suppress(_UnsavedError):  # the failure is reported below
                save()
    if save_error is not None and complete:  # only the last write failed: nothing is lost
        warnings.warn(
            f"the checkpoint {path} could not be written ({save_error.strerror}); "
            "the chart is complete without it",
            UserWarning,
            stacklevel=2,
        )
    elif save_error is not None:
        raise CheckpointError(
            save_error.errno,
            f"the checkpoint {path} could not be written ({save_error.strerror}); the chart "
            f"stopped after {int(np.sum(arrays['verdicts'] != NOT_COMPUTED))} of {total} points; "
            + (
                f"the checkpoint holds {saved} of them, which a rerun resumes from"
                if saved
                else "none could be kept"
            ),
        )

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
    labels, _ = ndimage.label(unstable)
    candidates = resonances(w_n, w_s)
    info = []
    # Each region looked at inside its bounding box: a noisy chart of many regions
    # costs the cells once, not once per region.
    for k, box in enumerate(ndimage.find_objects(labels), start=1):
        assert box is not None  # labels run from 1 to count without gaps
        rows, cols = np.nonzero(labels[box] == k)
        rows, cols = rows + box[0].start, cols + box[1].start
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
