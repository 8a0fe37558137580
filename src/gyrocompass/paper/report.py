"""The Markdown report of the reproduction, with its figures."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from gyrocompass.io import atomic_write_text
from gyrocompass.paper.reproduce import Reproduction
from gyrocompass.paper.table import Row


def format_value(x: float | None) -> str:
    if x is None:
        return "—"
    if x == 0.0:
        return "0"
    return f"{x:.6g}" if 1e-3 <= abs(x) < 1e5 else f"{x:.4e}"


def _rel(row: Row) -> str:
    rel = row.relative_difference
    return "—" if rel is None else f"{rel:+.2%}"


def markdown_table(rows: tuple[Row, ...] | list[Row]) -> str:
    head = (
        "| quantity | eq. | paper | recomputed | exact | unit | rel. diff. | verdict | note |\n"
        "|---|---|---|---|---|---|---|---|---|\n"
    )
    body = "".join(
        f"| {r.quantity} | {r.equation} | {r.printed if r.printed is not None else '—'} | "
        f"{format_value(r.recomputed)} | {format_value(r.exact)} | {r.unit} | {_rel(r)} | "
        f"{r.verdict} | {r.note} |\n"
        for r in rows
    )
    return head + body


def markdown(rep: Reproduction, figures: dict[str, str] | None = None) -> str:
    """The whole report as Markdown; ``figures`` maps captions to relative PNG paths."""
    lines = [
        "# The paper's example, recomputed",
        "",
        "Levchuk & Tsidylo, *Deviation of a gyrocompass rotor on a moving base* (2012). "
        "Each printed number beside the value recomputed by the paper's own method from the "
        "paper's inputs, and the value from the exact numerical solution of the full "
        "nonlinear equations where one applies. Verdicts: *agrees* (within 0.1%), "
        "*differs within rounding* (the recomputed value rounds to the printed digits), "
        "*differs* (with the reason).",
        "",
    ]
    counts: dict[str, int] = {}
    for r in rep.rows:
        counts[r.verdict] = counts.get(r.verdict, 0) + 1
    lines.append("Summary: " + ", ".join(f"{n} {v}" for v, n in sorted(counts.items())) + ".\n")
    bounds = [*(i for _, i in rep.sections), len(rep.rows)]
    for (title, start), end in zip(rep.sections, bounds[1:], strict=True):
        lines += [f"## {title}", "", markdown_table(rep.rows[start:end])]
    for caption, path in (figures or {}).items():
        lines += [f"![{caption}]({path})", "", f"*{caption}*", ""]
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class ReportFiles:
    """Paths of what :func:`write_report` wrote."""

    markdown: Path
    figures: tuple[Path, ...]


def write_report(rep: Reproduction, directory: Path) -> ReportFiles:
    """Write ``report.md`` and its figures into ``directory``."""
    directory.mkdir(parents=True, exist_ok=True)
    figures: dict[str, str] = {}
    out = directory / "report.md"
    atomic_write_text(out, markdown(rep, figures))
    return ReportFiles(out, tuple(directory / p for p in figures.values()))
