"""The certification report: one figure per clause, Markdown and HTML with the figures.

The figures draw each clause's heading-error record with its limit; nothing is computed
here.  Files are written atomically; the HTML carries its figures inline (base64 PNG) so
that it is one self-contained file, the Markdown links the PNGs beside it.
"""

from __future__ import annotations

import base64
import html
import io
import math
from dataclasses import dataclass
from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from gyrocompass._files import atomic_write_bytes, atomic_write_text
from gyrocompass.analysis.marine.certification import Certification, ClauseResult


def clause_figure(result: ClauseResult) -> Figure | None:
    """The heading error of one clause against time (or course) with its limit; None
    when the clause has no record (not evaluated, or a single number)."""
    if len(result.t) == 0:
        return None
    fig = Figure(figsize=(7.0, 3.2))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    if result.key == "residual":
        ax.plot(result.t, result.error, "o-", color="C0", label="residual error")
        ax.set_xlabel("course (deg)")
    else:
        ax.plot(result.t / 3600.0, result.error, color="C0", lw=1.0, label="heading error")
        ax.set_xlabel("time (h)")
    if result.band is not None:
        for sign in (1.0, -1.0):
            ax.axhline(sign * result.band, color="C3", ls="--", lw=1.0)
        ax.plot([], [], color="C3", ls="--", label=f"limit ±{result.band:.3g} deg")
    if result.marker is not None and math.isfinite(result.marker):
        ax.axvline(result.marker / 3600.0, color="C2", lw=1.0, label="settled")
    ax.set_ylabel("error (deg)")
    ax.set_title(f"{result.title}: {result.verdict}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return fig


def png_bytes(fig: Figure, dpi: int = 100) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi)
    return buffer.getvalue()


def _value(x: float, unit: str) -> str:
    if not math.isfinite(x):
        return "—" if math.isnan(x) else "never"
    return f"{x:.3g} {unit}"


def _source(c: ClauseResult) -> str:
    flag = "" if c.confirmed else " (text not confirmed)"
    return f"{c.source}{flag}"


@dataclass(frozen=True)
class ReportFiles:
    """The files of a written report."""

    markdown: Path
    html: Path
    figures: tuple[Path, ...]


def markdown(cert: Certification, figures: dict[str, str]) -> str:
    """The report as Markdown; ``figures`` maps clause keys to relative PNG paths."""
    std = cert.standard
    inst = cert.scenario.instrument
    lines = [
        f"# Certification of '{cert.scenario.name}' against {std.title}",
        "",
        f"Result: **{'STOPPED' if cert.stopped else 'PASS' if cert.passed else 'FAIL'}** "
        f"({sum(c.verdict == 'pass' for c in cert.clauses)} pass, "
        f"{sum(c.verdict == 'fail' for c in cert.clauses)} fail, "
        f"{sum(c.verdict == 'not evaluated' for c in cert.clauses)} not evaluated; "
        f"{cert.wall_time:.0f} s).",
        "",
        *([f"The suite stopped early: {cert.stopped}.", ""] if cert.stopped else []),
        *[
            f"Linear stability: {check.line()}."
            if check.stable
            else f"**Linear stability: {check.line()}.**"
            for check in cert.stability
        ],
        *([""] if cert.stability else []),
        f"Instrument: H = {inst.angular_momentum:.4g} N m s, m l = {inst.pendulosity:.4g} kg m, "
        f"damping {inst.damping}; neglected parts on: "
        f"{', '.join(inst.parts.names()) or 'none'}.  Every evaluated clause is a run of the "
        "nonlinear equations with this instrument, exact or nutation-averaged (the model "
        "column), or their exact equilibrium.",
        "",
        "| clause | source | limit | measured | margin | verdict | model |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in cert.clauses:
        lines.append(
            f"| {c.title} | {_source(c)} | {_value(c.limit, c.unit)} | "
            f"{_value(c.measured, c.unit)} | {_value(c.margin, c.unit)} | {c.verdict} | {c.model} |"
        )
    lines.append("")
    for c in cert.clauses:
        lines += [
            f"## {c.title}",
            "",
            f"- Source: {_source(c)}: {c.source_note}.",
            f"- Conditions: {c.conditions}; {c.model} model.",
            f"- Limit {_value(c.limit, c.unit)}, measured {_value(c.measured, c.unit)}, "
            f"margin {_value(c.margin, c.unit)}: **{c.verdict}**."
            + (f" {c.note}." if c.note else ""),
            "",
        ]
        if c.key in figures:
            lines += [f"![{c.title}]({figures[c.key]})", ""]
    return "\n".join(lines)


def _html(text: str, images: dict[str, bytes]) -> str:
    """A small HTML rendering of the Markdown above, images inline."""
    body: list[str] = []
    in_table = False
    for line in text.splitlines():
        if line.startswith("|"):
            cells = [html.escape(x.strip()) for x in line.strip("|").split("|")]
            if set(line) <= set("|-"):
                continue
            tag = "th" if not in_table else "td"
            if not in_table:
                body.append("<table>")
                in_table = True
            body.append("<tr>" + "".join(f"<{tag}>{x}</{tag}>" for x in cells) + "</tr>")
            continue
        if in_table:
            body.append("</table>")
            in_table = False
        if line.startswith("# "):
            body.append(f"<h1>{html.escape(line[2:])}</h1>")
        elif line.startswith("## "):
            body.append(f"<h2>{html.escape(line[3:])}</h2>")
        elif line.startswith("- "):
            body.append(f"<p>{html.escape(line[2:]).replace('**', '')}</p>")
        elif line.startswith("!["):
            key = line[line.rindex("](") + 2 : -1]
            data = base64.b64encode(images[key]).decode("ascii")
            body.append(f'<img alt="{html.escape(key)}" src="data:image/png;base64,{data}">')
        elif line:
            body.append(f"<p>{html.escape(line).replace('**', '')}</p>")
    if in_table:
        body.append("</table>")
    style = (
        "body{font-family:sans-serif;max-width:60em}td,th{border:1px solid #999;padding:2px 6px}"
    )
    return (
        f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><style>{style}</style>"
        f"<title>certification</title></head><body>\n" + "\n".join(body) + "\n</body></html>\n"
    )


def write_report(cert: Certification, directory: str | Path) -> ReportFiles:
    """Write ``report.md``, ``report.html`` and one PNG per clause into ``directory``
    (created if missing), each atomically."""
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    figures: dict[str, str] = {}
    images: dict[str, bytes] = {}
    paths = []
    for c in cert.clauses:
        fig = clause_figure(c)
        if fig is None:
            continue
        name = f"{c.key}.png"
        data = png_bytes(fig)
        paths.append(atomic_write_bytes(out / name, data))
        figures[c.key] = name
        images[name] = data
    text = markdown(cert, figures)
    md = atomic_write_text(out / "report.md", text + "\n")
    page = atomic_write_text(out / "report.html", _html(text, images))
    return ReportFiles(md, page, tuple(paths))
