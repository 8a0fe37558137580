"""The exact runs the paper's example is checked against: the nutation and the drift.

The example is integrated from rest and with an initial rate about each axis
(:data:`NUTATION_RATE`), briefly and finely to measure the nutation, and longer to
measure the mean drift (:func:`exact_runs`); :mod:`gyrocompass.paper.reproduce` sets
the numbers beside the paper's.
"""

from __future__ import annotations

from dataclasses import dataclass

from gyrocompass.analysis.approximation.drift import DriftMeasurement, exact_drift
from gyrocompass.model import InitialState, Scenario
from gyrocompass.paper import example as ex
from gyrocompass.solvers import Trajectory, simulate

#: Initial rate used to excite the nutation in the exact runs, rad/s.
NUTATION_RATE = 0.01

#: Length and output step of the exact runs that measure the nutation.
NUTATION_RUN = 0.05

NUTATION_STEP = 2e-5

#: Length of the exact runs that measure the mean drift, s (290 nutation periods).
DRIFT_RUN = 0.5


@dataclass(frozen=True)
class ExactRuns:
    """Exact solutions of the paper's example used by the table and the report.

    Attributes
    ----------
    rest
        α0 = β0 = 0 with zero initial rates: the forced motion alone.
    nutation_alpha
        The same with α̇0 = ``NUTATION_RATE``.
    nutation_beta
        The same with β̇0 = ``NUTATION_RATE``.
    drift_alpha, drift_beta
        Drift rates measured on runs of ``DRIFT_RUN`` from each of these initial rates
        (with the zero-rate and reversed-rate runs that isolate the nutation's part).
    drift_alpha_half, drift_beta_half
        The same over half the window: with the full window they extrapolate a drift
        rate that changes within the window to its value at t = 0.
    """

    rest: Trajectory
    nutation_alpha: Trajectory
    nutation_beta: Trajectory
    drift_alpha: DriftMeasurement
    drift_beta: DriftMeasurement
    drift_alpha_half: DriftMeasurement
    drift_beta_half: DriftMeasurement


def exact_runs(scenario: Scenario | None = None) -> ExactRuns:
    """Integrate the paper's example from rest and with each initial rate."""
    base = scenario or ex.paper_scenario()

    def run(initial: InitialState) -> Trajectory:
        return simulate(
            with_state(base, initial),
            duration=NUTATION_RUN,
            output_step=NUTATION_STEP,
            tolerance=1e-15,
        )

    def drift(alpha_rate: float, beta_rate: float, window: float = DRIFT_RUN) -> DriftMeasurement:
        init = InitialState(base.initial.alpha, base.initial.beta, alpha_rate, beta_rate)
        return exact_drift(with_state(base, init), duration=window)

    return ExactRuns(
        rest=run(InitialState()),
        nutation_alpha=run(InitialState(alpha_rate=NUTATION_RATE)),
        nutation_beta=run(InitialState(beta_rate=NUTATION_RATE)),
        drift_alpha=drift(NUTATION_RATE, 0.0),
        drift_beta=drift(0.0, NUTATION_RATE),
        drift_alpha_half=drift(NUTATION_RATE, 0.0, DRIFT_RUN / 2),
        drift_beta_half=drift(0.0, NUTATION_RATE, DRIFT_RUN / 2),
    )


def with_state(sc: Scenario, initial: InitialState) -> Scenario:
    return Scenario(sc.instrument, sc.base, sc.earth, initial, sc.simulation, sc.name)


def with_rates(sc: Scenario, alpha_rate: float, beta_rate: float) -> Scenario:
    return with_state(sc, InitialState(sc.initial.alpha, sc.initial.beta, alpha_rate, beta_rate))
