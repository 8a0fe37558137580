"""Reading a ship's RAO table and a recorded motion log (CSV, or Parquet for a log).

Both are tables whose column names carry their units in brackets, ``roll [deg]``; pint
reads the units here and the numbers below ``io`` are SI.  A bad file is one
:class:`~gyrocompass.io.errors.ScenarioError` line naming the file, the scenario key
that named it, the table's path and the row (the data row counted from 1 after the header, with the
file's line for a CSV).

**RAO table** (CSV): ``frequency [rad/s]`` (or ``[Hz]``, or ``period [s]``), optionally
``heading [deg]`` (the wave's direction of travel relative to the bow, 0 following, 180
head seas), then per degree of freedom ``DOF_amplitude [UNIT]`` and ``DOF_phase
[deg]`` (amplitude per metre of wave amplitude: ``deg/m`` or ``rad/m`` for roll, pitch
and yaw, ``m/m`` for surge, sway and heave; the phase is the motion's lead on the
wave's elevation at the origin).  The axes are the hydrodynamics codes' (capytaine,
WAMIT): x forward, y to port, z up, right-handed, so that their pitch (positive bow
down), yaw (bow to port) and sway (to port) change sign in this package's axes (bow
up, bow to starboard, to starboard); roll (starboard down), surge and heave do not.

**Motion log** (CSV or Parquet): ``time [s]`` and any of ``roll``, ``pitch``,
``yaw`` (angles), ``surge``, ``sway``, ``heave`` (a length: displacement, or an
acceleration), in this package's axes as a motion reference unit writes them (roll
starboard down, pitch bow up, yaw or heading clockwise, heave up).  The time must
increase with no gap (no step over 1.5 times the median step); the samples are
resampled onto the median step by a cubic spline, yaw unwrapped.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from gyrocompass.io.errors import ScenarioError
from gyrocompass.io.units import registry
from gyrocompass.model.sea import ANGULAR_DOFS, DOFS, RaoTable, RecordedMotion, record_lines

_COLUMN = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*\[(.*)\]\s*$")
#: Largest table read, bytes (a day's 10 Hz log of seven columns is about 50 MB).
MAX_TABLE_BYTES = 200_000_000
#: Sign of each degree of freedom from the hydrodynamics codes' axes to this package's.
HYDRO_SIGN = {"surge": 1.0, "sway": -1.0, "heave": 1.0, "roll": 1.0, "pitch": -1.0, "yaw": -1.0}
#: A step longer than this many median steps is a gap.
GAP = 1.5


@dataclass(frozen=True)
class _Table:
    """Columns by name: SI factor applied, with the name and unit as written."""

    names: list[str]
    units: dict[str, str]
    data: dict[str, NDArray[np.float64]]
    csv: bool


def _error(path: str, key: str, what: str) -> ScenarioError:
    # The scenario file is the message's source; the table is named in it.
    return ScenarioError(f"{path}: {what}", key=key)


def _row(table: _Table, i: int) -> str:
    return f"row {i + 1} (line {i + 2})" if table.csv else f"row {i + 1}"


def _read(path: str, key: str) -> _Table:
    p = Path(path)
    try:
        size = p.stat().st_size
        if not p.is_file():
            raise _error(path, key, "cannot read the file: not a regular file")
        if size > MAX_TABLE_BYTES:
            raise _error(path, key, f"cannot read the file: larger than {MAX_TABLE_BYTES:,} bytes")
        if p.suffix.lower() == ".parquet":
            import pyarrow.parquet as pq

            arrow = pq.read_table(p)
            raw = {
                name: np.asarray(arrow.column(name).to_numpy(zero_copy_only=False), dtype=float)
                for name in arrow.column_names
            }
            names, csv = list(arrow.column_names), False
        else:
            text = p.read_text(encoding="utf-8")
            lines = text.splitlines()
            while lines and not lines[-1].strip():  # blank lines at the end
                lines.pop()
            if not lines:
                raise _error(path, key, "the file is empty; expected a header line")
            names = [c.strip() for c in lines[0].split(",")]
            raw = {n: np.empty(len(lines) - 1) for n in names}
            for i, line in enumerate(lines[1:]):
                cells = line.split(",")
                if len(cells) != len(names):
                    raise _error(
                        path,
                        key,
                        f"row {i + 1} (line {i + 2}): {len(cells)} values for {len(names)} columns",
                    )
                for n, cell in zip(names, cells, strict=True):
                    try:
                        raw[n][i] = float(cell)
                    except ValueError:
                        raise _error(
                            path, key, f"row {i + 1} (line {i + 2}): {n}: not a number: {cell!r}"
                        ) from None
            csv = True
    except OSError as exc:
        raise _error(path, key, f"cannot read the file: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise _error(path, key, "cannot read the file: not UTF-8 text") from None
    except ScenarioError:
        raise
    except Exception as exc:  # pyarrow's errors on a file that is not Parquet
        raise _error(path, key, f"cannot read the file as Parquet: {exc}") from None
    units: dict[str, str] = {}
    data: dict[str, NDArray[np.float64]] = {}
    for name in names:
        m = _COLUMN.match(name)
        if m is None:
            raise _error(
                path,
                key,
                f"column {name!r} has no unit; write it as 'name [unit]', e.g. 'roll [deg]'",
            )
        units[m.group(1)] = m.group(2).strip()
        data[m.group(1)] = raw[name]
    table = _Table([_COLUMN.match(n).group(1) for n in names], units, data, csv)  # type: ignore[union-attr]
    for name, values in table.data.items():
        bad = np.flatnonzero(~np.isfinite(values))
        if len(bad):
            raise _error(
                path, key, f"{_row(table, int(bad[0]))}: {name}: not a finite number (NaN)"
            )
    return table


def _factor(path: str, key: str, column: str, unit: str, dimension: str, si: str) -> float:
    """The SI factor of ``unit``, refused unless it has ``dimension``."""
    ureg = registry()
    try:
        q = ureg.Quantity(1.0, unit)
        return float(q.to(si).magnitude)
    except Exception:
        raise _error(
            path, key, f"column {column!r}: unit [{unit}] is not {dimension} (expected e.g. [{si}])"
        ) from None


def _angle_factor(path: str, key: str, column: str, unit: str, per: str = "") -> float:
    # pint takes radians as dimensionless: an angle needs an angle unit by name.
    if not re.search(r"deg|rad|arcmin|arcsec|turn", unit):
        raise _error(
            path, key, f"column {column!r}: unit [{unit}] is not an angle{per} (e.g. [deg{per}])"
        )
    return _factor(path, key, column, unit, f"an angle{per}", f"rad{per}")


def _increasing(path: str, key: str, table: _Table, column: str) -> None:
    x = table.data[column]
    if len(x) < 4:
        raise _error(path, key, f"{len(x)} rows; at least 4 are needed")
    bad = np.flatnonzero(np.diff(x) <= 0.0)
    if len(bad):
        i = int(bad[0]) + 1
        raise _error(
            path,
            key,
            f"{_row(table, i)}: {column} {x[i]:g} is not after the previous row's {x[i - 1]:g} "
            f"({column} must increase)",
        )


def read_rao_table(path: str, key: str = "base.sea.rao_table") -> RaoTable:
    """The RAO table in ``path`` (see the module notes), in this package's axes."""
    table = _read(path, key)
    if "frequency" in table.data:
        col = "frequency"
        unit = table.units[col]
        if re.search(r"rad", unit):
            w = table.data[col] * _angle_factor(path, key, col, unit, "/s")
        else:
            w = 2.0 * math.pi * table.data[col] * _factor(path, key, col, unit, "a frequency", "Hz")
    elif "period" in table.data:
        col = "period"
        w = (
            2.0
            * math.pi
            / (table.data[col] * _factor(path, key, col, table.units[col], "a time", "s"))
        )
    else:
        raise _error(path, key, "no 'frequency [rad/s]' (or 'period [s]') column")
    if "heading" in table.data:
        heading = table.data["heading"] * _angle_factor(
            path, key, "heading", table.units["heading"]
        )
    else:
        heading = np.zeros_like(w)
    known = {"frequency", "period", "heading"}
    dofs = []
    for name in table.names:
        if name in known:
            continue
        dof, _, part = name.rpartition("_")
        if dof not in DOFS or part not in ("amplitude", "phase"):
            raise _error(
                path,
                key,
                f"unknown column {name!r}; expected frequency, heading and DOF_amplitude, "
                f"DOF_phase with DOF one of {', '.join(DOFS)}",
            )
        if part == "amplitude":
            if f"{dof}_phase" not in table.data:
                raise _error(path, key, f"column {dof}_amplitude has no {dof}_phase beside it")
            dofs.append(dof)
    if not dofs:
        raise _error(path, key, "no DOF_amplitude column")
    headings = np.unique(heading)
    freqs = np.unique(w)
    values: dict[str, tuple[tuple[complex, ...], ...]] = {}
    for dof in dofs:
        a_col, p_col = f"{dof}_amplitude", f"{dof}_phase"
        if dof in ANGULAR_DOFS:
            fa = _angle_factor(path, key, a_col, table.units[a_col], "/m")
        else:
            fa = _factor(path, key, a_col, table.units[a_col], "a length per length", "m/m")
        fp = _angle_factor(path, key, p_col, table.units[p_col])
        c = HYDRO_SIGN[dof] * fa * table.data[a_col] * np.exp(1j * fp * table.data[p_col])
        rows = []
        for h in headings:
            sel = heading == h
            order = np.argsort(w[sel])
            ws, cs = w[sel][order], c[sel][order]
            if len(ws) != len(freqs) or not np.allclose(ws, freqs, rtol=1e-9, atol=0.0):
                raise _error(
                    path,
                    key,
                    f"heading {math.degrees(h):g} deg has other frequencies than the first",
                )
            rows.append(tuple(complex(x) for x in cs))
        values[dof] = tuple(rows)
    return RaoTable(tuple(float(x) for x in freqs), tuple(float(h) for h in headings), values, path)


@dataclass(frozen=True)
class MotionLog:
    """A motion log resampled onto a uniform step.

    Attributes
    ----------
    t
        Times, s (uniform).
    channels
        ``dof -> values`` (rad; m or m/s²).
    accelerations
        The translational channels given as accelerations.
    """

    t: NDArray[np.float64]
    channels: dict[str, NDArray[np.float64]]
    accelerations: tuple[str, ...]


def read_motion_log(path: str, key: str = "base.record.file") -> MotionLog:
    """The motion log in ``path``, checked and resampled (see the module notes)."""
    from scipy.interpolate import CubicSpline

    table = _read(path, key)
    if "time" not in table.data:
        raise _error(path, key, "no 'time [s]' column")
    t = table.data["time"] * _factor(path, key, "time", table.units["time"], "a time", "s")
    _increasing(path, key, table, "time")
    steps = np.diff(t)
    median = float(np.median(steps))
    gaps = np.flatnonzero(steps > GAP * median)
    if len(gaps):
        i = int(gaps[0]) + 1
        raise _error(
            path,
            key,
            f"{_row(table, i)}: a gap of {steps[i - 1]:g} s after time {t[i - 1]:g} s "
            f"(the median step is {median:g} s; no step may exceed {GAP:g} times it)",
        )
    channels: dict[str, NDArray[np.float64]] = {}
    accelerations: list[str] = []
    for name in table.names:
        if name == "time":
            continue
        if name not in DOFS:
            raise _error(
                path, key, f"unknown column {name!r}; expected time and any of {', '.join(DOFS)}"
            )
        unit = table.units[name]
        if name in ANGULAR_DOFS:
            x = table.data[name] * _angle_factor(path, key, name, unit)
            if name == "yaw":
                x = np.unwrap(x)
        else:
            try:
                x = table.data[name] * float(registry().Quantity(1.0, unit).to("m").magnitude)
            except Exception:
                x = table.data[name] * _factor(
                    path, key, name, unit, "a length or an acceleration", "m/s^2"
                )
                accelerations.append(name)
        channels[name] = x
    if not channels:
        raise _error(path, key, f"no motion column; expected any of {', '.join(DOFS)}")
    n = math.floor((t[-1] - t[0]) / median + 1e-9) + 1
    grid = t[0] + median * np.arange(n)
    resampled = {k: np.asarray(CubicSpline(t, v)(grid)) for k, v in channels.items()}
    return MotionLog(grid, resampled, tuple(accelerations))


def recorded_motion(path: str, components: int, key: str = "base.record.file") -> RecordedMotion:
    """The log in ``path`` as a :class:`~gyrocompass.model.sea.RecordedMotion` of its
    strongest ``components`` lines per channel."""
    log = read_motion_log(path, key)
    lines, kept = record_lines(log.t, log.channels, components, log.accelerations)
    step = float(log.t[1] - log.t[0])
    return RecordedMotion(lines, float(log.t[-1] - log.t[0]) + step, kept, path, components)
