"""The mean drift of the spin axis measured on the exact (numerical) solution.

A drift rate is the least-squares slope of :math:`\\alpha(t)` or :math:`\\beta(t)` over a
window of whole nutation periods, with the nutation and its harmonics fitted at the same
time: a bare straight-line fit to an oscillation of amplitude :math:`A` over a window
:math:`T` is biased by up to :math:`\\sim 6A/(\\omega_0T^2)`, far above the
second-order drifts.  Resonant terms of the second approximation grow like
:math:`t\\cos\\omega_0t`, so those are fitted too.

Three runs from the same initial angles isolate the parts of the drift
(:func:`exact_drift`): the scenario's run (rates :math:`\\nu`), the run with zero rates,
and the run with the rates reversed (:math:`-\\nu`).  The *nutation* part is run minus
zero-rate run; its *even* part :math:`\\tfrac12[x(\\nu) + x(-\\nu)] - x(0)` is quadratic
in the rates (the averaged second-order drift), its *odd* part
:math:`\\tfrac12[x(\\nu) - x(-\\nu)]` linear (the stiffness acting on the offset of the
nutation centre).  Subtracting whole runs removes the common zeroth-order precession and
its own nutation exactly, and with them most of the integration error.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray
from threadpoolctl import threadpool_limits

from gyrocompass.analysis.approximation import first_approximation
from gyrocompass.analysis.approximation.averaging import second_approximation
from gyrocompass.model import InitialState, InputError, Scenario, SimulationSettings
from gyrocompass.solvers import simulate

#: Samples per nutation period of the default output step.
SAMPLES_PER_PERIOD = 16
#: Largest number of samples :func:`exact_drift` takes per run.
MAX_SAMPLES = 4_000_000


@dataclass(frozen=True)
class DriftFit:
    """Least-squares slope of one signal with its uncertainty.

    Attributes
    ----------
    slope
        The mean drift rate, rad/s.
    uncertainty
        The larger of ``formal_uncertainty`` and ``window_spread``, rad/s.
    formal_uncertainty
        Standard error of the slope from the residuals (as if they were noise), rad/s.
    window_spread
        Standard deviation of the slopes fitted on ``windows`` consecutive sub-windows,
        over :math:`\\sqrt{\\text{windows}}`, rad/s: it catches deterministic residual
        structure (curvature, unmodelled harmonics) that the formal error does not.
    windows
        Number of sub-windows.
    offset
        The fitted value at :math:`t = t_0`, rad.
    rms_residual
        Root-mean-square residual of the fit, rad.
    frequencies
        The angular frequencies fitted besides the line, rad/s.
    """

    slope: float
    uncertainty: float
    formal_uncertainty: float
    window_spread: float
    windows: int
    offset: float
    rms_residual: float
    frequencies: tuple[float, ...]


def _design(
    t: NDArray[np.float64], frequencies: Sequence[float], secular: float | None
) -> NDArray[np.float64]:
    cols = [np.ones_like(t), t]
    for w in frequencies:
        cols += [np.cos(w * t), np.sin(w * t)]
    if secular is not None:
        cols += [t * np.cos(secular * t), t * np.sin(secular * t)]
    return np.column_stack(cols)


def _lstsq(
    t: NDArray[np.float64],
    signals: NDArray[np.float64],
    frequencies: Sequence[float],
    secular: float | None,
) -> NDArray[np.float64]:
    """Slope, its formal standard error, offset and rms residual of each column of
    ``signals`` (rows: the four, columns: the signals).

    Notes
    -----
    One Householder factorisation of the design matrix :math:`A` bordered by the signals,
    :math:`[A\\;X] = Q\\begin{pmatrix}R & Q_1^TX\\\\ 0 & R_{22}\\end{pmatrix}`,
    serves every signal: only the triangular factor is formed (no :math:`Q`), the
    coefficients are :math:`R^{-1}Q_1^TX` and the residual of column :math:`j` has the
    norm of column :math:`j` of the block below :math:`Q_1^TX`, exactly as a
    least-squares solve of each signal alone would give.
    """
    tc = t - t[0]
    a_mat = _design(tc, frequencies, secular)
    n, k = a_mat.shape
    # Column scaling keeps the factorisation well conditioned (t spans many periods).
    scale = np.max(np.abs(a_mat), axis=0)
    scale[scale == 0.0] = 1.0
    r_full = np.asarray(np.linalg.qr(np.column_stack([a_mat / scale, signals]), mode="r"))
    r = r_full[:k, :k]
    coef = sla.solve_triangular(r, r_full[:k, k:]) / scale[:, None]
    rss = np.sum(r_full[k:, k:] ** 2, axis=0)
    rinv = sla.solve_triangular(r, np.eye(k))
    var_slope = float(rinv[1] @ rinv[1]) / scale[1] ** 2
    s2 = rss / max(n - k, 1)
    return np.vstack([coef[1], np.sqrt(np.maximum(s2 * var_slope, 0.0)), coef[0], np.sqrt(rss / n)])


def fit_drift(
    t: ArrayLike,
    x: ArrayLike,
    *,
    frequency: float | None = None,
    harmonics: int = 3,
    windows: int = 4,
) -> DriftFit:
    """Fit :math:`x(t) = c_0 + \\dot x\\,t + \\sum_{k\\le K}(a_k\\cos k\\omega t +
    b_k\\sin k\\omega t) + t(p\\cos\\omega t + s\\sin\\omega t)` by least squares.

    Parameters
    ----------
    t, x
        Samples (s, rad); ``t`` increasing.
    frequency
        :math:`\\omega`, rad/s, the nutation frequency (``None``: a straight line only).
    harmonics
        :math:`K`, the number of harmonics of :math:`\\omega` fitted.
    windows
        Number of consecutive sub-windows for the spread estimate (at least 2).

    Returns
    -------
    DriftFit

    Raises
    ------
    InputError
        If the arrays differ in shape, have fewer than 32 samples per sub-window, or the
        times do not increase.
    """
    return fit_drifts(t, [x], frequency=frequency, harmonics=harmonics, windows=windows)[0]


def fit_drifts(
    t: ArrayLike,
    signals: Sequence[ArrayLike],
    *,
    frequency: float | None = None,
    harmonics: int = 3,
    windows: int = 4,
) -> tuple[DriftFit, ...]:
    """:func:`fit_drift` of several signals sampled at the same times ``t``.

    The design matrix of the window and of each sub-window is factorised once for all
    the signals.
    """
    tt = np.asarray(t, dtype=float)
    xs = [np.asarray(x, dtype=float) for x in signals]
    for xx in xs:
        if tt.ndim != 1 or tt.shape != xx.shape:
            raise InputError(
                f"fit_drift needs two 1-D arrays of equal length; got shapes {tt.shape}, {xx.shape}"
            )
    if windows < 2:
        raise InputError(f"windows must be at least 2; got {windows}")
    if harmonics < 0:
        raise InputError(f"harmonics must not be negative; got {harmonics}")
    if len(tt) < 32 * windows:
        raise InputError(
            f"fit_drift needs at least {32 * windows} samples for {windows} windows; got {len(tt)}"
        )
    x_mat = np.column_stack(xs)
    if np.any(np.diff(tt) <= 0.0) or not np.all(np.isfinite(tt)) or not np.all(np.isfinite(x_mat)):
        raise InputError("fit_drift needs finite samples at increasing times")
    if frequency is not None and not (math.isfinite(frequency) and frequency > 0.0):
        raise InputError(f"frequency must be a positive number of rad/s; got {frequency!r}")
    freqs = [] if frequency is None else [k * frequency for k in range(1, harmonics + 1)]
    secular = frequency
    edges = np.linspace(0, len(tt), windows + 1).astype(int)
    # A factorisation of a tall matrix of a few tens of columns is fastest on one core:
    # BLAS threads only contend (tenfold slower on a shared two-core machine).
    with threadpool_limits(limits=1, user_api="blas"):
        whole = _lstsq(tt, x_mat, freqs, secular)
        sub = np.array(
            [_lstsq(tt[i:j], x_mat[i:j], freqs, secular)[0] for i, j in itertools.pairwise(edges)]
        )
    spread = np.std(sub, axis=0, ddof=1) / math.sqrt(windows)
    return tuple(
        DriftFit(
            slope=float(whole[0, j]),
            uncertainty=max(float(whole[1, j]), float(spread[j])),
            formal_uncertainty=float(whole[1, j]),
            window_spread=float(spread[j]),
            windows=windows,
            offset=float(whole[2, j]),
            rms_residual=float(whole[3, j]),
            frequencies=tuple(freqs),
        )
        for j in range(len(xs))
    )


@dataclass(frozen=True, eq=False)
class DriftMeasurement:
    """Drift rates measured on three runs (see the module notes); rad/s.

    Attributes
    ----------
    source
        ``"exact"`` (the full equations integrated), ``"first approximation"`` or
        ``"second approximation"`` (the same measurement on an approximate solution).
    alpha, beta
        Slopes of the scenario's run.
    alpha_zero, beta_zero
        Slopes of the run from the same angles with zero initial rates.
    alpha_nutation, beta_nutation
        Slopes of (run − zero-rate run).
    alpha_even, beta_even
        Slopes of :math:`\\tfrac12[x(\\nu) + x(-\\nu)] - x(0)`: the part even in
        the rates (quadratic at leading order).
    alpha_odd, beta_odd
        Slopes of :math:`\\tfrac12[x(\\nu) - x(-\\nu)]`: the part odd in the rates
        (linear at leading order).
    duration, output_step
        The window (from 0) and the sampling step, s.
    tolerance, solver
        The integrator's (``None`` for an approximation).
    nutation_frequency
        The frequency fitted with its harmonics, rad/s.
    wall_time
        Time to compute the three runs, s.
    """

    source: str
    alpha: DriftFit
    beta: DriftFit
    alpha_zero: DriftFit
    beta_zero: DriftFit
    alpha_nutation: DriftFit
    beta_nutation: DriftFit
    alpha_even: DriftFit
    beta_even: DriftFit
    alpha_odd: DriftFit
    beta_odd: DriftFit
    duration: float
    output_step: float
    tolerance: float | None
    solver: str | None
    nutation_frequency: float
    wall_time: float


def _variants(scenario: Scenario) -> tuple[Scenario, Scenario, Scenario]:
    """The scenario with its initial rates, with zero rates, and with them reversed."""
    init = scenario.initial
    return tuple(  # type: ignore[return-value]
        replace(
            scenario,
            initial=InitialState(
                init.alpha, init.beta, sign * init.alpha_rate, sign * init.beta_rate
            ),
        )
        for sign in (1.0, 0.0, -1.0)
    )


def _grid(
    scenario: Scenario, duration: float | None, output_step: float | None, windows: int
) -> tuple[float, float, float]:
    """Window, step and nutation frequency, validated."""
    if not isinstance(scenario, Scenario):
        raise InputError(f"scenario must be a gyrocompass.Scenario; got {type(scenario).__name__}")
    if windows < 2:
        raise InputError(f"windows must be at least 2; got {windows}")
    omega = first_approximation(scenario).nutation_frequency
    period = 2.0 * math.pi / omega
    t_end = scenario.simulation.duration if duration is None else float(duration)
    if not (math.isfinite(t_end) and t_end > 0.0):
        raise InputError(f"duration must be a positive number of seconds; got {duration!r}")
    step = period / SAMPLES_PER_PERIOD if output_step is None else float(output_step)
    if not (math.isfinite(step) and step > 0.0):
        raise InputError(f"output_step must be a positive number of seconds; got {output_step!r}")
    if step > period / 4.0:
        raise InputError(
            "output_step must resolve the nutation (at most a quarter of its period "
            f"{period:.6g} s); got {step:g} s"
        )
    n = t_end / step
    if n > MAX_SAMPLES:
        raise InputError(
            f"drift window needs {n:.3g} samples per run at {step:.3g} s, more than "
            f"{MAX_SAMPLES}; use a shorter duration"
        )
    if t_end < 4.0 * windows * period:
        raise InputError(
            f"duration must span at least {4 * windows} nutation periods "
            f"({4 * windows * period:.4g} s); got {t_end:g} s"
        )
    return t_end, step, omega


def _measure(
    source: str,
    t: NDArray[np.float64],
    runs: Sequence[tuple[NDArray[np.float64], NDArray[np.float64]]],
    omega: float,
    windows: int,
    **info: object,
) -> DriftMeasurement:
    (ra, rb), (za, zb), (va, vb) = runs
    parts = ("", "_zero", "_nutation", "_even", "_odd")
    names = [f"{q}{part}" for part in parts for q in ("alpha", "beta")]
    signals = [ra, rb, za, zb, ra - za, rb - zb]
    signals += [0.5 * (ra + va) - za, 0.5 * (rb + vb) - zb, 0.5 * (ra - va), 0.5 * (rb - vb)]
    fits = fit_drifts(t, signals, frequency=omega, windows=windows)
    return DriftMeasurement(
        source=source,
        **dict(zip(names, fits, strict=True)),  # type: ignore[arg-type]
        nutation_frequency=omega,
        **info,  # type: ignore[arg-type]
    )


def exact_drift(
    scenario: Scenario,
    *,
    duration: float | None = None,
    output_step: float | None = None,
    tolerance: float = 1e-16,
    solver: str = "taylor",
    windows: int = 4,
) -> DriftMeasurement:
    """Measure the mean drift of the exact solution and its nutation parts.

    Parameters
    ----------
    scenario
        Instrument, base motion, initial state; its voyage is integrated as it is.
    duration
        Window, s (default the scenario's duration).  It should span many nutation
        periods and be short against the slow (north-seeking) period.
    output_step
        Sampling step, s (default: :data:`SAMPLES_PER_PERIOD` samples per nutation
        period).
    tolerance
        Relative tolerance of the integrator (default the tightest, 1e-16: the
        second-order drifts are small).
    solver
        ``"taylor"`` (default), ``"dop853"`` or ``"radau"``.
    windows
        Sub-windows for the uncertainty (see :class:`DriftFit`).

    Returns
    -------
    DriftMeasurement

    Raises
    ------
    InputError
        If the window would need more than :data:`MAX_SAMPLES` samples, or a setting is
        invalid (checked before any integration).
    """
    SimulationSettings(duration=1.0, solver=solver, tolerance=tolerance)  # validates both
    t_end, step, omega = _grid(scenario, duration, output_step, windows)
    runs, wall = [], 0.0
    t: NDArray[np.float64] = np.empty(0)
    for s in _variants(scenario):
        tr = simulate(s, duration=t_end, output_step=step, solver=solver, tolerance=tolerance)
        if not tr.completed:
            raise RuntimeError(f"exact run for the drift did not complete: {tr.message}")
        runs.append((tr.alpha, tr.beta))
        wall += tr.wall_time
        t = tr.t
    return _measure(
        "exact",
        t,
        runs,
        omega,
        windows,
        duration=t_end,
        output_step=step,
        tolerance=tolerance,
        solver=solver,
        wall_time=wall,
    )


def approximate_drift(
    scenario: Scenario,
    *,
    order: int = 2,
    corrected: bool = True,
    duration: float | None = None,
    output_step: float | None = None,
    windows: int = 4,
) -> DriftMeasurement:
    """The measurement of :func:`exact_drift` made on the first or second approximation.

    It predicts the slopes over the same window, so that the slow evolution within the
    window (the first-order centre drifting under the stiffness, the mean forcing
    changing with it) is counted as it is in the exact measurement; the averaged
    formulas of :func:`~gyrocompass.analysis.approximation.averaging.averaged_drift` are the rates
    at :math:`t = 0`.

    Parameters
    ----------
    order
        1 or 2.
    corrected
        Expand about the steady precession (default) or about rest.
    duration, output_step, windows
        As for :func:`exact_drift`.
    """
    if order not in (1, 2):
        raise InputError(f"order must be 1 or 2; got {order!r}")
    t_end, step, omega = _grid(scenario, duration, output_step, windows)
    n = math.floor(t_end / step + 1e-9) + 1
    t = np.arange(n, dtype=np.float64) * step
    start = time.perf_counter()
    runs = []
    for s in _variants(scenario):
        if order == 1:
            motion = first_approximation(s, corrected=corrected).evaluate(t)
        else:
            motion = second_approximation(s, corrected=corrected).evaluate(t)
        runs.append((motion.alpha, motion.beta))
    wall = time.perf_counter() - start
    source = "first approximation" if order == 1 else "second approximation"
    return _measure(
        source,
        t,
        runs,
        omega,
        windows,
        duration=t_end,
        output_step=step,
        tolerance=None,
        solver=None,
        wall_time=wall,
    )
