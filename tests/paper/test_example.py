"""examples/paper.toml and the Python definition of the paper's example are the same
scenario: two independent spellings of the inputs, so neither can drift from the other."""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path

import pytest

from gyrocompass.io import load_scenario
from gyrocompass.model import Scenario
from gyrocompass.paper.example import paper_scenario

PAPER = Path(__file__).resolve().parents[2] / "examples" / "paper.toml"

# The file also fixes a start (a nutation excited) and run settings of its own; those are
# choices of the example run, not inputs of the paper's example.
COMPARED = [f.name for f in fields(Scenario) if f.name not in {"initial", "simulation"}]


@pytest.mark.parametrize("field", COMPARED)
def test_paper_toml_is_the_python_definition(field: str) -> None:
    loaded, defined = load_scenario(PAPER), paper_scenario()
    # Exact equality: the units of the file convert to the very same doubles.
    assert getattr(loaded, field) == getattr(defined, field)


def test_the_comparison_covers_the_inputs() -> None:
    assert COMPARED == ["instrument", "base", "earth", "name"]
