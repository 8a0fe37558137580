"""The instrument's linear stability at rest at the latitudes of a standard's suite, which
decides the model its clauses are integrated with."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from gyrocompass.analysis.marine.clauses import (
    Options,
    _at_rest,
    _manoeuvre_latitude,
    _run_up_latitude,
)
from gyrocompass.analysis.marine.standards import (
    HOUR,
    Standard,
)
from gyrocompass.analysis.steady.modes import modes
from gyrocompass.model import (
    Scenario,
)
from gyrocompass.solvers.averaged import MAX_NUTATION_GROWTH


@dataclass(frozen=True)
class StabilityCheck:
    """The instrument's linear stability at rest at one latitude of the suite.

    Attributes
    ----------
    latitude
        rad: the run-ups' (the standard's top latitude) or the manoeuvres'.
    nutation_growth, slow_growth
        The largest real parts of the nutation pair and of the slow pair of
        :func:`~gyrocompass.analysis.steady.modes.modes`, 1/s; positive grows.
    stable
        False if either grows by more than
        :data:`~gyrocompass.solvers.averaged.MAX_NUTATION_GROWTH` (0.1 %) over an hour
        (:data:`STABILITY_HORIZON`), the stretch the run-ups are integrated in; a rate
        at the rounding level of the eigen-solver (an undamped instrument's) is far
        below that.
    """

    latitude: float
    nutation_growth: float
    slow_growth: float
    stable: bool

    def line(self) -> str:
        """One line for the report."""
        lat = f"latitude {math.degrees(self.latitude):g} deg"
        rates = (
            f"nutation growth {self.nutation_growth:.3g} 1/s, slow mode {self.slow_growth:.3g} 1/s"
        )
        if self.stable:
            return f"stable at {lat}: {rates}"
        pairs = (("nutation", self.nutation_growth), ("slow mode", self.slow_growth))
        grows = " and the ".join(name for name, rate in pairs if _grows(rate))
        return f"UNSTABLE at {lat}: the {grows} grows ({rates}); the clauses use the exact model"

    def to_dict(self) -> dict[str, Any]:
        return {
            "latitude_deg": math.degrees(self.latitude),
            "nutation_growth_1_s": self.nutation_growth,
            "slow_growth_1_s": self.slow_growth,
            "stable": self.stable,
        }


#: The longest stretch of the suite in one model choice: a run-up is integrated an hour
#: at a time (the nutation's growth over it decides the model of each hour).
STABILITY_HORIZON = HOUR


def stability(scenario: Scenario, std: Standard, options: Options) -> tuple[StabilityCheck, ...]:
    """The instrument's linear stability at rest at the suite's latitudes (the run-ups',
    then the manoeuvres' if it differs), from :func:`~gyrocompass.analysis.steady.modes.modes`.

    A nutation that grows over an hour by more than
    :data:`~gyrocompass.solvers.averaged.MAX_NUTATION_GROWTH` (damping in tilt without a
    nutation damper: a circulatory torque, Kelvin-Tait-Chetaev) or a slow mode that grows
    makes the check fail; ``auto`` then integrates the clauses with the exact model.
    """
    out = []
    for phi in dict.fromkeys(
        (_run_up_latitude(scenario, std), _manoeuvre_latitude(scenario, std, options))
    ):
        mo = modes(_at_rest(scenario, phi))
        stable = not (_grows(mo.nutation_growth) or _grows(mo.slow_growth))
        out.append(StabilityCheck(phi, mo.nutation_growth, mo.slow_growth, stable))
    return tuple(out)


def _grows(rate: float) -> bool:
    return rate * STABILITY_HORIZON > MAX_NUTATION_GROWTH
