"""The data the comparison figures draw, in a module of its own without matplotlib: the
report computes them in one process and may draw them in another."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class Curve:
    """One solution sampled on the common time grid: α(t) and β(t) in rad."""

    alpha: NDArray[np.float64]
    beta: NDArray[np.float64]


@dataclass(frozen=True)
class DriftCase:
    """Drift rates of one case, rad/s: the measured value with its uncertainty and the
    predictions to set beside it (name -> value)."""

    label: str
    measured: float
    uncertainty: float
    predicted: Mapping[str, float]
