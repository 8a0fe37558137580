"""What the gyrocompass tells the bridge: the ship's heading as the compass reads it,
and the rate of turn.

A gyrocompass's card is carried by its sensitive element: its north mark lies along
the spin axis, at the azimuth :math:`\\alpha` of the axis from the meridian (positive
west).  The ship's true heading :math:`\\psi` (clockwise from true north: the course
:math:`K` of the voyage plus the deck's yaw oscillation) is then read against that mark
as

.. math:: \\psi_c = \\psi + \\alpha ,

so the compass error (true minus compass, positive when the compass reads low) is
:math:`-\\alpha`.  The rate of turn is that of the true heading: the voyage's turn rate
plus the yaw oscillation's rate (a gyrocompass's rate-of-turn output comes from its
follow-up system, which follows the ship, not the slowly drifting element).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from gyrocompass.model import BaseMotion, Scenario

#: Columns of a simulation's samples (see :data:`gyrocompass.solvers.simulate.Sink`).
ALPHA, COURSE = 0, 6


@dataclass(frozen=True, eq=False)
class CompassReadings:
    """The heading output of a gyrocompass at a set of times.

    Attributes
    ----------
    t
        Times, s.
    true_heading
        :math:`\\psi`, the ship's true heading, rad in :math:`[0, 2\\pi)`.
    heading
        :math:`\\psi_c = \\psi + \\alpha`, the heading the compass reads, rad in
        :math:`[0, 2\\pi)`.
    compass_error
        True minus compass heading, :math:`-\\alpha`, rad.
    rate_of_turn
        :math:`\\dot\\psi`, rad/s, positive when the bow turns to starboard.
    manoeuvring
        True while a turn or a speed change of the voyage is under way: the element is
        then being deflected (ballistic and Coriolis deflection), and the heading is
        the compass's estimate, not a settled reading.
    """

    t: NDArray[np.float64]
    true_heading: NDArray[np.float64]
    heading: NDArray[np.float64]
    compass_error: NDArray[np.float64]
    rate_of_turn: NDArray[np.float64]
    manoeuvring: NDArray[np.bool_]


def deck_yaw(base: BaseMotion, t: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
    """The deck's yaw about its course and its rate at ``t``: the sum of the base's
    ``yaw`` oscillations :math:`A\\sin(2\\pi t/T+\\psi)`, rad and rad/s."""
    yaw = np.zeros_like(t)
    rate = np.zeros_like(t)
    for osc in base.oscillations:
        if osc.axis == "yaw":
            w = osc.angular_frequency
            yaw += osc.amplitude * np.sin(w * t + osc.phase)
            rate += osc.amplitude * w * np.cos(w * t + osc.phase)
    return yaw, rate


def compass_readings(
    scenario: Scenario, t: NDArray[np.float64], states: NDArray[np.float64]
) -> CompassReadings:
    """The compass's heading output at the samples of a run of ``scenario``.

    Parameters
    ----------
    scenario
        The scenario the samples belong to (its voyage gives the turn rate, its deck
        oscillations the yaw).
    t, states
        Sample times, s, and the samples, ``(n, 7)`` or wider, in the column order of
        :data:`gyrocompass.solvers.simulate.Sink` (α first, the course seventh).

    Returns
    -------
    CompassReadings
        :math:`\\psi_c = \\psi + \\alpha` and :math:`\\dot\\psi` at each time.
    """
    t = np.asarray(t, dtype=float)
    states = np.asarray(states, dtype=float)
    if states.ndim != 2 or states.shape[0] != t.shape[0] or states.shape[1] <= COURSE:
        raise ValueError(
            f"states must be (n, 7) or wider for n = {t.shape[0]} times; got {states.shape}"
        )
    base = scenario.base
    yaw, yaw_rate = deck_yaw(base, t)
    true_heading = np.mod(states[:, COURSE] + yaw, 2.0 * math.pi)
    alpha = states[:, ALPHA]
    end = float(t[-1]) if t.size else 0.0
    segments = base.segments(max(end, 0.0) + 1.0)
    starts = np.array([s.start for s in segments])
    which = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(segments) - 1)
    course_rate = np.array([s.course_rate for s in segments])[which]
    speed_rate = np.array([s.speed_rate for s in segments])[which]
    return CompassReadings(
        t=t,
        true_heading=true_heading,
        heading=np.mod(true_heading + alpha, 2.0 * math.pi),
        compass_error=-alpha,
        rate_of_turn=course_rate + yaw_rate,
        manoeuvring=(course_rate != 0.0) | (speed_rate != 0.0),
    )
