"""One chunk of a sweep, computed wherever it runs (this process or a Dask worker).

Nothing here depends on where or when it runs: a point's inputs come from the sweep
alone, its outputs from the deterministic functions of :mod:`gyrocompass.sweep.outputs`,
and a failure is recorded in the row, so every process computes the same rows.  With
``lanes`` > 1 the outputs that can (``Output.batch``: ``simulate``) compute the chunk's
scenarios several at a time in heyoka's batch integrator; which scenarios share a batch
depends on the chunk alone, so this too is the same in every process.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

from gyrocompass.model import InputError, Scenario
from gyrocompass.sweep.identity import Identity, check_identity
from gyrocompass.sweep.outputs import Output, Value
from gyrocompass.sweep.spec import Sweep

INDEX, ERROR, WARNINGS = "index", "error", "warnings"
_T = TypeVar("_T")
Outcome = Mapping[str, Value] | Exception


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text if isinstance(exc, InputError) else f"{type(exc).__name__}: {text}"


def _recording(call: Callable[[], _T]) -> tuple[_T, list[str]]:
    """``call()`` and the warnings it raised (recorded, not shown, so that the row is
    the same in every process whatever its warning filters)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = call()
    return result, [" ".join(str(w.message).split()) for w in caught]


@dataclass
class _Point:
    """A point being computed: its row so far, its scenario (None if the loader
    rejected it), its errors and warnings."""

    row: dict[str, Value]
    scenario: Scenario | None
    errors: list[str]
    notes: list[str]


def _read(sweep: Sweep, index: int) -> _Point:
    _, inputs = sweep.point(index)
    errors: list[str] = []

    def load() -> Scenario | None:
        try:
            return sweep.scenario(index)
        except Exception as exc:  # any failure is the row's, not the sweep's
            errors.append(f"scenario: {_one_line(exc)}")
            return None

    scenario, notes = _recording(load)
    return _Point({INDEX: index, **inputs}, scenario, errors, notes)


def _batched(out: Output, points: Sequence[_Point], lanes: int) -> dict[int, Outcome] | None:
    """``out.batch`` over the points' scenarios: point number → values or exception.

    None (compute point by point instead) if the batch failed (an
    :class:`~gyrocompass.model.InputError` or a :class:`RuntimeError`, the ways a
    computation refuses or fails), returned the wrong number of results, or warned: a
    warning could not be told apart by point, and the scalar path gives every row exactly
    its own.  Any other exception is a bug and propagates."""
    assert out.batch is not None
    batch = out.batch
    valid = [(k, p.scenario) for k, p in enumerate(points) if p.scenario is not None]

    def run() -> Sequence[Outcome] | None:
        try:
            return batch([sc for _, sc in valid], lanes)
        except (InputError, RuntimeError):
            return None

    values, notes = _recording(run)
    if values is None or notes or len(values) != len(valid):
        return None
    return {k: v for (k, _), v in zip(valid, values, strict=True)}


def _finish(sweep: Sweep, point: _Point, done: Mapping[str, Outcome]) -> dict[str, Value]:
    """The point's row: every output (``done``: those computed in a batch already)."""
    row, scenario, errors = point.row, point.scenario, point.errors

    def outputs() -> None:
        for out, columns in sweep.outputs.items:
            values: Any = {}
            if scenario is not None:
                try:
                    outcome = done[out.name] if out.name in done else out.compute(scenario)
                    if isinstance(outcome, Exception):
                        raise outcome
                    values = outcome
                except Exception as exc:
                    errors.append(f"{out.name}: {_one_line(exc)}")
            for column in columns:
                row[f"{out.name}.{column}"] = values.get(column)

    _, notes = _recording(outputs)
    row[ERROR] = "; ".join(errors) or None
    row[WARNINGS] = "; ".join(dict.fromkeys(point.notes + notes)) or None
    return row


def evaluate_point(sweep: Sweep, index: int) -> dict[str, Value]:
    """The row of point ``index``: its index, inputs, outputs, error and warnings.

    An output that raises leaves its columns empty (None) and its message in ``error``
    (``"<output>: <message>"``, several joined by ``"; "``); a scenario the loader
    rejects leaves every output empty.  Warnings are recorded, not shown, so that the
    row is the same in every process whatever its warning filters.
    """
    return _finish(sweep, _read(sweep, index), {})


def evaluate_chunk(sweep: Sweep, chunk: int, lanes: int = 1) -> dict[str, list[Value]]:
    """The rows of chunk ``chunk`` as columns (name → values, in point order).

    With ``lanes`` > 1 an output with a batch form (``simulate``) integrates the
    chunk's scenarios ``lanes`` at a time (see
    :func:`~gyrocompass.solvers.simulate_batch`); each row means what
    :func:`evaluate_point` gives, its values equal to rounding (see docs/sweeps.md).
    """
    points = [_read(sweep, i) for i in sweep.chunk_range(chunk)]
    done: list[dict[str, Outcome]] = [{} for _ in points]
    if lanes > 1:
        for out, _ in sweep.outputs.items:
            if out.batch is None:
                continue
            values = _batched(out, points, lanes)
            for k, outcome in (values or {}).items():
                done[k][out.name] = outcome
    rows = [_finish(sweep, p, d) for p, d in zip(points, done, strict=True)]
    return {name: [row[name] for row in rows] for name in rows[0]}


def evaluate_checked(
    sweep: Sweep, chunk: int, lanes: int, expected: Identity
) -> dict[str, list[Value]]:
    """:func:`evaluate_chunk` in a process that is ``expected`` (a Dask worker that
    joined after the sweep began is checked here); else
    :class:`~gyrocompass.sweep.identity.WorkerMismatchError`."""
    check_identity(expected)
    return evaluate_chunk(sweep, chunk, lanes)
