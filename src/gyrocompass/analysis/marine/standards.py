"""The marine performance standards for gyrocompasses as data: each clause's limit, where
it comes from and whether its text was read (IMO A.424(XI), A.821(19), ISO 22090-1)."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Literal

from gyrocompass.model import (
    InputError,
)

KNOT = 1852.0 / 3600.0
HOUR = 3600.0
StandardKey = Literal["a424", "a821", "iso22090"]


@dataclass(frozen=True)
class Limit:
    """One clause's limit and where it comes from.

    Attributes
    ----------
    value
        The limit, deg (or s for a settling time), before the secant factor.
    secant
        True when the limit is ``value`` times :math:`\\sec\\varphi`.
    clause
        The clause's number in the standard.
    confirmed
        True if the clause's text was read in a copy of the standard; False if the value
        is the one commonly cited but its text could not be confirmed.
    note
        Where it was read, or what is assumed.
    """

    value: float
    secant: bool
    clause: str
    confirmed: bool
    note: str

    def at(self, latitude: float) -> float:
        return self.value / math.cos(latitude) if self.secant else self.value

    @property
    def unit(self) -> str:
        """The unit the clause reports in: ``"h"`` for a time limit, else ``"deg"``."""
        return "h" if not self.secant and self.value >= HOUR else "deg"


@dataclass(frozen=True)
class Standard:
    """A performance standard: its test conditions and the limits of its clauses."""

    key: StandardKey
    title: str
    max_latitude: float
    speed: float
    turn_rate: float
    acceleration: float
    conditions_note: str
    settling: Limit
    settle_point: Limit
    settle_rms: Limit
    repeatability: Limit
    speed_change: Limit
    course_change: Limit
    residual: Limit
    rolling: Limit

    def limits(self) -> dict[str, Limit]:
        """Every clause's limit by the clause's key (:attr:`ClauseResult.key`)."""
        return {f.name: v for f in fields(self) if isinstance(v := getattr(self, f.name), Limit)}


_NSI = "read in the Netherlands Shipping Inspectorate's copy of A.821(19)"
_ISO = "read in a published draft of ISO 22090-1"
_A424_DEF = "definitions 2.3-2.5 read in Transport Canada's TP 3668 copy of A.424(XI)"
_UNCONFIRMED = "commonly cited value; the clause's text could not be confirmed"

STANDARDS: dict[str, Standard] = {
    "a821": Standard(
        key="a821",
        title="IMO A.821(19), gyrocompasses for high-speed craft",
        max_latitude=math.radians(70.0),
        speed=70.0 * KNOT,
        turn_rate=math.radians(20.0),
        acceleration=2.0,
        conditions_note=(
            "70 kn, turns at 20 deg/s (4.2.3); the rate of the speed change is not stated "
            "by A.821(19): 2 m/s^2 is taken, ISO 22090-1's maximum"
        ),
        settling=Limit(6 * HOUR, False, "4.1.1", True, _NSI),
        settle_point=Limit(0.75, True, "4.1.2", True, _NSI),
        settle_rms=Limit(0.25, True, "4.1.2", True, _NSI),
        repeatability=Limit(0.25, True, "4.1.3", True, _NSI),
        speed_change=Limit(2.0, False, "4.2.3", True, _NSI),
        course_change=Limit(3.0, False, "4.2.3", True, _NSI),
        residual=Limit(0.25, True, "4.2.3", True, _NSI),
        rolling=Limit(6 * HOUR, False, "4.2.1", True, _NSI),
    ),
    "a424": Standard(
        key="a424",
        title="IMO A.424(XI), gyrocompasses",
        max_latitude=math.radians(60.0),
        speed=20.0 * KNOT,
        turn_rate=math.radians(3.0),
        acceleration=2.0,
        conditions_note=(
            "20 kn; A.424(XI) states no rate of turn or of speed change: 3 deg/s and "
            "2 m/s^2 are taken (assumptions, not from the standard)"
        ),
        settling=Limit(
            6 * HOUR,
            False,
            "3.1",
            False,
            "6 h at latitudes up to 60 deg, read in secondary summaries only; " + _A424_DEF,
        ),
        settle_point=Limit(
            0.75,
            True,
            "3.2",
            False,
            "0.75 deg sec(lat) read in a survey citing A.424(XI) (class A), not in its text",
        ),
        settle_rms=Limit(0.25, True, "3.2", False, _UNCONFIRMED),
        repeatability=Limit(0.25, True, "3.3", False, _UNCONFIRMED),
        speed_change=Limit(2.0, False, "3.5", False, _UNCONFIRMED),
        course_change=Limit(3.0, False, "3.5", False, _UNCONFIRMED),
        residual=Limit(0.25, True, "3.5", False, _UNCONFIRMED),
        rolling=Limit(6 * HOUR, False, "3.4", False, _UNCONFIRMED),
    ),
    "iso22090": Standard(
        key="iso22090",
        title="ISO 22090-1, transmitting heading devices: gyrocompasses",
        max_latitude=math.radians(70.0),
        speed=20.0 * KNOT,
        turn_rate=math.radians(20.0),
        acceleration=2.0,
        conditions_note="20 kn, turns at 20 deg/s, horizontal acceleration 2 m/s^2 (5.3.3)",
        settling=Limit(
            6 * HOUR, False, "5.2.1", False, "5.2 (static) not confirmed; A.424(XI)'s 6 h taken"
        ),
        settle_point=Limit(
            0.75, True, "5.2.2", False, "5.2 not confirmed; A.424(XI)'s 0.75 deg sec(lat) taken"
        ),
        settle_rms=Limit(0.25, True, "5.2.2", False, "5.2 not confirmed; A.424(XI)'s value"),
        repeatability=Limit(0.25, True, "5.2.3", False, "5.2 not confirmed; A.424(XI)'s value"),
        speed_change=Limit(3.0, False, "5.3.3", True, _ISO),
        course_change=Limit(4.5, False, "5.3.3", True, _ISO),
        residual=Limit(0.35, True, "5.3.3", True, _ISO),
        rolling=Limit(6 * HOUR, False, "5.3.1", True, _ISO),
    ),
}


def standard(key: str) -> Standard:
    """The standard named ``key`` (a424, a821, iso22090)."""
    if key not in STANDARDS:
        raise InputError(f"--standard must be one of {', '.join(sorted(STANDARDS))}; got {key!r}")
    return STANDARDS[key]
