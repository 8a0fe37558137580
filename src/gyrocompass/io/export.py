"""Export of a :class:`~gyrocompass.solvers.Trajectory`: CSV samples and a JSON summary.

Files are written atomically: to a temporary file in the same directory, then moved
over the target with :func:`os.replace`, so a reader never sees half a file and an
interrupted write leaves the previous file intact.  :class:`CsvStream` writes the
samples of a run chunk by chunk as they are computed, so memory stays bounded whatever
the number of samples.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import fields
from pathlib import Path
from typing import IO, Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass._files import AtomicFile, atomic_write_text
from gyrocompass.model import Gyrocompass
from gyrocompass.solvers import Trajectory

CSV_COLUMNS = (
    "t_s",
    "alpha_rad",
    "beta_rad",
    "alpha_rate_rad_s",
    "beta_rate_rad_s",
    "latitude_rad",
    "speed_m_s",
    "course_rad",
)
#: The column a liquid ballistic's imbalance adds (dimensionless, see
#: :class:`~gyrocompass.model.Damping`), after :data:`CSV_COLUMNS`.
LIQUID_COLUMN = "liquid_imbalance"
STATE_ORDER = ("alpha_rad", "beta_rad", "alpha_rate_rad_s", "beta_rate_rad_s")


def trajectory_table(trajectory: Trajectory) -> np.ndarray:
    """The samples as an ``(n, 8)`` array in the order of :data:`CSV_COLUMNS`, with
    :data:`LIQUID_COLUMN` last (``(n, 9)``) when the instrument has a liquid ballistic."""
    return np.column_stack([trajectory.t, *trajectory.columns()])


#: Bytes per CSV row, for estimates: 8 numbers of up to 24 characters ("%.17g" of a
#: negative number with a 3-digit exponent) and their separators.
CSV_ROW_BYTES = 8 * 25


def _write_rows(f: IO[str], table: np.ndarray) -> None:
    # 17 significant digits round-trip any IEEE double exactly.
    np.savetxt(f, table, fmt="%.17g", delimiter=",")


class CsvStream:
    """The CSV of :func:`write_csv`, written chunk by chunk while a run computes it.

    Use it as the ``sink`` of :func:`~gyrocompass.solvers.simulate`: each call writes
    one chunk of rows to a temporary file next to ``path``; :meth:`commit` moves the
    complete file to ``path``, :meth:`discard` removes it (``path`` keeps its previous
    content either way until then).

    Parameters
    ----------
    path
        Where the file appears on :meth:`commit`.
    liquid
        The samples carry a liquid ballistic's imbalance: the header ends with
        :data:`LIQUID_COLUMN`.
    """

    def __init__(self, path: str | Path, *, liquid: bool = False) -> None:
        self._file = AtomicFile(path)
        self.path = self._file.path
        self.rows = 0
        header = (*CSV_COLUMNS, LIQUID_COLUMN) if liquid else CSV_COLUMNS
        self._file.file.write(",".join(header) + "\n")

    def __call__(self, t: NDArray[np.float64], states: NDArray[np.float64]) -> None:
        """Append rows: times ``t`` and the ``(n, 7)`` states in the order of the columns
        (``(n, 8)`` with the liquid's imbalance)."""
        _write_rows(self._file.file, np.column_stack([t, states]))
        self.rows += len(t)

    def commit(self) -> Path:
        return self._file.commit()

    def discard(self) -> None:
        self._file.discard()


def write_csv(trajectory: Trajectory, path: str | Path) -> Path:
    """Write the samples to ``path`` as CSV with a header row of :data:`CSV_COLUMNS`.

    Values are SI units and radians, written with 17 significant digits, which read
    back to the same binary floats.
    """
    stream = CsvStream(path, liquid=trajectory.liquid is not None)
    try:
        table = trajectory_table(trajectory)
        for i in range(0, len(table), 10_000):  # bounded formatting buffers
            stream(table[i : i + 10_000, 0], table[i : i + 10_000, 1:])
        return stream.commit()
    except BaseException:
        stream.discard()
        raise


def _finite_or_none(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def trajectory_summary(trajectory: Trajectory) -> dict[str, Any]:
    """A JSON-ready summary of a run: how it ended, the final state, the inputs.

    Keys: ``name``, ``status`` (``"completed"``, ``"interrupted"`` or ``"failed"``),
    ``message``, ``t_end_s`` (the end time asked for), ``t_reached_s`` (the time the
    integrator reached), ``final_time_s`` and ``final_state`` = [α, β, α̇, β̇] (rad,
    rad/s) at the last sample (both None if there is none), ``state_order``,
    ``model`` (``"exact"`` or ``"averaged"``) and ``model_reason`` (why),
    ``solver``, ``tolerance``, ``steps``, the times ``import_time_s`` (loading the
    integrator's library), ``setup_time_s`` (compiling it, or fetching a copy compiled
    earlier: ``setup`` says which) and ``wall_time_s`` (integrating), ``n_samples``,
    ``output_step_s``, ``max_abs_alpha_rad``, ``max_abs_beta_rad`` (over every sample),
    ``damping_in_force`` and ``neglected_parts_in_force`` (:func:`in_force`) and
    ``inputs`` (:func:`~gyrocompass.io.scenario_to_dict`).  Non-finite numbers become
    None so the result is strict JSON.
    """
    # The scenario's writer needs pint: loaded with the first summary, not with to_json.
    from gyrocompass.io.scenario_writer import scenario_to_dict

    tr = trajectory
    n = tr.n_samples
    has_samples = len(tr.t) > 0
    return {
        "name": tr.scenario.name,
        "status": tr.status,
        "message": tr.message,
        "t_end_s": float(tr.scenario.simulation.duration),
        "t_reached_s": _finite_or_none(tr.t_reached),
        "final_time_s": float(tr.t[-1]) if has_samples else None,
        "final_state": [_finite_or_none(x) for x in tr.final_state] if has_samples else None,
        "state_order": list(STATE_ORDER),
        "model": tr.model,
        "model_reason": tr.model_reason,
        "solver": tr.solver,
        "tolerance": float(tr.tolerance),
        "steps": int(tr.steps),
        "import_time_s": float(tr.import_time),
        "setup_time_s": float(tr.setup_time),
        "setup": tr.setup,
        "wall_time_s": float(tr.wall_time),
        "n_samples": n,
        "output_step_s": float(tr.scenario.simulation.step()),
        "max_abs_alpha_rad": tr.max_abs_alpha,
        "max_abs_beta_rad": tr.max_abs_beta,
        **in_force(tr.scenario.instrument),
        "inputs": scenario_to_dict(tr.scenario),
    }


def in_force(instrument: Gyrocompass) -> dict[str, Any]:
    """What the run's model includes beyond the paper's rigid, undamped instrument.

    ``damping_in_force``: each non-zero coefficient of
    :class:`~gyrocompass.model.Damping` by its field name, in SI (``tilt`` N·m/rad,
    the rate laws N·m·s/rad); empty when undamped.  ``neglected_parts_in_force``: the
    :class:`~gyrocompass.model.NeglectedParts` switched on
    (:meth:`~gyrocompass.model.NeglectedParts.names`); empty when the pendulum's
    :math:`m l^2`, the gimbal inertias and the bearing friction are all left out, as in
    the paper.
    """
    damping = {
        f.name: getattr(instrument.damping, f.name)
        for f in fields(instrument.damping)
        if getattr(instrument.damping, f.name)
    }
    return {
        "damping_in_force": damping,
        "neglected_parts_in_force": list(instrument.parts.names()),
    }


def _strict(value: Any) -> Any:
    """``value`` with non-finite floats replaced by None (JSON has no NaN)."""
    if isinstance(value, float):
        return _finite_or_none(value)
    if isinstance(value, Mapping):
        return {k: _strict(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_strict(v) for v in value]
    return value


def to_json(data: Mapping[str, Any] | Sequence[Any]) -> str:
    """Strict JSON text (indent 2, non-finite floats as null), ending in a newline."""
    return json.dumps(_strict(data), indent=2, allow_nan=False) + "\n"


def write_summary_json(
    trajectory: Trajectory, path: str | Path, *, extra: Mapping[str, Any] | None = None
) -> Path:
    """Write :func:`trajectory_summary` (updated with ``extra``) to ``path`` as JSON."""
    summary = trajectory_summary(trajectory)
    if extra:
        summary.update(extra)
    return atomic_write_text(path, to_json(summary))
