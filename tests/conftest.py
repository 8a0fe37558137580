"""Fixtures shared by the whole suite, built from the package's own definition of the
paper's example (:mod:`gyrocompass.paper.example`)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from gyrocompass.model import InitialState, Scenario
from gyrocompass.paper import example


@pytest.fixture
def paper_scenario() -> Scenario:
    """The paper's example with the nutation excited by an initial rate α̇ = 0.01 rad/s."""
    return replace(
        example.paper_scenario(InitialState(alpha_rate=0.01)), name="paper, nutation excited"
    )
