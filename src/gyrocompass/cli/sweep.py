"""``gyrocompass sweep``: a design sweep or Monte Carlo run, locally or on a Dask cluster."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from gyrocompass.cli import _common

PLOTS = "_plots"
WORKER_TIMEOUT = "60 s"
_EXIT = {"completed": 0, "incomplete": 1, "interrupted": 130}


def register(subparsers: Any) -> None:
    """Add the ``sweep`` command."""
    parser = subparsers.add_parser(
        "sweep",
        help="compute outputs over a grid or a random sample of scenarios (Parquet)",
        description=(
            "Vary keys of a base scenario over a grid and/or a seeded random sample as "
            "SWEEP.toml says (see docs/sweeps.md), compute the outputs it names for every "
            "point, and stream the rows to a Parquet dataset.  Running the same command "
            "again resumes an interrupted sweep."
        ),
    )
    parser.add_argument("sweep", metavar="SWEEP.toml", help="sweep file")
    parser.add_argument(
        "--out", metavar="DIR", help="results directory (default: out/<sweep name>)"
    )
    where = parser.add_mutually_exclusive_group()
    where.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="address of a running Dask scheduler, e.g. tcp://10.0.0.1:8786",
    )
    where.add_argument(
        "--serial", action="store_true", help="compute in this process, without worker processes"
    )
    parser.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="worker processes on this machine, without Dask (default: one per core)",
    )
    parser.add_argument(
        "--worker-timeout",
        metavar="DURATION",
        help=(
            "on Dask, give up (exit 1, the chunks written kept) when no worker able to "
            f"compute the sweep is there for this long (default {WORKER_TIMEOUT})"
        ),
    )
    parser.add_argument(
        "--chunk", type=int, metavar="N", help="scenarios per task (overrides the file's chunk)"
    )
    parser.add_argument(
        "--plot",
        action="store_true",
        help=f"draw the response surfaces into DIR/{PLOTS}/ once the sweep has run",
    )
    parser.add_argument(
        "--no-batch",
        action="store_true",
        help="integrate the scenarios one by one, not several at a time in heyoka's SIMD lanes",
    )
    parser.add_argument("--no-progress", action="store_true", help="do not draw a progress bar")
    parser.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
    parser.set_defaults(handler=run)


def _summary(run: Any, name: str, plots: list[str]) -> dict[str, Any]:
    return {
        "name": name,
        "status": run.status,
        "message": run.message,
        "path": str(run.path),
        "total": run.total,
        "resumed": run.resumed,
        "computed": run.computed,
        "failed": run.failed,
        "lost_chunks": [chunk for chunk, _ in run.lost],
        "wall_time_s": run.wall_time,
        "scenarios_per_s": run.rate,
        "plots": plots,
    }


def _worker_timeout(args: argparse.Namespace) -> float:
    """Check the cluster options and --chunk, before any work; the Dask workers' timeout
    in s."""
    import gyrocompass
    from gyrocompass import sweep

    sweep.check_workers(args.workers, "--workers")
    sweep.check_scheduler(args.scheduler, "--scheduler")
    if args.worker_timeout is not None and args.serial:
        raise gyrocompass.InputError(
            "--worker-timeout is how long to wait for Dask workers; it cannot go with --serial"
        )
    typed = WORKER_TIMEOUT if args.worker_timeout is None else args.worker_timeout
    worker_timeout = _common.quantity(typed, "time", "--worker-timeout")
    if worker_timeout is None or not 0 < worker_timeout < float("inf"):
        raise gyrocompass.InputError(
            f"--worker-timeout must be a positive, finite duration; got {typed!r}"
        )
    if args.chunk is not None and args.chunk < 1:
        raise gyrocompass.InputError(
            f"--chunk must be a whole number of at least 1; got {args.chunk}"
        )
    if args.workers is not None and (args.serial or args.scheduler):
        raise gyrocompass.InputError(
            "--workers sets the number of local worker processes; it cannot go with "
            + ("--serial" if args.serial else "--scheduler")
        )
    return worker_timeout


def run(args: argparse.Namespace) -> int:
    """Check the sweep file and options, run the sweep, report; exit code by status."""
    from gyrocompass import sweep

    worker_timeout = _worker_timeout(args)
    if args.out is not None:
        _common.named(args.out, "--out", "directory")
    spec = sweep.load_sweep(_common.named(args.sweep, "SWEEP.toml"), chunk=args.chunk)
    out = Path(args.out) if args.out else _common.output_dir(spec.name)
    try:
        result = sweep.sweep(
            spec,
            out,
            scheduler=args.scheduler,
            workers=args.workers,
            serial=args.serial,
            batch=not args.no_batch,
            progress=False if args.no_progress else None,
            worker_timeout=worker_timeout,
        )
    except sweep.ClusterError as exc:
        _common.note(f"gyrocompass sweep: {exc}")
        return 1
    return _report(args, result, spec.name, out)


def _report(args: argparse.Namespace, result: Any, name: str, out: Path) -> int:
    """Draw the figures if asked, print the sweep's summary and notes; the exit code of
    its status."""
    from gyrocompass import sweep

    plots: list[str] = []
    if args.plot and result.status != "interrupted":  # a stop does not wait for figures
        table = sweep.read_sweep(out)
        plots = [str(p) for p in sweep.plot_sweep(table, out / PLOTS)]
    if args.json:
        _common.print_json(_summary(result, name, plots))
    else:
        print(
            f"sweep {name}: {result.message} ({result.computed} computed at "
            f"{result.rate:.3g} scenarios/s, {result.resumed} already there, "
            f"{result.failed} with an error)"
        )
        if plots:
            print(f"  plots: {out / PLOTS} ({len(plots)} files)")
    if result.failed:
        _common.note(
            f"gyrocompass sweep: {result.failed} of the scenarios computed have an error; "
            "see the error column"
        )
    if result.status == "interrupted":
        _common.note(f"gyrocompass sweep: {result.message}")
    return _EXIT[result.status]
