"""The envelope a standard's clauses are judged over, and the table of its cases, as
data (:mod:`~gyrocompass.analysis.marine.envelope` runs them)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from gyrocompass.analysis.marine.standards import Standard
from gyrocompass.model import InputError

TurnDirection = Literal["starboard", "port"]


def _deg(x: float) -> float:
    """Degrees of an envelope's angle, rounded to 1e-9 deg (a grid's 30 deg made from
    radians reads 29.999999999999996)."""
    return round(math.degrees(x), 9)


# The envelope's latitude step, deg: the top latitude is always included.
LATITUDE_STEP = 10.0
# Switch-on azimuths all round, deg: both sides at growing errors, up to 5 deg short of
# south (due south, with no tilt, is the unstable equilibrium of the south-pointing
# position: at the equator a compass switched on there stays there).
SWITCH_ON_AZIMUTHS = tuple(
    s * a for a in (5.0, 20.0, 45.0, 90.0, 135.0, 175.0) for s in (1.0, -1.0)
)
# The starting courses of the turns and speed changes, deg.
COURSES = (0.0, 90.0, 180.0, 270.0)


@dataclass(frozen=True)
class Envelope:
    """The conditions a clause is judged over.

    Attributes
    ----------
    latitudes
        rad, :math:`|\\varphi|` on the scenario's side of the equator.
    switch_on_azimuths
        The spin axis's azimuth at switch-on, rad (the heading error at switch-on adds
        the settle point's latitude error to it).
    turn_courses, turn_directions
        The 180 deg turns: every starting course (rad) to each side.
    speed_courses, stops
        The speed changes: on every course (rad), a stop from the standard's speed and/or
        a speed-up from rest to it (``True`` a stop, ``False`` a speed-up).
    """

    latitudes: tuple[float, ...]
    switch_on_azimuths: tuple[float, ...] = tuple(math.radians(a) for a in SWITCH_ON_AZIMUTHS)
    turn_courses: tuple[float, ...] = tuple(math.radians(k) for k in COURSES)
    turn_directions: tuple[TurnDirection, ...] = ("starboard", "port")
    speed_courses: tuple[float, ...] = tuple(math.radians(k) for k in COURSES)
    stops: tuple[bool, ...] = (True, False)

    def __post_init__(self) -> None:
        for name in ("latitudes", "switch_on_azimuths", "turn_courses", "speed_courses"):
            if not getattr(self, name):
                raise InputError(f"the envelope's {name} must not be empty")
        if not self.turn_directions or not self.stops:
            raise InputError("the envelope needs at least one turn direction and speed change")

    @classmethod
    def whole(cls, std: Standard) -> Envelope:
        """The standard's whole envelope: latitudes 0 to its top latitude in
        :data:`LATITUDE_STEP` steps (the top included), :data:`SWITCH_ON_AZIMUTHS`,
        turns from each of :data:`COURSES` to both sides, stops and speed-ups on each."""
        top = math.degrees(std.max_latitude)
        lats = [*np.arange(0.0, top - 1e-9, LATITUDE_STEP).tolist(), top]
        return cls(latitudes=tuple(math.radians(x) for x in lats))

    def to_dict(self) -> dict[str, Any]:
        return {
            "latitudes_deg": [_deg(x) for x in self.latitudes],
            "switch_on_azimuths_deg": [_deg(a) for a in self.switch_on_azimuths],
            "turn_courses_deg": [_deg(k) for k in self.turn_courses],
            "turn_directions": list(self.turn_directions),
            "speed_courses_deg": [_deg(k) for k in self.speed_courses],
            "speed_changes": ["stop" if s else "speed-up" for s in self.stops],
        }


@dataclass(frozen=True)
class EnvelopeCase:
    """One case of a clause's envelope: where it was run and what it measured.

    Attributes
    ----------
    latitude
        rad.
    case
        What else sets the case (``"switch-on azimuth +45 deg"``, ``"turn to port from
        090"``).
    measured, limit, margin, unit, verdict
        As :class:`~gyrocompass.analysis.marine.clauses.ClauseResult`'s.
    """

    latitude: float
    case: str
    measured: float
    limit: float
    margin: float
    unit: str
    verdict: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "latitude_deg": _deg(self.latitude),
            "case": self.case,
            "measured": self.measured if math.isfinite(self.measured) else None,
            "limit": self.limit,
            "margin": self.margin if math.isfinite(self.margin) else None,
            "unit": self.unit,
            "verdict": self.verdict,
        }


@dataclass(frozen=True)
class ClauseEnvelope:
    """A clause over the envelope: every case and the worst one.

    Attributes
    ----------
    key
        The clause's key.
    cases
        Every case, in the order run.
    worst
        The index in ``cases`` of the worst case (a failure first, then the smallest
        margin).
    """

    key: str
    cases: tuple[EnvelopeCase, ...]
    worst: int

    @property
    def worst_case(self) -> EnvelopeCase:
        return self.cases[self.worst]

    def to_dict(self) -> dict[str, Any]:
        return {
            "key": self.key,
            "worst": self.worst_case.to_dict(),
            "cases": [c.to_dict() for c in self.cases],
        }
