"""Reading a sweep's results, and the response surfaces and quantiles that are plotted.

The directory is an ordinary Parquet dataset: ``pandas.read_parquet(OUT)`` reads it too.
:func:`read_sweep` adds what the manifest says (units, which inputs are grid axes) and
orders the rows by point.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
from numpy.typing import NDArray

from gyrocompass.model import InputError
from gyrocompass.plots.sweep import Spread, Surface, plot_heat_map, plot_spread
from gyrocompass.sweep.evaluate import INDEX
from gyrocompass.sweep.run import FORMAT, MANIFEST

QUANTILES = (0.05, 0.5, 0.95)
__all__ = ["QUANTILES", "Spread", "Surface", "SweepTable", "plot_sweep", "read_sweep"]


@dataclass(frozen=True, eq=False)
class SweepTable:
    """A sweep's rows (ordered by point) with their units.

    Attributes
    ----------
    frame
        One row per scenario: ``index``, the inputs, the outputs, ``error``, ``warnings``.
    units
        Column → SI unit (``""`` for numbers, flags and names).
    grid, random
        The input columns that are grid axes and drawn inputs.
    outputs
        The output columns.
    shape, samples, total
        Points per grid axis, draws per grid point, and the sweep's size.
    grid_values
        Each grid axis's values in SI.
    dtypes
        Column → ``"float64"``, ``"bool"`` or ``"string"``.
    """

    path: Path
    frame: pd.DataFrame
    units: dict[str, str]
    grid: tuple[str, ...]
    random: tuple[str, ...]
    outputs: tuple[str, ...]
    shape: tuple[int, ...]
    samples: int
    total: int
    grid_values: dict[str, list[Any]]
    dtypes: dict[str, str]

    @property
    def complete(self) -> bool:
        return len(self.frame) == self.total

    def to_xarray(self) -> Any:
        """An :class:`xarray.Dataset` on the grid axes (and ``sample`` for the draws),
        each variable's unit in its ``attrs``.

        Its coordinates are the whole sweep's whatever has been computed: a point not
        yet in the directory is NaN in every variable, ``index`` included."""
        frame = self.frame.copy()
        dims = list(self.grid)
        levels: list[Sequence[Any]] = [self.grid_values[name] for name in self.grid]
        if self.random:
            frame["sample"] = frame[INDEX] % self.samples
            dims.append("sample")
            levels.append(range(self.samples))
        if not dims:
            dims, levels = [INDEX], [range(self.total)]
        full = (
            pd.MultiIndex.from_product(levels, names=dims)
            if len(dims) > 1
            else pd.Index(levels[0], name=dims[0])
        )
        ds = frame.set_index(dims).reindex(full).to_xarray()
        for name in ds.variables:
            if str(name) in self.units:
                ds[name].attrs["units"] = self.units[str(name)]
        return ds

    def _numeric(self, output: str) -> NDArray[np.float64]:
        if output not in self.outputs:
            raise InputError(f"output: expected one of {', '.join(self.outputs)}; got {output!r}")
        column = self.frame[output]
        if column.dtype == object:  # flags with gaps: True/False/None
            column = column.map(lambda v: np.nan if v is None else float(v))
        return np.asarray(pd.to_numeric(column, errors="coerce"), dtype=float)

    def surface(self, output: str) -> Surface:
        """``output`` over the two grid axes (see :class:`Surface`)."""
        if len(self.grid) != 2:
            raise InputError(f"a surface needs two grid axes; this sweep has {len(self.grid)}")
        values = np.full(np.prod(self.shape) * self.samples, np.nan)
        values[self.frame[INDEX].to_numpy()] = self._numeric(output)
        cube = values.reshape(*self.shape, self.samples)
        with warnings.catch_warnings():  # a point missing or failed in every draw stays NaN
            warnings.simplefilter("ignore", RuntimeWarning)
            z = np.nanmedian(cube, axis=2)
        y_name, x_name = self.grid
        return Surface(
            x_name,
            y_name,
            output,
            np.asarray(self.grid_values[x_name], dtype=float),
            np.asarray(self.grid_values[y_name], dtype=float),
            z,
            (self.units[x_name], self.units[y_name], self.units[output]),
        )

    def spread(
        self, output: str, input_: str, *, levels: tuple[float, ...] = QUANTILES, bins: int = 10
    ) -> Spread:
        """``output`` against ``input_`` with its quantiles (see :class:`Spread`)."""
        y = self._numeric(output)
        x = np.asarray(self.frame[input_], dtype=float)
        keep = np.isfinite(x) & np.isfinite(y)
        x, y = x[keep], y[keep]
        if input_ in self.grid:
            centres = np.unique(x)
            groups = [y[x == c] for c in centres]
        else:
            order = np.argsort(x, kind="stable")
            parts = np.array_split(order, min(bins, max(len(x), 1)))
            parts = [p for p in parts if len(p)]
            centres = np.array([np.median(x[p]) for p in parts])
            groups = [y[p] for p in parts]
        q = np.array([[np.quantile(g, lv) for g in groups] for lv in levels]).reshape(
            len(levels), len(centres)
        )
        return Spread(
            input_, output, x, y, centres, levels, q, (self.units[input_], self.units[output])
        )


def read_sweep(path: str | Path) -> SweepTable:
    """Read a sweep's results directory (complete or not), rows ordered by point.

    Raises
    ------
    InputError
        ``path`` is not a sweep's results directory, or one of its parts cannot be read.
    """
    root = Path(path)
    try:
        meta = json.loads((root / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: not a sweep's results directory ({exc})") from None
    if not isinstance(meta, dict):
        raise InputError(f"{path}: not a sweep's results directory ({MANIFEST} is not one)")
    if meta.get("format") != FORMAT:
        raise InputError(f"{path}: expected results of format {FORMAT}; got {meta.get('format')!r}")
    inputs, outputs = meta["inputs"], meta["outputs"]
    parts = sorted(root.glob("part-*.parquet"))
    for part in parts:  # one damaged file: say which, not a reader's traceback
        try:
            pq.read_metadata(part)
        except (OSError, pa.ArrowException) as exc:
            raise InputError(
                f"{part} cannot be read ({' '.join(str(exc).split())}); run the sweep again, "
                "which computes it again"
            ) from None
    if parts:
        frame = pd.read_parquet(root).sort_values(INDEX, kind="stable").reset_index(drop=True)
    else:
        frame = pd.DataFrame({INDEX: pd.Series(dtype="int64")})
    units = {c["name"]: c["unit"] for c in [*inputs, *outputs]}
    return SweepTable(
        path=root,
        frame=frame,
        units=units,
        grid=tuple(c["name"] for c in inputs if c["axis"] == "grid"),
        random=tuple(c["name"] for c in inputs if c["axis"] == "random"),
        outputs=tuple(c["name"] for c in outputs),
        shape=tuple(meta["shape"]),
        samples=int(meta["samples"]),
        total=int(meta["n_points"]),
        grid_values=meta["grid_values"],
        dtypes={c["name"]: c["dtype"] for c in [*inputs, *outputs]},
    )


def plot_sweep(table: SweepTable, folder: str | Path) -> list[Path]:
    """Draw every numeric output of ``table`` into ``folder`` as ``<output>.png``.

    With two grid axes, a heat map over them (the median over the draws when there are
    some); otherwise a scatter of the output against each input with its 5 %, 50 % and
    95 % quantiles (at each grid value, or in ten equal-count bins of a drawn input).
    Only the rows already computed are drawn; nothing is computed here.
    """
    target = Path(folder)
    target.mkdir(parents=True, exist_ok=True)
    numeric = [name for name in table.outputs if table.dtypes[name] in ("float64", "bool")]
    written = []
    title = f"{table.path.name}: {len(table.frame)} of {table.total} scenarios"
    for name in numeric:
        path = target / f"{name}.png"
        if len(table.grid) == 2:
            written.append(plot_heat_map(table.surface(name), path, title=title))
        else:
            spreads = [table.spread(name, x) for x in (*table.grid, *table.random)]
            written.append(plot_spread(spreads, path, title=title))
    return written
