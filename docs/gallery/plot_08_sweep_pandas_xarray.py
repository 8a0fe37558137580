"""
A sweep, read with pandas and xarray
====================================

:func:`gyrocompass.sweep.sweep` runs a grid (or a seeded random sample) of scenarios
and streams one row per scenario to a Parquet dataset; pandas reads it directly, and
:func:`gyrocompass.sweep.read_sweep` turns it into an xarray Dataset on the grid axes.

Here a small grid over the paper's example: five initial azimuth rates α̇0 × four
pendulum offsets l, each integrated for 50 ms (29 nutation periods) and linearised for
its modes, twenty scenarios run in this process (``serial=True``) in a temporary
directory.  The left panel, from the pandas table, is the largest :math:`|\\alpha|` of each run
against α̇0, one line per offset: the offset sets the drift (the paper's steady
acceleration of 1 m/s² acts on the pendulum and makes the axis precess), the initial
rate adds the nutation.  The right panel, from the xarray Dataset, is the north-seeking
period against the offset: the pendulum's moment sets it.  A sweep of thousands of scenarios is the
same file with more values, run with ``gyrocompass sweep FILE`` on every core or a
Dask cluster (:doc:`/sweeps`).
"""

# %%
# The sweep file
# --------------
# The base scenario is the paper's with a 50-ms run, written next to the sweep file
# by :func:`gyrocompass.io.scenario_to_toml`.
import dataclasses
import shutil
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass.io import load_scenario, scenario_to_toml
from gyrocompass.sweep import read_sweep, sweep

folder = Path(tempfile.mkdtemp(prefix="gyrocompass-sweep-"))
paper = load_scenario(EXAMPLES / "paper.toml")
short = dataclasses.replace(paper, simulation=dataclasses.replace(paper.simulation, duration=0.05))
(folder / "short.toml").write_text(scenario_to_toml(short))
(folder / "sweep.toml").write_text(
    """\
name = "rates-and-offsets"
scenario = "short.toml"
outputs = ["simulate", "modes"]
chunk = 10

[grid]
"initial.alpha_rate" = { start = "0.002 rad/s", stop = "0.01 rad/s", num = 5 }
"pendulum.offset" = ["0.05 mm", "0.1 mm", "0.2 mm", "0.4 mm"]
"""
)

# %%
# Run it
# ------
run = sweep(folder / "sweep.toml", folder / "results", serial=True, progress=False)
print(f"{run.status}: {run.computed} scenarios in {run.wall_time:.2f} s, {run.failed} failed")

# %%
# With pandas
# -----------
# The results directory is a Parquet dataset: one row per scenario, a column per grid
# key and per output (named ``output.column``, SI units).
frame = pd.read_parquet(folder / "results")
columns = ["initial.alpha_rate", "pendulum.offset", "simulate.max_abs_alpha", "modes.slow_period"]
frame[columns].style.format(
    {"pendulum.offset": "{:.2e}", "simulate.max_abs_alpha": "{:.3e}", "modes.slow_period": "{:.1f}"}
)

# %%
# With xarray
# -----------
# :meth:`~gyrocompass.sweep.SweepTable.to_xarray` puts every output on the grid's axes.
# The north-seeking period depends on the offset alone, and shortens as it grows:
dataset = read_sweep(folder / "results").to_xarray()
print(dataset["modes.slow_period"])

# %%
# The figure
# ----------
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2), layout="constrained")
for offset, rows in frame.groupby("pendulum.offset"):
    left.plot(
        rows["initial.alpha_rate"],
        np.degrees(rows["simulate.max_abs_alpha"]) * 3600.0,
        "o-",
        label=f"l = {offset * 1e3:g} mm",
    )
left.set_xlabel("α̇0, rad/s")
left.set_ylabel("largest |α| in 50 ms, arcsec")
left.legend(fontsize=8)
left.grid(alpha=0.3)
period = dataset["modes.slow_period"].isel({"initial.alpha_rate": 0}) / 60.0
# In mm for the axis: the dataset's coordinates are SI.
period = period.assign_coords({"pendulum.offset": period["pendulum.offset"] * 1e3})
period.plot(ax=right, marker="o")
right.set_xlabel("pendulum offset l, mm")
right.set_ylabel("north-seeking period, min")
right.set_title("")
right.grid(alpha=0.3)
plt.show()

# %%
# The results directory is temporary here; remove it.
shutil.rmtree(folder)
