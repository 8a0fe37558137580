"""Ballistic compensation set with the latitude: the corrector that lets one instrument
meet the manoeuvre clauses from the equator to 70 deg.

A fixed design is Schuler-tuned at one latitude only: its undamped period is
:math:`2\\pi\\sqrt{H/(m l g\\,\\Omega\\cos\\varphi)}`, so a speed change of
:math:`\\Delta v_N` deflects it by :math:`(m l/H)\\Delta v_N` while its speed error
changes by :math:`\\Delta v_N/(R\\Omega\\cos\\varphi)`.  The heading error right after
the manoeuvre is their difference,

.. math::

    \\frac{\\Delta v_N}{R\\Omega}\\,\\left|\\sec\\varphi - \\sec\\varphi_t\\right|,

for a design tuned at :math:`\\varphi_t`; damping cannot remove it, since it is there as
soon as the manoeuvre ends.  Real compasses set their ballistic (or, in an electrically
controlled compass, the gain of the control torques) with the latitude the navigator
sets on the speed and latitude corrector.  :func:`latitude_compensated` models the
simplest such corrector: one gain :math:`k(\\varphi)` on the whole control loop, the
pendulosity and both damping torques, chosen so that the undamped period is Schuler's at
the latitude (:func:`~gyrocompass.analysis.marine.schuler.schuler_design`, exact).
Damping in azimuth then keeps its damping ratio at every latitude
(:math:`\\zeta = c_a\\Omega\\cos\\varphi/(2H\\omega_S)`, with :math:`c_a \\propto m l
\\propto \\sec\\varphi`).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Literal

from gyrocompass.analysis.marine.schuler import schuler_design
from gyrocompass.model import InputError, Scenario

Compensation = Literal["none", "latitude"]
COMPENSATIONS: tuple[Compensation, ...] = ("none", "latitude")


def check_compensation(compensation: str) -> Compensation:
    """``compensation`` if it is one of :data:`COMPENSATIONS`, else one line naming it."""
    if compensation not in COMPENSATIONS:
        raise InputError(
            f"--compensation must be one of {', '.join(COMPENSATIONS)}; got {compensation!r}"
        )
    return compensation


def latitude_compensated(scenario: Scenario, latitude: float) -> Scenario:
    """``scenario`` with its control loop's gain set for ``latitude`` (rad): pendulosity
    Schuler-tuned there (the spin kept), damping in tilt and in azimuth scaled by the
    same factor.

    Raises
    ------
    InputError
        A non-pendulous instrument, or where no Schuler tuning exists (no gravity or
        Earth rate; see :func:`~gyrocompass.analysis.marine.schuler.schuler_design`).
    """
    inst = scenario.instrument
    if inst.pendulosity <= 0.0:
        raise InputError(
            "ballistic compensation scales a pendulous instrument's control gain "
            f"(pendulum.offset > 0); got offset {inst.offset:g} m"
        )
    tuned = schuler_design(inst, scenario.earth, latitude, keep="spin").instrument
    gain = tuned.pendulosity / inst.pendulosity
    damping = replace(
        inst.damping, tilt=inst.damping.tilt * gain, azimuth=inst.damping.azimuth * gain
    )
    return replace(scenario, instrument=replace(tuned, damping=damping))


__all__ = ["COMPENSATIONS", "Compensation", "check_compensation", "latitude_compensated"]
