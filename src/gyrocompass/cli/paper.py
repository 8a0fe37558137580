"""``gyrocompass paper``: the paper's numerical example, row by row."""

from __future__ import annotations

import argparse
import contextlib
import os
import shutil
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

#: The files ``--report`` writes (none of them may be a directory).
REPORT_FILES = ("report.md", "approximations.png", "approximations_tilted.png", "drift.png")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "paper",
        help="reproduce the paper's numerical example row by row",
        epilog=(
            "exit status: 0 done; 1 the report could not be written (the table is still "
            "printed); 2 bad input; 130 interrupted by Ctrl-C, SIGTERM or SIGHUP (no report "
            "is written)"
        ),
        description=(
            "Recompute every number the paper prints for its example, beside the printed "
            "value and the exact numerical solution, with a verdict for each row."
        ),
    )
    parser.add_argument("--json", action="store_true", help="print the rows as JSON")
    parser.add_argument(
        "--report",
        metavar="DIR",
        help="write a Markdown report with figures into DIR (all files or none: an "
        "interrupted or failed write leaves DIR as it was)",
    )
    parser.set_defaults(handler=run)


def _table(rows: list[dict[str, object]]) -> str:
    from gyrocompass.paper.report import format_value

    cols = ("quantity", "equation", "paper", "recomputed", "exact", "unit", "verdict")
    cells = [
        [
            str(r["quantity"]),
            str(r["equation"]),
            str(r["printed"]) if r["printed"] is not None else "—",
            format_value(r["recomputed"]),  # type: ignore[arg-type]
            format_value(r["exact"]),  # type: ignore[arg-type]
            str(r["unit"]),
            str(r["verdict"]),
        ]
        for r in rows
    ]
    widths = [max(len(c), *(len(row[i]) for row in cells)) for i, c in enumerate(cols)]
    lines = ["  ".join(c.ljust(w) for c, w in zip(cols, widths, strict=True))]
    lines.append("  ".join("-" * w for w in widths))
    for row, r in zip(cells, rows, strict=True):
        lines.append("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)))
        if r["verdict"] == "differs":
            lines.append(" " * 4 + f"-> {r['note']}")
    return "\n".join(lines)


def _claims(claims: list[dict[str, object]]) -> str:
    lines = ["", "The paper's claims", "------------------"]
    for c in claims:
        lines.append(f"[{c['verdict']}] {c['place']}: {c['claim']}")
        lines.append(" " * 4 + f"-> {c['note']}")
    return "\n".join(lines)


def _reproduction_and_claims(staging: Path | None) -> tuple[Any, Any, Any]:
    """The reproduction and the claims, computed while threads run the claims' Floquet
    checks and, when a report is asked for, a process of its own draws the figures into
    ``staging`` (:class:`~gyrocompass.plots.draw.FigureProcess`: matplotlib's drawing
    would otherwise hold the interpreter the rest needs).  Returns ``(reproduction,
    claims, figures)`` with ``figures`` the report's figures, drawn (or the
    :class:`~gyrocompass.plots.draw.FigureError` that stopped them).  An interruption
    ends the drawing process before it goes on, so that nothing writes into a staging
    directory being removed."""
    if staging is None:
        return _analyses(None)
    from gyrocompass.cli._signals import STOP_SIGNALS, Aborted, signals_deferred
    from gyrocompass.plots.draw import FigureError, FigureProcess

    folder = staging
    failed: FigureError | None = None
    with contextlib.ExitStack() as owned:
        # A signal while the process starts waits until it is owned, to be ended.
        with signals_deferred(STOP_SIGNALS, "starting the figures' process", note=False) as held:
            try:
                # Started first: it loads matplotlib while this process loads the analysis.
                drawing = owned.enter_context(FigureProcess())
            except FigureError as exc:
                failed = exc
        if held.signum is not None:
            raise Aborted("while the figures' process started")
        if failed is not None:  # no report, but the table and the claims
            rep, claims, _ = _analyses(None)
            return rep, claims, failed

        def draw(figure: Any) -> None:
            drawing.draw(figure.plot, *figure.args, path=folder / figure.file_name, **figure.kwargs)

        rep, claims, figures = _analyses(draw)
        try:
            drawing.finish()
        except FigureError as exc:  # the report cannot be written; the rest is printed
            return rep, claims, exc
    return rep, claims, figures


def _analyses(draw: Callable[[Any], None] | None) -> tuple[Any, Any, list[Any]]:
    """The reproduction and the claims; each figure, once computed (in a thread: the
    figures of the approximations need the scenario alone and start before the
    reproduction), goes to ``draw``."""
    from gyrocompass.paper import (
        approximation_figures,
        drift_figure,
        paper_scenario,
        reproduce_paper,
        started_conclusions,
    )

    sc = paper_scenario()
    if draw is None:
        with started_conclusions(sc) as claims_of:
            rep = reproduce_paper(sc)
            return rep, claims_of(rep), []
    figures: list[Any] = []

    def send(computed: Sequence[Any]) -> None:
        for figure in computed:
            figures.append(figure)
            draw(figure)

    # One thread: the figures are sent in the report's order.
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="figures") as pool:
        first = pool.submit(lambda: send(approximation_figures(sc)))
        with started_conclusions(sc) as claims_of:
            rep = reproduce_paper(sc)
            last = pool.submit(lambda: send([drift_figure(rep)]))
            claims = claims_of(rep)
        first.result()  # a figure whose data failed: raised here
        last.result()
    return rep, claims, figures


def _report(rep: Any, claims: Any, drawn: Any, staging: Path, directory: Path) -> list[Path]:
    """Write the report into ``staging`` (a directory inside ``directory`` holding the
    figures ``drawn``), then move every file into place: a report is all of one run,
    never part of one and part of another.  An interruption or a write failure removes
    the staging directory (``directory`` keeps what it had) and raises."""
    from gyrocompass.cli._common import STOP_SIGNALS, Aborted, signals_deferred
    from gyrocompass.paper import write_report

    try:
        if isinstance(drawn, OSError):
            raise drawn
        figures = {f.caption: f.file_name for f in drawn}
        files = write_report(rep, staging, claims, figures=figures)
        written = []
        # Moving is quick: a signal now waits until every file is in place.
        with signals_deferred(STOP_SIGNALS, "moving the report into place") as seen:
            for path in (files.markdown, *files.figures):
                os.replace(path, directory / path.name)
                written.append(directory / path.name)
        if seen.signum is not None:
            raise Aborted("after the report was written")
        return written
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _write(rep: Any, claims: Any, drawn: Any, staging: Path, directory: Path) -> int:
    """Write the report; a write failure is one note (exit status 1)."""
    from gyrocompass.cli._common import note

    try:
        written = _report(rep, claims, drawn, staging, directory)
    except OSError as exc:
        note(
            f"gyrocompass paper: the report could not be written into {directory} "
            f"({exc.strerror}); {directory} was left as it was"
        )
        return 1
    note(f"report written to {written[0]}")
    return 0


def run(args: argparse.Namespace) -> int:
    from gyrocompass.cli import _common
    from gyrocompass.io.export import to_json

    lock = None
    if args.report is not None:
        _common.named(args.report, "--report", "directory")
    if args.report:
        # Checked before the minutes of work, not after them.
        lock = _common.prepare_output(Path(args.report), REPORT_FILES, "--report")
    code = 0
    staging = None
    try:
        with _common.signals_interrupt(_common.STOP_SIGNALS, abort=True):
            if lock is not None:
                # Named after its process: a killed run's is removed by the next one.
                staging = _common.staging_directory(Path(args.report) / "report")
            rep, claims, drawn = _reproduction_and_claims(staging)
            if staging is not None:
                code = _write(rep, claims, drawn, staging, Path(args.report))
    except (KeyboardInterrupt, _common.Aborted) as exc:
        if lock is None:
            raise KeyboardInterrupt from None  # the command line's one line says so
        done = "after the report was written" in str(exc)
        _common.note(
            f"gyrocompass paper: interrupted; the report in {args.report} is "
            + ("complete" if done else "not written (the directory was left as it was)")
        )
        return 130
    finally:
        if staging is not None:
            shutil.rmtree(staging, ignore_errors=True)
        if lock is not None:
            lock.release()
    rows = rep.to_list()
    if args.json:
        sys.stdout.write(to_json({"rows": rows, "claims": [c.to_dict() for c in claims]}))
    else:
        sys.stdout.write(_table(rows) + "\n" + _claims([c.to_dict() for c in claims]) + "\n")
    return code
