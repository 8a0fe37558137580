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
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from gyrocompass._files import atomic_write_bytes, atomic_write_text
from gyrocompass.analysis.marine.certification import Certification, ClauseResult


def _readings_of(result: ClauseResult) -> dict[str, Any] | None:
    """The readings behind a clause's verdict: its own, or those of the run plotted
    (the rolling clause's details hold one set per run)."""
    details = result.details or {}
    if "runs" in details:
        runs = details["runs"]
        return dict(runs[details.get("plotted_run", 0)]) if runs else None
    return details if "readings" in details else None


def _mark_readings(ax: Any, result: ClauseResult, readings: dict[str, Any]) -> None:
    """The settling triple with its 0.7-deg band, the ten readings, and the reading
    that left the band."""
    triple = readings.get("settling_readings") or []
    if triple:
        t3 = [r["time_h"] for r in triple]
        e3 = [r["error_deg"] for r in triple]
        mid = (max(e3) + min(e3)) / 2.0
        ax.fill_between(
            [t3[0], t3[-1]],
            mid - 0.35,
            mid + 0.35,
            color="C2",
            alpha=0.2,
            lw=0,
            label="0.7 deg settling band",
        )
        ax.plot(t3, e3, "s", color="C2", ms=6, mfc="none", label="settling readings (30 min)")
    ten = readings.get("readings") or []
    if ten:
        tt = [r["time_h"] for r in ten]
        ee = [r["error_deg"] for r in ten]
        ax.plot(tt, ee, "o", color="C1", ms=4, label="ten 20-min readings")
        if result.band is not None:
            out = [(x, y) for x, y in zip(tt, ee, strict=True) if abs(y) > result.band]
            if out:
                x, y = max(out, key=lambda p: abs(p[1]))
                ax.plot([x], [y], "X", color="C3", ms=10, label=f"left the band: {y:+.3g} deg")


def clause_figure(result: ClauseResult) -> Figure | None:
    """The heading error of one clause against time (or course) with its limit and what
    the verdict rests on: the settling triple and its 0.7-deg band, the ten readings and
    the one that left the band, the manoeuvre's interval; None when the clause has no
    record (not evaluated, or a single number)."""
    if len(result.t) == 0:
        return None
    fig = Figure(figsize=(7.5, 3.6))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    manoeuvre = result.key in ("speed_change", "course_change")
    if result.key == "residual":
        ax.plot(result.t, result.error, "o-", color="C0", label="residual error")
        ax.set_xlabel("course (deg)")
    elif manoeuvre:
        ax.plot(result.t / 60.0, result.error, color="C0", lw=1.0, label="heading error")
        ax.set_xlabel("time (min)")
        if result.marker is not None:
            what = "turn" if result.key == "course_change" else "stop"
            # A 9-s turn is a sliver beside the hour after it: its end is drawn too.
            ax.axvspan(0.0, result.marker / 60.0, color="C4", alpha=0.3)
            ax.axvline(
                result.marker / 60.0,
                color="C4",
                lw=1.0,
                label=f"{what}: 0 to {result.marker:.3g} s",
            )
        worst = int(np.argmax(np.abs(result.error)))
        ax.plot(
            [result.t[worst] / 60.0],
            [result.error[worst]],
            "X",
            color="C3",
            ms=9,
            label=f"largest {result.error[worst]:+.3g} deg",
        )
    else:
        ax.plot(result.t / 3600.0, result.error, color="C0", lw=0.8, label="heading error")
        ax.set_xlabel("time from switch-on (h)")
        ax.annotate(
            f"switch-on: {result.error[0]:+.3g} deg",
            (0.0, float(result.error[0])),
            xytext=(8, -4),
            textcoords="offset points",
            fontsize=8,
            va="top",
        )
        readings = _readings_of(result)
        if readings is not None:
            _mark_readings(ax, result, readings)
        if result.marker is not None and math.isfinite(result.marker):
            ax.axvline(result.marker / 3600.0, color="C2", lw=1.0, label="settled")
    if result.band is not None:
        for sign in (1.0, -1.0):
            ax.axhline(sign * result.band, color="C3", ls="--", lw=1.0)
        ax.plot([], [], color="C3", ls="--", label=f"limit ±{result.band:.3g} deg")
    ax.set_ylabel("heading error (deg)")
    ax.set_title(f"{result.title}: {result.verdict.upper()}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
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


def _margin(c: ClauseResult) -> str:
    """The margin, or a dash where there is none (a run that never settled)."""
    return _value(c.margin, c.unit) if math.isfinite(c.margin) else "—"


def _source(c: ClauseResult) -> str:
    flag = "" if c.confirmed else " (text not confirmed)"
    return f"{c.source}{flag}"


@dataclass(frozen=True)
class ReportFiles:
    """The files of a written report."""

    markdown: Path
    html: Path
    figures: tuple[Path, ...]


def _verdict(verdict: str) -> str:
    """A verdict as the report prints it: a failure in bold capitals."""
    return "**FAIL**" if verdict == "fail" else verdict


def _instrument(cert: Certification) -> list[str]:
    """The instrument with units and what the run was computed with."""
    prov = cert.provenance
    if prov is None:
        return []
    lines = ["## Instrument and provenance", ""]
    lines += [f"- {p.text()}" for p in prov.instrument]
    lines += [
        f"- Speed corrector: {prov.corrector}: {prov.corrector_formula}; the latitude "
        "corrector removes the classical latitude error of the damping.",
        f"- Earth model: {'; '.join(p.text() for p in prov.earth)}.",
        f"- Exact model: solver {prov.solver}, relative tolerance {prov.tolerance:g}.",
        f"- gyrocompass {prov.version or 'version not recorded'}, commit "
        f"{prov.commit or 'not recorded'}.",
        f"- Scenario file: {prov.scenario_file or 'not recorded'}, SHA-256 "
        f"{prov.scenario_sha256 or 'not recorded'}.",
        "",
    ]
    return lines


def _conditions(cert: Certification) -> list[str]:
    """The standard's conditions and the requirements no clause judges, each with its
    source."""
    std = cert.standard
    lines = ["## The standard's conditions", ""]
    for c in std.conditions:
        flag = "" if c.confirmed else " (text not confirmed)"
        where = f" ({c.clause}{flag})" if c.clause else flag
        lines.append(f"- {c.name}: {c.value}{where}: {c.note}.")
    if std.unevaluated:
        lines += ["", "Requirements not evaluated:", ""]
        for c in std.unevaluated:
            flag = "" if c.confirmed else " (text not confirmed)"
            where = f" ({c.clause}{flag})" if c.clause else flag
            lines.append(f"- {c.name}: {c.value}{where}: {c.note}.")
    return [*lines, ""]


def _readings_table(readings: dict[str, Any], band: float | None) -> list[str]:
    """The settling triple and the ten readings with their times, mean and RMS."""
    lines: list[str] = []
    triple = readings.get("settling_readings") or []
    ten = readings.get("readings") or []
    if not triple and not ten:
        return lines
    phases = any("roll_phase_deg" in r for r in ten)
    head = "| reading | time (h) | heading error (deg) |" + (
        " roll phase (deg) |" if phases else ""
    )
    lines += [head, "|---|---|---|" + ("---|" if phases else "")]
    for n, r in enumerate(triple, 1):
        lines.append(
            f"| settling {n} | {r['time_h']:.3f} | {r['error_deg']:+.4f} |"
            + (" |" if phases else "")
        )
    for n, r in enumerate(ten, 1):
        out = band is not None and abs(r["error_deg"]) > band
        value = f"**{r['error_deg']:+.4f}**" if out else f"{r['error_deg']:+.4f}"
        phase = f" {r['roll_phase_deg']:.0f} |" if phases else ""
        lines.append(f"| {n} | {r['time_h']:.3f} | {value} |{phase}")
    lines.append("")
    if "readings_mean_deg" in readings:
        lines += [
            f"Mean of the ten readings {readings['readings_mean_deg']:+.4f} deg, RMS about it "
            f"{readings['readings_rms_deg']:.4f} deg"
            + (f"; band ±{band:.3g} deg" if band is not None else "")
            + ".",
            "",
        ]
    return lines


def _clause_readings(c: ClauseResult) -> list[str]:
    """The readings behind a clause, per run for the rolling clause."""
    details = c.details or {}
    if "runs" in details:
        lines = [f"- Reading of the clause: {details['reading']}.", ""]
        for run in details["runs"]:
            held = "held" if run["held"] else "did not hold"
            settled = run.get("settled_h")
            when = f"settled at {settled:.3g} h" if settled is not None else "never settled"
            lines += [
                f"Run at {run['motion']}: compass {run['height_m']:.4g} m above the roll "
                f"centre, {when}; the readings {held}.",
                "",
                *_readings_table(run, c.band),
            ]
        return lines
    if "readings" in details and c.key in ("settling", "settle_point", "repeatability"):
        return _readings_table(details, c.band)
    return []


def _degrees(values: tuple[float, ...]) -> str:
    return ", ".join(f"{math.degrees(x):g}" for x in values)


def _scope(cert: Certification) -> list[str]:
    """What the verdict covers: the envelope, or one point of it (not a certification)."""
    env = cert.envelope_conditions
    if env is None:
        return [
            "**QUICK RUN: each clause at one point of its envelope; this is not a certification.**",
            "",
        ]
    return [
        "Each clause is judged at its worst case over the standard's envelope: latitudes "
        f"{_degrees(env.latitudes)} deg, switch-on azimuths {_degrees(env.switch_on_azimuths)} "
        f"deg, 180 deg turns to {' and '.join(env.turn_directions)} from courses "
        f"{_degrees(env.turn_courses)} deg, "
        + " and ".join("stops" if stop else "speed-ups" for stop in env.stops)
        + f" on courses {_degrees(env.speed_courses)} deg (the table of every case below).",
        "",
    ]


def _envelope(cert: Certification) -> list[str]:
    """Every case of the envelope, clause by clause, the worst one marked."""
    if not cert.envelope:
        return []
    titles = {c.key: c.title for c in cert.clauses}
    lines = ["## The envelope", ""]
    for table in cert.envelope:
        failed = sum(case.verdict == "fail" for case in table.cases)
        lines += [
            f"### {titles.get(table.key, table.key)}: {len(table.cases)} cases, {failed} fail",
            "",
            "| latitude (deg) | case | measured | limit | margin | verdict |",
            "|---|---|---|---|---|---|",
        ]
        for k, case in enumerate(table.cases):
            worst = " (worst)" if k == table.worst else ""
            margin = _value(case.margin, case.unit) if math.isfinite(case.margin) else "none"
            lines.append(
                f"| {math.degrees(case.latitude):g} | {case.case}{worst} | "
                f"{_value(case.measured, case.unit)} | {_value(case.limit, case.unit)} | "
                f"{margin} | {_verdict(case.verdict)} |"
            )
        lines.append("")
    return lines


def markdown(cert: Certification, figures: dict[str, str]) -> str:
    """The report as Markdown; ``figures`` maps clause keys to relative PNG paths."""
    std = cert.standard
    inst = cert.scenario.instrument
    result = "STOPPED" if cert.stopped else ("PASS" if cert.passed else "FAIL")
    failed = [c for c in cert.clauses if c.verdict == "fail"]
    lines = [
        f"# Certification of '{cert.scenario.name}' against {std.title}",
        "",
        f"Result: **{result}** "
        f"({sum(c.verdict == 'pass' for c in cert.clauses)} pass, "
        f"{len(failed)} fail, "
        f"{sum(c.verdict == 'not evaluated' for c in cert.clauses)} not evaluated; "
        f"{cert.wall_time:.0f} s).",
        "",
        *[
            f"**FAIL: {c.title}: measured {_value(c.measured, c.unit)} against the limit "
            f"{_value(c.limit, c.unit)}" + (f"; {c.note}" if c.note else "") + ".**"
            for c in failed
        ],
        *([""] if failed else []),
        *_scope(cert),
        *([f"The suite stopped early: {cert.stopped}.", ""] if cert.stopped else []),
        *[
            f"Linear stability: {check.line()}."
            if check.stable
            else f"**Linear stability: {check.line()}.**"
            for check in cert.stability
        ],
        *([""] if cert.stability else []),
        f"Instrument: H = {inst.angular_momentum:.4g} N m s, m l = {inst.pendulosity:.4g} kg m "
        "(every parameter with its unit below).  Every evaluated clause is a run of the "
        "nonlinear equations with this instrument, exact or nutation-averaged (the model "
        "column), or their exact equilibrium.",
        "",
        "| clause | source | limit | measured | margin | verdict | model |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in cert.clauses:
        lines.append(
            f"| {c.title} | {_source(c)} | {_value(c.limit, c.unit)} | "
            f"{_value(c.measured, c.unit)} | {_margin(c)} | {_verdict(c.verdict)} | {c.model} |"
        )
    lines += ["", *_envelope(cert), *_instrument(cert), *_conditions(cert)]
    for c in cert.clauses:
        lines += [
            f"## {c.title}",
            "",
            f"- Source: {_source(c)}: {c.source_note}.",
            f"- Conditions: {c.conditions}; {c.model} model.",
            f"- Limit {_value(c.limit, c.unit)}, measured {_value(c.measured, c.unit)}, "
            f"margin {_margin(c)}: **{c.verdict.upper()}**." + (f" {c.note}." if c.note else ""),
            "",
            *_clause_readings(c),
        ]
        if c.key in figures:
            lines += [f"![{c.title}]({figures[c.key]})", ""]
    return "\n".join(lines)


def _inline(text: str) -> str:
    """One line of the Markdown as HTML: escaped, **bold** as <strong>, a failure in
    red."""
    parts = html.escape(text).split("**")
    out = []
    for n, part in enumerate(parts):
        if n % 2 == 1 and n < len(parts) - 1:
            cls = ' class="fail"' if "FAIL" in part else ""
            out.append(f"<strong{cls}>{part}</strong>")
        else:
            out.append(part)
    return "".join(out)


def _html(text: str, images: dict[str, bytes]) -> str:
    """A small HTML rendering of the Markdown above, images inline."""
    body: list[str] = []
    in_table = False
    for line in text.splitlines():
        if line.startswith("|"):
            cells = [_inline(x.strip()) for x in line.strip("|").split("|")]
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
        elif line.startswith("### "):
            body.append(f"<h3>{html.escape(line[4:])}</h3>")
        elif line.startswith("- "):
            body.append(f"<p>{_inline(line[2:])}</p>")
        elif line.startswith("!["):
            key = line[line.rindex("](") + 2 : -1]
            data = base64.b64encode(images[key]).decode("ascii")
            body.append(f'<img alt="{html.escape(key)}" src="data:image/png;base64,{data}">')
        elif line:
            body.append(f"<p>{_inline(line)}</p>")
    if in_table:
        body.append("</table>")
    style = (
        "body{font-family:sans-serif;max-width:60em}td,th{border:1px solid #999;padding:2px 6px}"
        "strong.fail{color:#b00000;font-size:1.1em}"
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
