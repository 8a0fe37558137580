"""The paper's numerical example: inputs, the row-by-row reproduction, the report."""

from gyrocompass.paper.conclusions import Claim, Evidence, conclusions, started_conclusions
from gyrocompass.paper.example import paper_scenario
from gyrocompass.paper.report import (
    ReportFiles,
    draw_approximation_figures,
    draw_drift_figure,
    draw_figures,
    write_report,
)
from gyrocompass.paper.reproduce import Reproduction, reproduce_paper
from gyrocompass.paper.table import Row

__all__ = [
    "Claim",
    "Evidence",
    "ReportFiles",
    "Reproduction",
    "Row",
    "conclusions",
    "draw_approximation_figures",
    "draw_drift_figure",
    "draw_figures",
    "paper_scenario",
    "reproduce_paper",
    "started_conclusions",
    "write_report",
]
