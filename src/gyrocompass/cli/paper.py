"""``gyrocompass paper``: the paper's numerical example, row by row."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "paper",
        help="reproduce the paper's numerical example row by row",
        description=(
            "Recompute every number the paper prints for its example, beside the printed "
            "value and the exact numerical solution, with a verdict for each row."
        ),
    )
    parser.add_argument("--json", action="store_true", help="print the rows as JSON")
    parser.add_argument(
        "--report", metavar="DIR", help="write a Markdown report with figures into DIR"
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


def run(args: argparse.Namespace) -> int:
    from gyrocompass.cli._common import note
    from gyrocompass.io import to_json
    from gyrocompass.paper import conclusions, reproduce_paper, write_report

    rep = reproduce_paper()
    rows = rep.to_list()
    claims = conclusions(rep)
    if args.report:
        files = write_report(rep, Path(args.report), claims)
        note(f"report written to {files.markdown}")
    if args.json:
        sys.stdout.write(to_json({"rows": rows, "claims": [c.to_dict() for c in claims]}))
    else:
        sys.stdout.write(_table(rows) + "\n" + _claims([c.to_dict() for c in claims]) + "\n")
    return 0
