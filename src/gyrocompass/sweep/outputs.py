"""The outputs a sweep can collect: one registry, each entry a function scenario → values.

An :class:`Output` is a named function of a :class:`~gyrocompass.model.Scenario` that
returns the values of its :class:`Column` s, each with its SI unit.  A sweep asks for
outputs by name: a whole output (``"modes"``) or one of its columns
(``"modes.nutation_frequency"``); the function is called once per scenario however many
of its columns are asked for.  A new result of the package becomes collectable by one
call of :func:`register_output` (or the :func:`output` decorator) in this module.

An output takes no options: a choice that changes what is computed is part of the
output's name, one registration per choice (``certify_a821``, ``certify_a424``), so that
the results table's column names say what each column holds.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Literal

from gyrocompass.analysis import equilibrium, modes
from gyrocompass.analysis.marine.certification import HOUR, STANDARDS, certify
from gyrocompass.analysis.marine.settling import (
    READING_STEP,
    SETTLE_INTERVAL,
    SETTLE_READINGS,
    settle_point,
    simulated_settling,
)
from gyrocompass.model import InputError, Scenario
from gyrocompass.solvers import Trajectory, simulate, simulate_batch
from gyrocompass.sweep.limits import check_run

Value = float | bool | str | None
Compute = Callable[[Scenario], Mapping[str, Value]]
#: ``batch(scenarios, lanes)``: the values of each scenario (or the exception that is its
#: error), in order, computed several at a time (see :class:`Output`).
BatchCompute = Callable[[Sequence[Scenario], int], Sequence[Mapping[str, Value] | Exception]]
DType = Literal["float64", "bool", "string"]


@dataclass(frozen=True)
class Column:
    """One value an output yields: its name within the output, SI unit (``""`` for a
    pure number or a flag), a description and its type in the results table."""

    name: str
    unit: str
    description: str
    dtype: DType = "float64"


@dataclass(frozen=True)
class Output:
    """A named function of a scenario and the columns it returns (see the module notes).

    ``compute`` returns a mapping with exactly the names of ``columns``; the results
    table names them ``"<output>.<column>"``.  ``batch``, where given, computes the
    same values for many scenarios at once, ``lanes`` at a time (heyoka's batch mode);
    a sweep uses it for the scenarios of a chunk when batching is on.  ``check``, where
    given, refuses a scenario whose computation is out of reach (an
    :class:`~gyrocompass.model.InputError` naming the scenario key); ``compute`` and
    ``batch`` apply it to every scenario, and reading a sweep file applies it to the
    base scenario and to each grid value before any work.
    """

    name: str
    description: str
    columns: tuple[Column, ...]
    compute: Compute
    batch: BatchCompute | None = None
    check: Callable[[Scenario], None] | None = None

    def column(self, name: str) -> Column:
        for c in self.columns:
            if c.name == name:
                return c
        raise KeyError(name)


#: The registry of outputs a sweep can compute, by name (:func:`register_output` adds one).
OUTPUTS: dict[str, Output] = {}


def register_output(out: Output) -> Output:
    """Add ``out`` to :data:`OUTPUTS`; a name already taken is an error."""
    if out.name in OUTPUTS:
        raise ValueError(f"an output named {out.name!r} is already registered")
    if not out.name.isidentifier() or len({c.name for c in out.columns}) != len(out.columns):
        raise ValueError(f"output {out.name!r}: a name must be an identifier, columns unique")
    OUTPUTS[out.name] = out
    return out


def output(
    name: str,
    description: str,
    *columns: Column,
    batch: BatchCompute | None = None,
    check: Callable[[Scenario], None] | None = None,
) -> Callable[[Compute], Compute]:
    """Decorator form of :func:`register_output`."""

    def wrap(compute: Compute) -> Compute:
        register_output(Output(name, description, tuple(columns), compute, batch, check))
        return compute

    return wrap


@dataclass(frozen=True)
class Selection:
    """The outputs a sweep collects: each :class:`Output` with the names of the columns
    asked for (in order).  The outputs themselves travel with the sweep to the worker
    processes, so an output registered in the session that starts a sweep (a notebook,
    a script) is computed on the workers too."""

    items: tuple[tuple[Output, tuple[str, ...]], ...]

    def columns(self) -> list[tuple[str, Column]]:
        """``(table column name, Column)`` for every selected column, in order."""
        return [(f"{o.name}.{c}", o.column(c)) for o, cols in self.items for c in cols]

    def names(self) -> list[str]:
        return [name for name, _ in self.columns()]


def select(names: Iterable[str], *, key: str = "outputs") -> Selection:
    """Resolve output names (``"modes"`` or ``"modes.stable"``) to a :class:`Selection`.

    Raises
    ------
    InputError
        An empty list, or a name not in :data:`OUTPUTS`; one line listing what exists.
    """
    chosen: dict[str, list[str]] = {}
    names = list(names)
    if not names:
        raise InputError(f"{key}: expected at least one output name; got an empty list")
    for entry in names:
        if not isinstance(entry, str):
            raise InputError(f"{key}: expected output names as strings; got {entry!r}")
        head, _, col = entry.partition(".")
        if head not in OUTPUTS or (col and col not in {c.name for c in OUTPUTS[head].columns}):
            known = ", ".join(
                f"{o.name} ({', '.join(c.name for c in o.columns)})" for o in OUTPUTS.values()
            )
            raise InputError(f"{key}: unknown output {entry!r}; expected one of: {known}")
        cols = chosen.setdefault(head, [])
        for c in [col] if col else [c.name for c in OUTPUTS[head].columns]:
            if c not in cols:
                cols.append(c)
    return Selection(tuple((OUTPUTS[name], tuple(cols)) for name, cols in chosen.items()))


# ---------------------------------------------------------------------------------------
# The outputs of the package.


def _completed(tr: Trajectory) -> Trajectory:
    """``tr`` if its run completed; a run that did not is the row's error."""
    if tr.status == "interrupted":  # simulate keeps Ctrl-C's partial run: the sweep stops
        raise KeyboardInterrupt
    if not tr.completed:
        raise RuntimeError(tr.message)
    return tr


@output(
    "equilibrium",
    "steady position of the spin axis under the base motion at the start of the voyage",
    Column("alpha", "rad", "alpha*, azimuth of the spin axis from the meridian (+ west)"),
    Column("beta", "rad", "beta*, elevation of the spin axis above the horizon"),
    Column("classical_speed_error", "rad", "delta of tan(delta) = v cos K/(R w cos phi + v sin K)"),
    Column("difference", "rad", "alpha* - delta"),
    Column("residual", "rad/s**2", "largest angular acceleration left at the root"),
)
def _equilibrium(scenario: Scenario) -> Mapping[str, Value]:
    eq = equilibrium(scenario)
    return {
        "alpha": eq.alpha,
        "beta": eq.beta,
        "classical_speed_error": eq.classical_speed_error,
        "difference": eq.difference,
        "residual": eq.residual,
    }


@output(
    "modes",
    "small oscillations about the steady position (linearised full equations)",
    Column("nutation_frequency", "Hz", "nutation frequency |Im lambda|/(2 pi)"),
    Column("slow_angular_frequency", "rad/s", "north-seeking angular frequency (0 if real)"),
    Column("slow_period", "s", "north-seeking period (inf when the slow pair is real)"),
    Column("nutation_growth", "1/s", "largest real part of the nutation pair"),
    Column("slow_growth", "1/s", "largest real part of the slow pair"),
    Column("stable", "", "no eigenvalue with a real part above rounding", "bool"),
)
def _modes(scenario: Scenario) -> Mapping[str, Value]:
    mo = modes(scenario)
    return {
        "nutation_frequency": mo.nutation_frequency,
        "slow_angular_frequency": mo.slow_angular_frequency,
        "slow_period": mo.slow_period,
        "nutation_growth": mo.nutation_growth,
        "slow_growth": mo.slow_growth,
        "stable": mo.stable,
    }


def _run_values(run: Trajectory) -> Mapping[str, Value]:
    tr = _completed(run)
    alpha, beta, alpha_rate, beta_rate = tr.final_state
    return {
        "alpha": alpha,
        "beta": beta,
        "alpha_rate": alpha_rate,
        "beta_rate": beta_rate,
        "max_abs_alpha": tr.max_abs_alpha,
        "max_abs_beta": tr.max_abs_beta,
        "steps": float(tr.steps),
    }


def _simulate_batch(
    scenarios: Sequence[Scenario], lanes: int
) -> list[Mapping[str, Value] | Exception]:
    out: list[Mapping[str, Value] | Exception] = []
    for sc in scenarios:
        try:
            check_run(sc)
            out.append({})  # replaced by its run's values below
        except InputError as exc:
            out.append(exc)
    runnable = [k for k, value in enumerate(out) if not isinstance(value, Exception)]
    trajectories = simulate_batch([scenarios[k] for k in runnable], lanes=lanes, keep=1)
    for k, tr in zip(runnable, trajectories, strict=True):
        try:
            out[k] = _run_values(tr)
        except RuntimeError as exc:
            out[k] = exc
    return out


@output(
    "simulate",
    "the full nonlinear equations integrated with the scenario's [simulation] settings",
    Column("alpha", "rad", "alpha at the end of the run"),
    Column("beta", "rad", "beta at the end of the run"),
    Column("alpha_rate", "rad/s", "d(alpha)/dt at the end of the run"),
    Column("beta_rate", "rad/s", "d(beta)/dt at the end of the run"),
    Column("max_abs_alpha", "rad", "largest |alpha| over the output samples"),
    Column("max_abs_beta", "rad", "largest |beta| over the output samples"),
    Column("steps", "", "integrator steps taken"),
    batch=_simulate_batch,
    check=check_run,
)
def _simulate(scenario: Scenario) -> Mapping[str, Value]:
    check_run(scenario)
    # keep=1: the first and last samples in memory; the largest |alpha|, |beta| are
    # taken over every sample as they are computed (Trajectory.stats).
    return _run_values(simulate(scenario, keep=1))


def _settling_check(scenario: Scenario) -> None:
    # The run simulated_settling makes: readings every READING_STEP, model auto (a
    # duration too short to settle in is refused by simulated_settling itself).
    if scenario.simulation.duration >= (SETTLE_READINGS - 1) * SETTLE_INTERVAL:
        check_run(scenario, output_step=READING_STEP, model="auto")


@output(
    "settling",
    "settle point and slow-mode decay of the instrument, and when the scenario's run settles",
    Column(
        "time",
        "s",
        "ISO 22090-1 settling time of the run: the third of three readings "
        "30 min apart within 0.7 deg (inf: not settled within simulation.duration)",
    ),
    Column("settled", "", "the run settled within simulation.duration", "bool"),
    Column("alpha", "rad", "settle point alpha*: the exact equilibrium with the damping"),
    Column("beta", "rad", "settle point beta*"),
    Column("latitude_error", "rad", "alpha* - delta: what damping and acceleration add"),
    Column("decay_rate", "1/s", "-Re lambda of the slow pair (0 undamped)"),
    Column("damped_period", "s", "2 pi/Im lambda of the slow pair (inf if aperiodic)"),
    Column("damping_ratio", "", "-Re lambda/|lambda| of the slow pair"),
    Column("model", "", "the model of the run: exact or averaged (model auto)", "string"),
    check=_settling_check,
)
def _settling(scenario: Scenario) -> Mapping[str, Value]:
    _settling_check(scenario)
    point = settle_point(scenario)
    run = simulated_settling(scenario)
    _completed(run.trajectory)
    return {
        "time": run.settling.time,
        "settled": run.settling.settled,
        "alpha": point.alpha,
        "beta": point.beta,
        "latitude_error": point.latitude_error,
        "decay_rate": point.decay_rate,
        "damped_period": point.damped_period,
        "damping_ratio": point.damping_ratio,
        "model": run.trajectory.model,
    }


def _seaway_check(scenario: Scenario) -> None:
    from gyrocompass.analysis.marine.seaway import STEP, WINDOW

    if scenario.base.sea is None and scenario.base.record is None:
        raise InputError("base.sea: the seaway output needs a sea state or a motion log")
    if not scenario.simulation.duration >= 2.0 * WINDOW:
        raise InputError(
            "simulation.duration: the seaway output needs at least twice the "
            f"{WINDOW / 60:g}-minute window; got {scenario.simulation.duration:g} s"
        )
    check_run(scenario, output_step=STEP, model="auto")


@output(
    "seaway",
    "heading error in the scenario's seaway from the quiet sea's settle point, its "
    "statistics over the second half of simulation.duration (the first is the run-in)",
    Column("mean", "rad", "mean heading error alpha - alpha*: the rectified error"),
    Column("std", "rad", "standard deviation of the heading error"),
    Column("worst_10min_mean", "rad", "largest-magnitude 10-minute running mean, with its sign"),
    Column(
        "sine_equivalent",
        "rad",
        "rolling error of a sine-wave roll and pitch of the same variance (NaN: a motion "
        "log, or no periodic motion found)",
    ),
    Column("settle_point", "rad", "alpha* of the quiet sea"),
    Column("model", "", "the model of the run: exact or averaged (model auto)", "string"),
    check=_seaway_check,
)
def _seaway(scenario: Scenario) -> Mapping[str, Value]:
    from gyrocompass.analysis.marine.rolling import rolling_error
    from gyrocompass.analysis.marine.seaway import equivalent_rolling_motion, quiet, seaway_run
    from gyrocompass.model import ComputationError

    _seaway_check(scenario)
    duration = scenario.simulation.duration
    run = seaway_run(scenario, run_in=0.5 * duration)
    sine = math.nan
    if scenario.base.sea is not None:
        try:
            motion = equivalent_rolling_motion(scenario)
            sine = rolling_error(quiet(scenario), motion, scenario.base.course).error
        except ComputationError:
            pass
    return {
        "mean": run.mean,
        "std": run.std,
        "worst_10min_mean": run.worst_window_mean,
        "sine_equivalent": sine,
        "settle_point": run.settle_point,
        "model": run.trajectory.model,
    }


@output(
    "floquet",
    "largest Floquet exponent of the scenario's own periodic base motion",
    Column(
        "largest_exponent", "1/s", "ln(max |multiplier|)/T: growth rate of the worst disturbance"
    ),
    Column("error", "1/s", "error bound of largest_exponent"),
    Column("period", "s", "T, the common period of the base's harmonics and oscillations"),
    Column("method", "", "direct, or slow (the reduced model; method auto)", "string"),
    Column("verdict", "", "stable, unstable, undecided or no periodic motion", "string"),
    Column("stable", "", "verdict is stable", "bool"),
)
def _floquet(scenario: Scenario) -> Mapping[str, Value]:
    # On first use: the stability package also loads the charts' SciPy modules.
    from gyrocompass.analysis.stability import largest_floquet_exponent

    res = largest_floquet_exponent(scenario)
    return {
        "largest_exponent": res.exponent,
        "error": res.error,
        "period": res.period,
        "method": res.method,
        "verdict": res.verdict,
        "stable": res.stable,
    }


# Clause values in SI: a settling time in s, an angle in rad.
_TO_SI: dict[str, Callable[[float], float]] = {"h": lambda x: x * HOUR, "deg": math.radians}
_SI_UNIT = {"h": "s", "deg": "rad"}
_VERDICT: dict[str, bool | None] = {"pass": True, "fail": False, "not evaluated": None}


def _certify(key: str, scenario: Scenario) -> Mapping[str, Value]:
    cert = certify(scenario, key)
    if cert.stopped:
        if "interrupted" in cert.stopped:  # Ctrl-C reached a clause's run: the sweep stops
            raise KeyboardInterrupt
        raise RuntimeError(cert.stopped)
    row: dict[str, Value] = {"passed": cert.passed}
    for c in cert.clauses:
        row[f"{c.key}_value"] = _TO_SI[c.unit](c.measured)
        row[f"{c.key}_margin"] = _TO_SI[c.unit](c.margin)
        row[f"{c.key}_pass"] = _VERDICT[c.verdict]
    return row


def _certify_columns(key: str) -> tuple[Column, ...]:
    columns = [Column("passed", "", "no clause failed", "bool")]
    for clause, limit in STANDARDS[key].limits().items():
        unit = _SI_UNIT[limit.unit]
        where = f"clause {limit.clause}"
        columns += [
            Column(f"{clause}_value", unit, f"{clause}: measured value ({where})"),
            Column(f"{clause}_margin", unit, f"{clause}: limit - measured value"),
            Column(
                f"{clause}_pass", "", f"{clause}: the clause passed (empty: not evaluated)", "bool"
            ),
        ]
    return tuple(columns)


def _register_certify() -> None:
    """One output per standard: ``certify_a424``, ``certify_a821``, ``certify_iso22090``."""
    for key, std in STANDARDS.items():
        register_output(
            Output(
                f"certify_{key}",
                f"every clause of {std.title}: measured value, margin and verdict",
                _certify_columns(key),
                partial(_certify, key),
            )
        )


_register_certify()
