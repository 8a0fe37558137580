"""Design sweeps and Monte Carlo: many scenarios, computed locally or on Dask, to Parquet.

A sweep varies keys of a base scenario file over a grid and/or a seeded random sample
and collects named outputs (:data:`OUTPUTS`) for every point (see docs/sweeps.md)::

    from gyrocompass.sweep import read_sweep, sweep

    run = sweep("examples/sweep-chart.toml", "out/sweep-chart")
    table = read_sweep("out/sweep-chart")      # table.frame is a pandas DataFrame

Running a sweep (Dask, pyarrow, tqdm) and reading its results (pandas) are imported on
first use, so that a worker process that only computes points loads neither.
"""

from gyrocompass._lazy import lazy_exports
from gyrocompass.sweep.axes import DISTRIBUTIONS, GridAxis, RandomAxis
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
from gyrocompass.sweep.spec import Sweep, load_sweep, parse_sweep

_LAZY = {
    "MANIFEST": "gyrocompass.sweep.run",
    "WORKERS_PER_CORE": "gyrocompass.sweep.cluster",
    "WORKER_TIMEOUT": "gyrocompass.sweep.cluster",
    "ClusterError": "gyrocompass.sweep.cluster",
    "check_scheduler": "gyrocompass.sweep.cluster",
    "check_worker_timeout": "gyrocompass.sweep.cluster",
    "check_workers": "gyrocompass.sweep.cluster",
    "SweepRun": "gyrocompass.sweep.run",
    "schema": "gyrocompass.sweep.run",
    "sweep": "gyrocompass.sweep.run",
    "QUANTILES": "gyrocompass.sweep.results",
    "Spread": "gyrocompass.plots.sweep",
    "Surface": "gyrocompass.plots.sweep",
    "SweepTable": "gyrocompass.sweep.results",
    "plot_sweep": "gyrocompass.sweep.results",
    "read_sweep": "gyrocompass.sweep.results",
}

__getattr__, __dir__ = lazy_exports(__name__, _LAZY)


__all__ = [
    "DISTRIBUTIONS",
    "MANIFEST",
    "OUTPUTS",
    "QUANTILES",
    "WORKERS_PER_CORE",
    "WORKER_TIMEOUT",
    "ClusterError",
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
    "check_scheduler",
    "check_worker_timeout",
    "check_workers",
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
