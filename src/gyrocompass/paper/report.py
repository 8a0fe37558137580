"""The Markdown report of the reproduction, with its figures."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gyrocompass._files import atomic_write_text
from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.model import InitialState, Scenario
from gyrocompass.paper.conclusions import Claim, Evidence
from gyrocompass.paper.reproduce import NUTATION_RATE, Reproduction
from gyrocompass.paper.table import Row
from gyrocompass.solvers import simulate


def format_value(x: float | None) -> str:
    if x is None:
        return "—"
    if x == 0.0:
        return "0"
    return f"{x:.6g}" if 1e-3 <= abs(x) < 1e5 else f"{x:.4e}"


def _rel(row: Row) -> str:
    rel = row.relative_difference
    if rel is None:
        return "—"
    return f"{rel:+.2%}" if math.isfinite(rel) else "printed 0"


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


def claims_markdown(claims: Sequence[Claim]) -> str:
    """The paper's claims with their evidence and verdicts, as Markdown."""
    lines = ["## The paper's claims", ""]
    for c in claims:
        lines += [f"**{c.verdict}** ({c.place}): {c.claim}. {c.note}.", ""]
        lines.append(markdown_evidence(c.evidence))
    return "\n".join(lines)


def markdown_evidence(evidence: Sequence[Evidence]) -> str:
    head = "| evidence | approximate | exact | unit | conditions |\n|---|---|---|---|---|\n"
    return head + "".join(
        f"| {e.quantity} | {format_value(e.approximate)} | {format_value(e.exact)} | {e.unit} | "
        f"{e.conditions or '—'} |\n"
        for e in evidence
    )


def markdown(
    rep: Reproduction, figures: Mapping[str, str] | None = None, claims: Sequence[Claim] = ()
) -> str:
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
    if claims:
        lines.append(claims_markdown(claims))
    for caption, path in (figures or {}).items():
        lines += [f"![{caption}]({path})", "", f"*{caption}*", ""]
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class ReportFiles:
    """Paths of what :func:`write_report` wrote."""

    markdown: Path
    figures: tuple[Path, ...]


#: Initial rate of the run shown against the approximations, rad/s: large enough that
#: the second-order terms stand well above the integration error.
FIGURE_RATE = 1.0


@dataclass(frozen=True)
class ReportFigure:
    """One figure of the report, computed and ready to draw.

    Attributes
    ----------
    caption
        Its caption in the report.
    file_name
        The PNG it is drawn into.
    plot
        The name of the function of :mod:`gyrocompass.plots` that draws it.
    args, kwargs
        Its arguments but the ``path``: the curves and numbers, computed (plain data
        that pickles, so that another process can draw it,
        :class:`gyrocompass.plots.draw.FigureProcess`).
    """

    caption: str
    file_name: str
    plot: str
    args: tuple[Any, ...]
    kwargs: Mapping[str, Any]

    def draw(self, directory: Path) -> Path:
        """Draw the figure into ``directory`` in this process; returns the PNG's path."""
        from gyrocompass import plots  # matplotlib: only for figures

        drawing = getattr(plots, self.plot)
        path: Path = drawing(*self.args, path=directory / self.file_name, **self.kwargs)
        return path


def _approximation_figure(base: Scenario, beta0: float, caption: str, name: str) -> ReportFigure:
    """First and second approximations against an exact run with α̇0 = FIGURE_RATE."""
    sc = Scenario(
        base.instrument,
        base.base,
        base.earth,
        InitialState(base.initial.alpha, beta0, FIGURE_RATE, 0.0),
        base.simulation,
        base.name,
    )
    from gyrocompass.plots.data import Curve  # no matplotlib: the data alone

    run = simulate(sc, duration=0.02, output_step=1e-5, tolerance=1e-15)
    curves = {
        "(19)-(21), paper's closed form": ap.closed_form(sc).evaluate(run.t),
        "first approximation, corrected": ap.first_approximation(sc, corrected=True).evaluate(
            run.t
        ),
        "second approximation, corrected": av.second_approximation(sc, corrected=True).evaluate(
            run.t
        ),
    }
    args = (
        run.t,
        Curve(run.alpha, run.beta),
        {k: Curve(v.alpha, v.beta) for k, v in curves.items()},
    )
    title = (
        f"Paper's instrument and base, α0 = 0, β0 = {beta0:g} rad, "
        f"α̇0 = {FIGURE_RATE:g} rad/s: approximations against the exact solution"
    )
    return ReportFigure(caption, name, "plot_approximations", args, {"title": title})


def approximation_figures(scenario: Scenario) -> tuple[ReportFigure, ...]:
    """The figures of the first and second approximations against the exact solution.

    They need the scenario alone, not its reproduction, so they can be computed and
    drawn while :func:`~gyrocompass.paper.reproduce_paper` and the claims run."""
    return (
        _approximation_figure(
            scenario,
            0.0,
            "The first and second approximations against the exact α(t), β(t) at the "
            "paper's α0 = β0 = 0 (the second-order terms vanish with sin β0: both errors are "
            "third order)",
            "approximations.png",
        ),
        _approximation_figure(
            scenario,
            0.3,
            "The same with β0 = 0.3 rad, where the second approximation removes the "
            "second-order error",
            "approximations_tilted.png",
        ),
    )


def drift_figure(rep: Reproduction) -> ReportFigure:
    """The figure of the measured against the predicted mean drift rates (the
    reproduction's rows and exact runs)."""
    from gyrocompass.plots.data import DriftCase

    cases = []
    for label, drift in (("α̇0", rep.runs.drift_alpha), ("β̇0", rep.runs.drift_beta)):
        for axis, sym in (("alpha", "⟨α̇2⟩"), ("beta", "⟨β̇2⟩")):
            rows = [r for r in rep.rows if r.quantity.startswith(f"{sym} / {label}²")]
            rule = next(r for r in rows if "paper's rule" in r.quantity)
            full = next(r for r in rows if "complete" in r.quantity)
            fit = getattr(drift, f"{axis}_even")
            scale = NUTATION_RATE**2
            predicted = {
                "printed formula": rule.paper,
                "paper's rule, recomputed": rule.recomputed,
                "complete second order": full.recomputed,
            }
            cases.append(
                DriftCase(
                    f"{sym} for {label}",
                    fit.slope / scale,
                    fit.uncertainty / scale,
                    {k: v for k, v in predicted.items() if v is not None},
                )
            )
    title = "Mean drift of the frames: predicted against measured"
    return ReportFigure(
        "Measured against predicted mean drift rates",
        "drift.png",
        "plot_drifts",
        (cases,),
        {"title": title},
    )


def report_figures(rep: Reproduction) -> tuple[ReportFigure, ...]:
    """Every figure of the report, in its order."""
    return (*approximation_figures(rep.scenario), drift_figure(rep))


def draw_figures(rep: Reproduction, directory: Path) -> dict[str, str]:
    """Draw the report's figures (:func:`report_figures`) into ``directory`` in this
    process; returns caption -> file name."""
    directory.mkdir(parents=True, exist_ok=True)
    return {f.caption: f.draw(directory).name for f in report_figures(rep)}


def write_report(
    rep: Reproduction,
    directory: Path,
    claims: Sequence[Claim] = (),
    *,
    figures: Mapping[str, str] | None = None,
) -> ReportFiles:
    """Write ``report.md`` and its figures into ``directory`` (``figures``: those
    :func:`draw_figures` has drawn there already, caption -> file name)."""
    directory.mkdir(parents=True, exist_ok=True)
    drawn = dict(draw_figures(rep, directory) if figures is None else figures)
    out = directory / "report.md"
    atomic_write_text(out, markdown(rep, drawn, claims))
    return ReportFiles(out, tuple(directory / p for p in drawn.values()))
