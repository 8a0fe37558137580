"""One chunk of a sweep, computed wherever it runs (this process or a Dask worker).

Nothing here depends on where or when it runs: a point's inputs come from the sweep
alone, its outputs from the deterministic functions of :mod:`gyrocompass.sweep.outputs`,
and a failure is recorded in the row, so every process computes the same rows.
"""

from __future__ import annotations

import warnings
from typing import Any

from gyrocompass.model import InputError
from gyrocompass.sweep.outputs import Value
from gyrocompass.sweep.spec import Sweep

INDEX, ERROR, WARNINGS = "index", "error", "warnings"


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text if isinstance(exc, InputError) else f"{type(exc).__name__}: {text}"


def evaluate_point(sweep: Sweep, index: int) -> dict[str, Value]:
    """The row of point ``index``: its index, inputs, outputs, error and warnings.

    An output that raises leaves its columns empty (None) and its message in ``error``
    (``"<output>: <message>"``, several joined by ``"; "``); a scenario the loader
    rejects leaves every output empty.  Warnings are recorded, not shown, so that the
    row is the same in every process whatever its warning filters.
    """
    _, inputs = sweep.point(index)
    row: dict[str, Value] = {INDEX: index, **inputs}
    errors: list[str] = []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            scenario = sweep.scenario(index)
        except Exception as exc:  # any failure is the row's, not the sweep's
            scenario = None
            errors.append(f"scenario: {_one_line(exc)}")
        for out, columns in sweep.outputs.items:
            values: Any = {}
            if scenario is not None:
                try:
                    values = out.compute(scenario)
                except Exception as exc:
                    errors.append(f"{out.name}: {_one_line(exc)}")
            for column in columns:
                row[f"{out.name}.{column}"] = values.get(column)
    row[ERROR] = "; ".join(errors) or None
    notes = dict.fromkeys(" ".join(str(w.message).split()) for w in caught)
    row[WARNINGS] = "; ".join(notes) or None
    return row


def evaluate_chunk(sweep: Sweep, chunk: int) -> dict[str, list[Value]]:
    """The rows of chunk ``chunk`` as columns (name → values, in point order)."""
    rows = [evaluate_point(sweep, i) for i in sweep.chunk_range(chunk)]
    return {name: [row[name] for row in rows] for name in rows[0]}
