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
import time
import warnings
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.stability.checkpoint import (
    NO_PERIODIC_MOTION,
    NOT_COMPUTED,
    STABLE,
    UNDECIDED,
    UNSTABLE,
    VERDICTS,
    CheckpointError,
    _inputs,
    _key,
    _load,
    _save,
    _UnsavedError,
)
from gyrocompass.analysis.stability.grid import (
    CELL_BYTES,
    MAX_CHART_CELLS,
    ChartPlan,
    chart_grid,
    chart_plan,
    finest_refinement,
)
from gyrocompass.analysis.stability.periodic import TOLERANCE
from gyrocompass.analysis.stability.pool import (
    CHUNK,
    compute_here,
    compute_pooled,
    refine_edges,
    start_pool,
    stop_pool,
)
from gyrocompass.analysis.stability.regions import (
    Boundary,
    Region,
    Resonance,
    label_regions,
    nearest_resonance,
    resonances,
)
from gyrocompass.model import Scenario

__all__ = [
    "CELL_BYTES",
    "MAX_CHART_CELLS",
    "NOT_COMPUTED",
    "NO_PERIODIC_MOTION",
    "STABLE",
    "UNDECIDED",
    "UNSTABLE",
    "VERDICTS",
    "Boundary",
    "CheckpointError",
    "Progress",
    "Region",
    "Resonance",
    "StabilityChart",
    "chart_grid",
    "finest_refinement",
    "nearest_resonance",
    "resonances",
    "stability_chart",
]

Progress = Callable[[int, int], None]

# The least time between checkpoint writes.
CHECKPOINT_EVERY = 2.0
# A checkpoint is written again only after this many times as long as the last write
# took, so that a large chart spends at most a tenth of its time rewriting it.
CHECKPOINT_SHARE = 10.0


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
    exponent_error
        The exponent's error bar, 1/s: the margin as an exponent, or the slow
        analysis's error bar (:attr:`~gyrocompass.analysis.stability.SlowFloquetResult.
        exponent_error`).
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
    exponent_error: NDArray[np.float64]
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
            "slow_method": self.inputs.get("slow_method"),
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
    slow_method: str = "reduced",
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
        bisection to this tolerance, rad/s (an undecided point counts as not stable:
        the edge found is that of the points known to be stable).
    progress
        Called as ``progress(done, total)`` as points finish.
    slow
        Analyse every point by :func:`~gyrocompass.analysis.stability.slow_floquet`, for
        excitations far below the nutation: ``largest_exponent``, ``spectral_radius`` and
        ``exponent_error`` are the real instrument's, the multipliers its north-seeking
        pair (the nutation pair's are NaN), and a cell whose error bar straddles zero is
        ``UNDECIDED``.
    slow_method
        The slow analysis's method: ``"reduced"`` (the reduced model) or ``"scaled"``
        (the scaled inertia, extrapolated).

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
    plan = chart_plan(
        scenario, axis, frequencies, amplitudes, workers, refine, slow, slow_method, tolerance
    )
    inputs = {**_inputs(scenario, axis, plan.freqs, plan.amps, tolerance), "slow": slow}
    if slow:
        inputs["slow_method"] = slow_method
    path = None if checkpoint is None else Path(checkpoint)
    recorder = _Recorder(plan, path, _key(inputs), progress)
    outcome = _compute(plan, recorder, tolerance, refine)
    recorder.report(outcome.complete)
    return _assemble(plan, recorder, outcome, tolerance, refine, inputs)


class _Recorder:
    """A chart's arrays as results come in: resumed from the checkpoint, stored, reported
    to ``progress`` and written back to the checkpoint now and then."""

    def __init__(
        self, plan: ChartPlan, path: Path | None, key: str, progress: Progress | None
    ) -> None:
        shape = (len(plan.amps), len(plan.freqs))
        self.arrays: dict[str, NDArray[Any]] = {
            "verdicts": np.full(shape, NOT_COMPUTED, dtype=np.int64),
            "multipliers": np.full((*shape, 4), np.nan + 0j, dtype=np.complex128),
            "spectral_radius": np.full(shape, np.nan),
            "largest_exponent": np.full(shape, np.nan),
            "margin": np.full(shape, np.nan),
            "exponent_error": np.full(shape, np.nan),
        }
        self.path, self.key, self.progress = path, key, progress
        self.resumed = 0
        if path is not None:
            stored = _load(path, key, self.arrays)
            if stored is not None:
                for name in self.arrays:
                    self.arrays[name] = stored[name].copy()
                self.resumed = int(np.sum(self.arrays["verdicts"] != NOT_COMPUTED))
        self.total = shape[0] * shape[1]
        self.start = time.perf_counter()
        self.done = self.resumed
        self.remaining = self.total - self.done
        self.last_save, self.save_interval = time.perf_counter(), CHECKPOINT_EVERY
        self.saved = self.resumed  # points the checkpoint holds
        self.save_error: OSError | None = None

    def save(self) -> None:
        """Write the checkpoint; a failure is kept for :meth:`report`."""
        assert self.path is not None
        try:
            _save(self.path, self.key, self.arrays)
        except OSError as exc:
            self.save_error = self.save_error or exc
            raise _UnsavedError from None
        self.saved = int(np.sum(self.arrays["verdicts"] != NOT_COMPUTED))

    def store(self, batch: list[tuple[int, int, tuple]]) -> None:
        """Keep a batch of evaluated points."""
        arrays = self.arrays
        for i, j, (code, mu, rho, lam, margin, error) in batch:
            arrays["verdicts"][i, j] = code
            arrays["multipliers"][i, j] = mu
            arrays["spectral_radius"][i, j] = rho
            arrays["largest_exponent"][i, j] = lam
            arrays["margin"][i, j] = margin
            arrays["exponent_error"][i, j] = error
        self.done += len(batch)
        if self.progress is not None:
            self.progress(self.done, self.total)
        if self.path is not None and time.perf_counter() - self.last_save >= self.save_interval:
            took = time.perf_counter()
            self.save()
            self.last_save = time.perf_counter()
            self.save_interval = max(CHECKPOINT_EVERY, CHECKPOINT_SHARE * (self.last_save - took))

    def report(self, complete: bool) -> None:
        """Say that the checkpoint could not be written: a warning if nothing is lost,
        else :class:`CheckpointError`."""
        save_error, path = self.save_error, self.path
        if save_error is not None and complete:  # only the last write failed: nothing is lost
            warnings.warn(
                f"the checkpoint {path} could not be written ({save_error.strerror}); "
                "the chart is complete without it",
                UserWarning,
                stacklevel=3,
            )
        elif save_error is not None:
            computed = int(np.sum(self.arrays["verdicts"] != NOT_COMPUTED))
            raise CheckpointError(
                save_error.errno,
                f"the checkpoint {path} could not be written ({save_error.strerror}); the "
                f"chart stopped after {computed} of {self.total} points; "
                + (
                    f"the checkpoint holds {self.saved} of them, which a rerun resumes from"
                    if self.saved
                    else "none could be kept"
                ),
            )


@dataclass(frozen=True)
class _Outcome:
    """How a chart's computation ended: ``complete`` unless stopped, and its edges."""

    complete: bool
    boundaries: tuple[Boundary, ...]


def _compute(
    plan: ChartPlan, recorder: _Recorder, tolerance: float, refine: float | None
) -> _Outcome:
    """Evaluate the points not computed yet (here or on a pool), then refine the edges;
    Ctrl-C or a failed checkpoint write stops it with what was computed."""
    verdicts = recorder.arrays["verdicts"]
    complete, ended = True, False
    boundaries: tuple[Boundary, ...] = ()
    pool: ProcessPoolExecutor | None = None
    try:
        if plan.workers == 1 or recorder.remaining <= CHUNK:
            compute_here(
                plan.template,
                tolerance,
                plan.slow,
                verdicts,
                plan.freqs,
                plan.amps,
                recorder.store,
            )
        else:
            pool = start_pool(plan.template, tolerance, plan.slow, plan.workers)
            compute_pooled(pool, plan.workers, verdicts, plan.freqs, plan.amps, recorder.store)
        if refine is not None:
            boundaries = refine_edges(verdicts, plan.freqs, plan.amps, refine, pool)
        ended = True
    except (KeyboardInterrupt, _UnsavedError):
        complete = False
    finally:
        if pool is not None:
            stop_pool(pool, ended)
        if recorder.path is not None:
            with contextlib.suppress(_UnsavedError):  # the failure is reported after
                recorder.save()
    return _Outcome(complete, boundaries)


def _assemble(
    plan: ChartPlan,
    recorder: _Recorder,
    outcome: _Outcome,
    tolerance: float,
    refine: float | None,
    inputs: dict[str, Any],
) -> StabilityChart:
    """The chart of the computed arrays, its unstable regions labelled."""
    arrays = recorder.arrays
    w_n, w_s = plan.w_n, plan.w_s
    regions, info = label_regions(
        arrays["verdicts"], arrays["largest_exponent"], plan.freqs, plan.amps, w_n, w_s
    )
    return StabilityChart(
        axis=plan.axis,
        frequencies=plan.freqs,
        amplitudes=plan.amps,
        multipliers=arrays["multipliers"],
        spectral_radius=arrays["spectral_radius"],
        largest_exponent=arrays["largest_exponent"],
        margin=arrays["margin"],
        exponent_error=arrays["exponent_error"],
        verdicts=arrays["verdicts"],
        regions=regions,
        region_info=info,
        nutation_frequency=w_n,
        slow_frequency=w_s,
        resonances=resonances(w_n, w_s),
        tolerance=tolerance,
        complete=outcome.complete and not np.any(arrays["verdicts"] == NOT_COMPUTED),
        wall_time=time.perf_counter() - recorder.start,
        resumed=recorder.resumed,
        inputs=inputs,
        boundaries=outcome.boundaries,
        boundary_tolerance=math.nan if refine is None else refine,
    )
