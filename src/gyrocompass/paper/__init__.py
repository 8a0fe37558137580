"""The paper's numerical example: inputs, the row-by-row reproduction, the report."""

from gyrocompass.paper.conclusions import Claim, Evidence, conclusions, started_conclusions
from gyrocompass.paper.example import paper_scenario
from gyrocompass.paper.report import (
    ReportFigure,
    ReportFiles,
    approximation_figures,
    draw_figures,
    drift_figure,
    report_figures,
    write_report,
)
from gyrocompass.paper.reproduce import Reproduction, reproduce_paper
from gyrocompass.paper.table import Row

__all__ = [
    "Claim",
    "Evidence",
    "ReportFigure",
    "ReportFiles",
    "Reproduction",
    "Row",
    "approximation_figures",
    "conclusions",
    "draw_figures",
    "drift_figure",
    "paper_scenario",
    "report_figures",
    "reproduce_paper",
    "started_conclusions",
    "write_report",
]
