"""What a Floquet analysis will cost, known before it starts.

One analysis integrates the variational equations (the 4 states and their 16 variations)
over a period :math:`T` of the excitation, once per Newton step of the search for the
periodic motion.  The Taylor integrator's steps follow the fastest motion over that
period (:func:`gyrocompass.solvers.estimate.rates` of the excited scenario: the
nutation, a pendulum, the damping, the excitation itself), so a period that spans
:math:`10^{30}` nutation periods, or an amplitude that makes the pendulum swing at
:math:`10^{15}` rad/s, is known to be out of reach before the first step.  For the
scaled-inertia analysis (:func:`~gyrocompass.analysis.stability.slow_floquet`,
``"scaled"``) the nutation is that of the scaled instrument; the reduced model
(``"reduced"``) has no nutation at all.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from gyrocompass.analysis.stability.periodic import Excitation, PeriodicSystem
from gyrocompass.model import Scenario
from gyrocompass.solvers.estimate import RateSource, rates

#: Taylor steps of the variational flow per period of the fastest motion, at the
#: analyses' tolerance 1e-15: 6.0 on the paper's example (2984 steps over the 500
#: periods of the scaled nutation in one period of its slow heave tongue).
STEPS_PER_PERIOD = 6.0
#: Seconds per Taylor step of the variational flow: 17 µs on the paper's example
#: (0.105 s for 5959 steps at twice the steps a period, one core of a shared 2-core
#: machine).
STEP_SECONDS = 17e-6
#: Integrations of a period per analysis: the Newton search for the periodic motion
#: takes 3 or 4 from the quiet base's rest point (the paper's example).
FLOWS = 4
#: The scaled-inertia analysis repeats the search at larger scales, each cheaper by the
#: scale's factor: at most twice the steps of the finest scale.
SLOW_RUNS = 2.0
#: The reduced model is analysed twice (with and without its Newton step).
REDUCED_RUNS = 2.0
#: Seconds per Taylor step of the reduced model's variational flow (compact mode, 2
#: states): 55 µs on the paper's example (one core of a shared 2-core machine).
REDUCED_STEP_SECONDS = 55e-6


@dataclass(frozen=True)
class FloquetCost:
    """The expected cost of one Floquet analysis.

    Attributes
    ----------
    period
        :math:`T`, s: the excitation's period, integrated once per Newton step.
    fastest
        The fastest motion over it, with the scenario key (or excitation) setting it;
        for the scaled-inertia analysis the nutation is the scaled instrument's.
    steps
        Expected Taylor steps of the whole analysis.
    seconds
        Expected wall-clock time of the whole analysis on one core.
    """

    period: float
    fastest: RateSource
    steps: float
    seconds: float


def floquet_cost(
    scenario: Scenario, excitation: Excitation, *, slow: bool = False, slow_method: str = "reduced"
) -> FloquetCost:
    """The expected cost of :func:`~gyrocompass.analysis.stability.floquet` (or, with
    ``slow``, :func:`~gyrocompass.analysis.stability.slow_floquet` by ``slow_method``)
    of ``scenario`` shaken by ``excitation``: :data:`FLOWS` integrations of the period,
    at :data:`STEPS_PER_PERIOD` steps per period of the fastest motion and
    :data:`STEP_SECONDS` a step (the reduced model: without the nutation, at
    :data:`REDUCED_STEP_SECONDS` a step).  Nothing is integrated or compiled.

    Raises
    ------
    InputError
        As :func:`~gyrocompass.analysis.stability.floquet` for a scenario it refuses (a
        ship on legs, a liquid ballistic).
    """
    ps = PeriodicSystem.of(scenario, excitation)
    sources = rates(ps.scenario)
    runs, step_seconds = 1.0, STEP_SECONDS
    w_n, w_s = ps.mode_frequencies() if slow else (0.0, 0.0)
    # Not slow (k <= 1): slow_floquet refuses, and this is the direct analysis's cost.
    k = ps.inertia_scale(w_n, w_s) if slow else 0.0
    if k > 1.0 and slow_method == "reduced":
        # The reduced model follows the excitation and the north-seeking mode alone (no
        # nutation, and the periodic motion starts at rest).
        runs, step_seconds = REDUCED_RUNS, REDUCED_STEP_SECONDS
        sources = [s for s in sources if s.what not in ("nutation", "initial rate")]
        sources.append(RateSource(w_s, "pendulum.offset", "north-seeking mode"))
    elif k > 1.0:
        runs = SLOW_RUNS
        sources = [
            replace(s, rate=s.rate / k, what="nutation of the scaled instrument")
            if s.what == "nutation"
            else s
            for s in sources
        ]
    fastest = max(sources, key=lambda s: s.rate)
    steps = runs * FLOWS * STEPS_PER_PERIOD * max(ps.period * fastest.rate / (2.0 * math.pi), 1.0)
    return FloquetCost(ps.period, fastest, steps, steps * step_seconds)
