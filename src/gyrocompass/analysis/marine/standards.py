"""The marine performance standards for gyrocompasses as data: each clause's limit, where
it comes from and whether its text was read (IMO A.424(XI), A.821(19), ISO 22090-1)."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import Any, Literal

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
class Condition:
    """One test condition or requirement of a standard, with where it comes from.

    Attributes
    ----------
    name, value
        What it is and its value as the standard states it (or as it is taken).
    clause
        The clause's number in the standard ("" when the standard states none).
    confirmed
        True if read in a copy of the standard's text.
    note
        Where it was read, what is assumed, or why it is not evaluated.
    """

    name: str
    value: str
    clause: str
    confirmed: bool
    note: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "value": self.value,
            "clause": self.clause,
            "confirmed": self.confirmed,
            "note": self.note,
        }


@dataclass(frozen=True)
class DeckMotion:
    """The deck motion of a standard's rolling clause.

    Attributes
    ----------
    roll, pitch, yaw
        Amplitudes, rad.
    roll_period, pitch_period, yaw_period
        Periods, s; when ``period_range`` is set, one common period taken from it
        (the values here are unused).
    period_range
        ``(lo, hi)`` s when the standard allows any common period in a range (roll and
        pitch in phase, the range scanned); None when it fixes each period.
    acceleration
        Largest horizontal acceleration at the compass, m/s^2, which sets its height above
        the roll centre; None: the compass at ``height``.
    height
        The compass above the roll centre, m, when ``acceleration`` is None.
    heading
        The ship's heading during the test, rad.
    band
        The limit the ten readings after settling are held to.
    condition
        Where the motion comes from.
    """

    roll: float
    pitch: float
    yaw: float
    roll_period: float
    pitch_period: float
    yaw_period: float
    period_range: tuple[float, float] | None
    acceleration: float | None
    height: float
    heading: float
    band: Limit
    condition: Condition

    def describe(self) -> str:
        """The motion in words, e.g. ``"roll 20 deg at 6 s, pitch 10 deg at 10 s"``."""
        if self.period_range is not None:
            lo, hi = self.period_range
            return (
                f"roll and pitch in phase, {math.degrees(self.roll):g} deg each, any period "
                f"{lo:g}-{hi:g} s"
            )
        parts = [
            f"{name} {math.degrees(amp):g} deg at {period:g} s"
            for name, amp, period in (
                ("roll", self.roll, self.roll_period),
                ("pitch", self.pitch, self.pitch_period),
                ("yaw", self.yaw, self.yaw_period),
            )
            if amp
        ]
        return ", ".join(parts)


@dataclass(frozen=True)
class Standard:
    """A performance standard: its test conditions and the limits of its clauses.

    ``conditions`` lists each test condition with its source; ``unevaluated`` the
    requirements of the standard that no clause of the suite judges, and why.
    """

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
    deck_motion: DeckMotion
    conditions: tuple[Condition, ...] = ()
    unevaluated: tuple[Condition, ...] = ()

    def limits(self) -> dict[str, Limit]:
        """Every clause's limit by the clause's key (:attr:`ClauseResult.key`)."""
        return {f.name: v for f in fields(self) if isinstance(v := getattr(self, f.name), Limit)}


_NSI = "read in the Netherlands Shipping Inspectorate's copy of A.821(19)"
_ISO = "read in a published draft of ISO 22090-1 (the Nippon Foundation library's copy)"
_A424_DEF = "definitions 2.3-2.5 read in Transport Canada's TP 3668 copy of A.424(XI)"
_UNCONFIRMED = "commonly cited value; the clause's text could not be confirmed"

# ISO 22090-1, 3.10: "settled", as every standard's settling clause applies it.
_SETTLED = Condition(
    "settled",
    "three readings at 30-min intervals within a band of 0.7 deg, level and stationary",
    "ISO 22090-1 3.10",
    True,
    _ISO + "; the suite also holds the whole record between the three readings to the band "
    "(the project's reading: three samples of the 84-min swing 30 min apart can fall "
    "within 0.7 deg while it swings by degrees)",
)
_READINGS = Condition(
    "settle point heading",
    "mean of 10 readings at 20-min intervals after settling",
    "ISO 22090-1 3.11; A.424(XI) 2.4",
    True,
    _ISO + "; " + _A424_DEF,
)
_HELD = (
    "settled, and the ten 20-min readings after it within the band: the project's reading "
    "of 'settle' under rolling, not the standard's text"
)
# A.821(19) 4.2.1 (and the A.424(XI) reading): roll and pitch of any period 6-15 s,
# 5 deg amplitude, 0.22 m/s^2 largest horizontal acceleration.  In phase, the deck
# swings about the diagonal by sqrt(2) 5 deg = 7.07 deg.
_A821_MOTION = DeckMotion(
    roll=math.radians(5.0),
    pitch=math.radians(5.0),
    yaw=0.0,
    roll_period=6.0,
    pitch_period=6.0,
    yaw_period=6.0,
    period_range=(6.0, 15.0),
    acceleration=0.22,
    height=0.0,
    heading=math.radians(45.0),
    band=Limit(0.75, True, "4.1.2", True, _NSI + "; the settle point limit: " + _HELD),
    condition=Condition(
        "rolling and pitching",
        "simple harmonic roll and pitch, any period 6-15 s, amplitude 5 deg, largest "
        "horizontal acceleration 0.22 m/s^2",
        "4.2.1",
        True,
        _NSI + "; taken in phase (the combined tilt about the diagonal sqrt(2) 5 deg = "
        "7.07 deg, above the 5 deg amplitude) on heading 45 deg, where roll and pitch "
        "rectify most: the project's choices, not the text's",
    ),
)
# ISO 22090-1 5.3.1 (the requirement: as A.821(19) 4.2.1) tested on a Scorsby table by
# 6.5: roll 5 deg at 15 s and pitch 5 deg at 6 s at once, each within its tolerance
# (5 +- 1 deg, 15 +- 1 s and 6 +- 1 s); the nominal values are taken.
_ISO_MOTION = DeckMotion(
    roll=math.radians(5.0),
    pitch=math.radians(5.0),
    yaw=0.0,
    roll_period=15.0,
    pitch_period=6.0,
    yaw_period=15.0,
    period_range=None,
    acceleration=0.22,
    height=0.0,
    heading=math.radians(45.0),
    band=Limit(
        1.5,
        True,
        "5.3.2",
        True,
        _ISO + " (dynamic error amplitude below 1.5 deg sec(lat)); " + _HELD,
    ),
    condition=Condition(
        "rolling and pitching (Scorsby table)",
        "roll 5 deg at 15 s and pitch 5 deg at 6 s (6.5), largest horizontal acceleration "
        "0.22 m/s^2 (5.3.1)",
        "5.3.1, 6.5",
        True,
        _ISO + "; the table's heading is not stated: 45 deg taken, where roll and pitch "
        "rectify; the 0.22 m/s^2 sets the compass's height above the table's axes",
    ),
)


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
        deck_motion=_A821_MOTION,
        conditions=(
            Condition("latitudes", "0 to 70 deg", "4.1.1", True, _NSI),
            Condition("speed", "70 kn", "4.2.3", True, _NSI),
            Condition("rate of turn", "20 deg/s", "4.2.3", True, _NSI),
            Condition(
                "rate of speed change",
                "2 m/s^2",
                "",
                False,
                "not stated by A.821(19): ISO 22090-1's largest horizontal acceleration taken",
            ),
            _SETTLED,
            _READINGS,
            _A821_MOTION.condition,
        ),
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
        deck_motion=replace(
            _A821_MOTION,
            band=Limit(0.75, True, "3.2", False, _UNCONFIRMED + "; " + _HELD),
            condition=replace(
                _A821_MOTION.condition,
                clause="3.4",
                confirmed=False,
                note=_UNCONFIRMED + "; A.821(19)'s motion taken",
            ),
        ),
        conditions=(
            Condition("latitudes", "0 to 60 deg", "3.1", False, "read in secondary summaries only"),
            Condition("speed", "20 kn", "", False, _UNCONFIRMED),
            Condition("rate of turn", "3 deg/s", "", False, "not stated: an assumption"),
            Condition("rate of speed change", "2 m/s^2", "", False, "not stated: an assumption"),
            _SETTLED,
            _READINGS,
        ),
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
        repeatability=Limit(
            0.35,
            True,
            "6.4",
            True,
            _ISO + " (6.4: any two of three settle point headings within 0.35 deg "
            "sec(lat)); the suite compares two run-ups",
        ),
        speed_change=Limit(3.0, False, "5.3.3", True, _ISO),
        course_change=Limit(4.5, False, "5.3.3", True, _ISO),
        residual=Limit(0.35, True, "5.3.3", True, _ISO),
        rolling=Limit(6 * HOUR, False, "5.3.1", True, _ISO),
        deck_motion=_ISO_MOTION,
        conditions=(
            Condition(
                "latitudes", "up to 70 deg N or S (operational clauses)", "5.3.3", True, _ISO
            ),
            Condition("speed", "20 kn", "5.3.3", True, _ISO),
            Condition("rate of turn", "20 deg/s", "5.3.3", True, _ISO),
            Condition("largest horizontal acceleration", "2 m/s^2", "5.3.3", True, _ISO),
            _SETTLED,
            _READINGS,
            _ISO_MOTION.condition,
            Condition(
                "static error (settle point error)",
                "class A 0.75 deg sec(lat)",
                "5.2",
                False,
                "5.2 could not be read: A.424(XI)'s class A value taken",
            ),
        ),
        unevaluated=(
            Condition(
                "static error, class B",
                "1.0 deg sec(lat)",
                "",
                False,
                "a survey's value (class B, small ships), not ISO 22090-1's text; the suite "
                "judges class A (0.75 deg sec(lat))",
            ),
            Condition(
                "dynamic error frequency",
                "below 0.033 Hz (period of 30 s or more) when its amplitude exceeds 0.5 deg",
                "5.3.2",
                True,
                _ISO + "; not judged: the clause reads the heading each minute",
            ),
            Condition(
                "Scorsby test",
                "settled, heading north; roll 20 deg at 6 s, pitch 10 deg at 10 s, yaw 5 deg "
                "at 15 s for 25 min; stopped, levelled and the heading recorded",
                "6.6",
                True,
                _ISO + "; its acceptance limit could not be read, so it is not evaluated",
            ),
            Condition(
                "follow-up error",
                "below 0.5 deg up to 10 deg/s, below 1.5 deg at 10-20 deg/s",
                "5.3.4",
                True,
                _ISO + "; not evaluated: the model has no follow-up (transmission) system",
            ),
        ),
    ),
}


def standard(key: str) -> Standard:
    """The standard named ``key`` (a424, a821, iso22090)."""
    if key not in STANDARDS:
        raise InputError(f"--standard must be one of {', '.join(sorted(STANDARDS))}; got {key!r}")
    return STANDARDS[key]
