"""Design sweeps and Monte Carlo: many scenarios, computed locally or on Dask, to Parquet.

A sweep varies keys of a base scenario file over a grid and/or a seeded random sample
and collects named outputs (:data:`OUTPUTS`) for every point (see docs/sweeps.md)::

    from gyrocompass.sweep import load_sweep, read_sweep, sweep

    run = sweep("examples/sweep-latitude.toml", "out/sweep")
    table = read_sweep("out/sweep")      # table.frame is a pandas DataFrame
"""

from gyrocompass.sweep.evaluate import evaluate_chunk, evaluate_point
from gyrocompass.sweep.outputs import (
    OUTPUTS,
    Column,
    Output,
    Selection,
    output,
    register_output,
    select,
)
from gyrocompass.sweep.results import (
    QUANTILES,
    Spread,
    Surface,
    SweepTable,
    plot_sweep,
    read_sweep,
)
from gyrocompass.sweep.run import MANIFEST, SweepRun, schema, sweep
from gyrocompass.sweep.spec import (
    DISTRIBUTIONS,
    GridAxis,
    RandomAxis,
    Sweep,
    load_sweep,
    parse_sweep,
)

__all__ = [
    "DISTRIBUTIONS",
    "MANIFEST",
    "OUTPUTS",
    "QUANTILES",
    "Column",
    "GridAxis",
    "Output",
    "RandomAxis",
    "Selection",
    "Spread",
    "Surface",
    "Sweep",
    "SweepRun",
    "SweepTable",
    "evaluate_chunk",
    "evaluate_point",
    "load_sweep",
    "output",
    "parse_sweep",
    "plot_sweep",
    "read_sweep",
    "register_output",
    "schema",
    "select",
    "sweep",
]
