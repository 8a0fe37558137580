"""Motion of the base (the ship): latitude, speed, course, legs of a voyage, vibration."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

from gyrocompass.model._checks import InputError, finite, non_negative, physics_warning, positive
from gyrocompass.model.sea import Line, RecordedMotion, SeaState, deck_lines, sea_components

MAX_LATITUDE = math.radians(89.0)
AXES = ("surge", "sway", "heave")
ANGULAR_AXES = ("roll", "pitch", "yaw")


@dataclass(frozen=True)
class Harmonic:
    """A harmonic acceleration of the base, :math:`A\\sin(2\\pi t/T + \\psi)`.

    Parameters
    ----------
    axis
        ``"surge"`` (along the track), ``"sway"`` (across it, to starboard) or ``"heave"``
        (up).
    amplitude
        :math:`A`, m/s².
    period
        :math:`T`, s.
    phase
        :math:`\\psi`, rad.
    source
        ``""`` for a harmonic of its own, ``"sea"`` or ``"record"`` for one of the
        base's sea state or motion log (which the base makes itself).
    """

    axis: Literal["surge", "sway", "heave"]
    amplitude: float
    period: float
    phase: float = 0.0
    source: Literal["", "sea", "record"] = ""

    def __post_init__(self) -> None:
        if self.axis not in AXES:
            raise InputError(f"harmonic.axis must be one of {', '.join(AXES)}; got {self.axis!r}")
        object.__setattr__(self, "amplitude", finite("harmonic.amplitude", self.amplitude))
        object.__setattr__(self, "period", positive("harmonic.period", self.period, "s"))
        object.__setattr__(self, "phase", finite("harmonic.phase", self.phase))

    @property
    def angular_frequency(self) -> float:
        return 2.0 * math.pi / self.period


@dataclass(frozen=True)
class Oscillation:
    """A harmonic angular oscillation of the deck, :math:`\\theta(t) = A\\sin(2\\pi t/T + \\psi)`.

    Parameters
    ----------
    axis
        ``"roll"`` (about the fore-and-aft axis, positive starboard side down),
        ``"pitch"`` (about the athwartships axis, positive bow up) or ``"yaw"`` (about the
        deck normal, positive bow to starboard, like the course).
    amplitude
        :math:`A`, rad.
    period
        :math:`T`, s.
    phase
        :math:`\\psi`, rad.
    source
        As :attr:`Harmonic.source`.

    Notes
    -----
    The deck's attitude is heading, then pitch, then roll (see
    ``docs/ARCHITECTURE.md``, conventions); the outer gimbal axis is the deck normal.
    """

    axis: Literal["roll", "pitch", "yaw"]
    amplitude: float
    period: float
    phase: float = 0.0
    source: Literal["", "sea", "record"] = ""

    def __post_init__(self) -> None:
        if self.axis not in ANGULAR_AXES:
            raise InputError(
                f"oscillation.axis must be one of {', '.join(ANGULAR_AXES)}; got {self.axis!r}"
            )
        amplitude = finite("oscillation.amplitude", self.amplitude)
        if abs(amplitude) >= math.pi / 2:
            raise InputError(
                "oscillation.amplitude must satisfy |amplitude| < 90 deg; "
                f"got {math.degrees(amplitude):.6g} deg"
            )
        object.__setattr__(self, "amplitude", amplitude)
        object.__setattr__(self, "period", positive("oscillation.period", self.period, "s"))
        object.__setattr__(self, "phase", finite("oscillation.phase", self.phase))

    @property
    def angular_frequency(self) -> float:
        return 2.0 * math.pi / self.period


def _lines_as_motion(
    lines: tuple[Line, ...], source: Literal["sea", "record"]
) -> tuple[tuple[Oscillation, ...], tuple[Harmonic, ...]]:
    osc: list[Oscillation] = []
    harm: list[Harmonic] = []
    for line in lines:
        period = 2.0 * math.pi / line.angular_frequency
        if line.dof in ANGULAR_AXES:
            if abs(line.amplitude) >= math.pi / 2:
                raise InputError(
                    f"base.{source}: a {line.dof} component of {math.degrees(line.amplitude):.4g} "
                    "deg is not below 90 deg"
                )
            osc.append(Oscillation(line.dof, line.amplitude, period, line.phase, source))  # type: ignore[arg-type]
        else:
            harm.append(Harmonic(line.dof, line.amplitude, period, line.phase, source))  # type: ignore[arg-type]
    return tuple(osc), tuple(harm)


@lru_cache(maxsize=64)
def sea_motion(sea: SeaState, speed: float) -> tuple[tuple[Oscillation, ...], tuple[Harmonic, ...]]:
    """The deck oscillations and harmonics a sea state makes at ``speed`` (m/s)."""
    comp = sea_components(sea, speed)
    return _lines_as_motion(deck_lines(comp.encounter, comp.response), "sea")


def _given(name: str, value: float | None) -> float:
    if value is None:
        raise InputError(f"{name} is required for this kind of leg; got none")
    return value


@dataclass(frozen=True)
class Leg:
    """One leg of a voyage; build it with :meth:`steady`, :meth:`turn` or :meth:`speed_change`.

    A turn goes the shorter way round to ``course`` at ``|turn_rate|``; a speed change
    goes to ``speed`` at ``|acceleration|``.  Their durations follow from these.
    """

    kind: Literal["steady", "turn", "speed"]
    duration: float | None = None
    course: float | None = None
    turn_rate: float | None = None
    speed: float | None = None
    acceleration: float | None = None

    def __post_init__(self) -> None:
        if self.kind == "steady":
            duration = _given("leg.duration", self.duration)
            object.__setattr__(self, "duration", positive("leg.duration", duration, "s"))
        elif self.kind == "turn":
            course = finite("leg.course", _given("leg.course", self.course))
            rate = abs(finite("leg.turn_rate", _given("leg.turn_rate", self.turn_rate)))
            object.__setattr__(self, "course", course)
            object.__setattr__(self, "turn_rate", positive("leg.turn_rate", rate, "rad/s"))
        elif self.kind == "speed":
            speed = non_negative("leg.speed", _given("leg.speed", self.speed), "m/s")
            acc = abs(finite("leg.acceleration", _given("leg.acceleration", self.acceleration)))
            object.__setattr__(self, "speed", speed)
            object.__setattr__(self, "acceleration", positive("leg.acceleration", acc, "m/s^2"))
        else:
            raise InputError(f"leg.kind must be one of steady, turn, speed; got {self.kind!r}")

    @classmethod
    def steady(cls, duration: float) -> Leg:
        return cls("steady", duration=duration)

    @classmethod
    def turn(cls, course: float, turn_rate: float) -> Leg:
        return cls("turn", course=course, turn_rate=turn_rate)

    @classmethod
    def speed_change(cls, speed: float, acceleration: float) -> Leg:
        return cls("speed", speed=speed, acceleration=acceleration)


@dataclass(frozen=True)
class Segment:
    """A stretch of time with constant speed rate and course rate."""

    start: float
    end: float
    speed_rate: float
    course_rate: float


@dataclass(frozen=True)
class LatitudeExtreme:
    """The latitude furthest from the equator on a voyage that follows its latitude.

    Attributes
    ----------
    latitude
        :math:`\\varphi`, rad (the largest :math:`|\\varphi|`, with its sign).
    time
        When it is reached, s.
    """

    latitude: float
    time: float


@dataclass(frozen=True)
class BaseMotion:
    """The ship: where it is, how it moves, and what accelerates it.

    Parameters
    ----------
    latitude
        :math:`\\varphi` at the start, rad; :math:`|\\varphi| < 89^\\circ`, since the
        equations use :math:`\\tan\\varphi` and divide by :math:`\\cos\\varphi`.
    speed
        :math:`v` at the start, m/s, over the ground.
    course
        :math:`K` at the start, rad, clockwise from north.
    acceleration
        A steady acceleration of the suspension point (east, north, up), m/s², added to
        what the voyage itself produces.
    legs
        The voyage after the start; after the last leg the ship goes on steadily.
    harmonics
        Harmonic surge, sway and heave accelerations (of the roll centre, in the level
        ship axes).
    oscillations
        Harmonic roll, pitch and yaw of the deck.
    lever_arm
        Position of the suspension point relative to the roll centre in the ship's axes
        (starboard, forward, up along the deck normal), m: the deck's rotation moves the
        suspension point, adding tangential and centripetal accelerations.
    sea
        A sea state: its components join the harmonics and oscillations (marked
        ``source = "sea"``, remade from the sea state and the start speed whenever the
        base is made, so that a changed speed or sea changes them too).
    record
        A recorded motion log's lines, joining them likewise (``source = "record"``).
    follow_latitude
        Let the latitude follow the northward motion, :math:`\\dot\\varphi = v\\cos K/R`.
    coriolis
        Include the Coriolis and transport acceleration
        :math:`(\\boldsymbol\\omega_0+\\boldsymbol\\Omega)\\times\\mathbf v` of the moving
        base (the paper leaves it out).
    """

    latitude: float
    speed: float = 0.0
    course: float = 0.0
    acceleration: tuple[float, float, float] = (0.0, 0.0, 0.0)
    legs: tuple[Leg, ...] = ()
    harmonics: tuple[Harmonic, ...] = ()
    follow_latitude: bool = False
    coriolis: bool = True
    oscillations: tuple[Oscillation, ...] = ()
    lever_arm: tuple[float, float, float] = (0.0, 0.0, 0.0)
    sea: SeaState | None = None
    record: RecordedMotion | None = None

    def __post_init__(self) -> None:
        lat = finite("base.latitude", self.latitude)
        if abs(lat) >= MAX_LATITUDE:
            raise InputError(
                "base.latitude must satisfy |latitude| < 89 deg (the equations use tan(latitude) "
                f"and divide by cos(latitude)); got {math.degrees(lat):.6g} deg"
            )
        object.__setattr__(self, "latitude", lat)
        object.__setattr__(self, "speed", non_negative("base.speed", self.speed, "m/s"))
        object.__setattr__(self, "course", finite("base.course", self.course))
        acc = tuple(self.acceleration)
        if len(acc) != 3:
            raise InputError(
                f"base.acceleration must have 3 components (east, north, up); got {len(acc)}"
            )
        object.__setattr__(
            self,
            "acceleration",
            tuple(finite(f"base.acceleration[{i}]", a) for i, a in enumerate(acc)),
        )
        object.__setattr__(self, "legs", tuple(self.legs))
        osc = [o for o in self.oscillations if not o.source]
        harm = [h for h in self.harmonics if not h.source]
        if self.sea is not None:
            sea_osc, sea_harm = sea_motion(self.sea, self.speed)
            osc += sea_osc
            harm += sea_harm
        if self.record is not None:
            rec_osc, rec_harm = _lines_as_motion(self.record.lines, "record")
            osc += rec_osc
            harm += rec_harm
        object.__setattr__(self, "harmonics", tuple(harm))
        object.__setattr__(self, "oscillations", tuple(osc))
        arm = tuple(self.lever_arm)
        if len(arm) != 3:
            raise InputError(
                f"base.lever_arm must have 3 components (starboard, forward, up); got {len(arm)}"
            )
        object.__setattr__(
            self, "lever_arm", tuple(finite(f"base.lever_arm[{i}]", a) for i, a in enumerate(arm))
        )

    def check_speed(self, surface_speed: float) -> None:
        """Warn if a speed reached on the voyage is not below the Earth's surface speed
        :math:`\\omega R\\cos\\varphi` at the start latitude (the north-seeking rate
        :math:`\\omega_{0y}` can then vanish or reverse)."""
        top = max([self.speed, *(leg.speed for leg in self.legs if leg.speed is not None)])
        if top >= surface_speed:
            physics_warning(
                f"base.speed reaches {top:g} m/s, not below the Earth's surface rotation speed "
                f"{surface_speed:g} m/s at this latitude: the gyrocompass may lose its "
                "north-seeking moment"
            )

    def latitude_extreme(self, t_end: float, radius: float) -> LatitudeExtreme:
        """The latitude furthest from the equator over ``[0, t_end]``, with
        :math:`\\dot\\varphi = v\\cos K/R` when :attr:`follow_latitude` (else the
        start latitude), integrated in closed form over each segment: on a steady leg
        or a speed change the course is fixed and :math:`\\varphi` monotonic, on a turn
        :math:`\\varphi = \\varphi_0 + v(\\sin K - \\sin K_0)/(R\\dot K)`, extreme also
        where the course crosses east or west."""
        best = LatitudeExtreme(self.latitude, 0.0)
        if not self.follow_latitude:
            return best
        phi, v, k = self.latitude, self.speed, self.course
        for seg in self.segments(t_end):
            d = seg.end - seg.start
            if seg.course_rate == 0.0:
                times = [d]
                phi_at = [phi + math.cos(k) * (v * d + 0.5 * seg.speed_rate * d * d) / radius]
            else:
                kr = seg.course_rate
                # Where cos(K) = 0 inside the turn: K = pi/2 + n pi.
                lo, hi = sorted((k, k + kr * d))
                crossings = [
                    (math.pi / 2 + n * math.pi - k) / kr
                    for n in range(
                        math.ceil((lo - math.pi / 2) / math.pi),
                        1 + math.floor((hi - math.pi / 2) / math.pi),
                    )
                ]
                times = [t for t in crossings if 0.0 < t < d] + [d]
                phi_at = [
                    phi + v * (math.sin(k + kr * t) - math.sin(k)) / (radius * kr) for t in times
                ]
            for t, value in zip(times, phi_at, strict=True):
                if abs(value) > abs(best.latitude):
                    best = LatitudeExtreme(value, seg.start + t)
            phi = phi_at[-1]
            v += seg.speed_rate * d
            k += seg.course_rate * d
        return best

    def check_track(self, t_end: float, radius: float) -> None:
        """Refuse a voyage whose latitude, followed over ``[0, t_end]``, would reach
        :math:`\\pm 89^\\circ`: the track passes the pole there (a course held towards
        it spirals into it), and the equations divide by :math:`\\cos\\varphi`.

        Raises
        ------
        InputError
            Naming ``base.follow_latitude``, ``base.speed`` and ``simulation.duration``.
        """
        extreme = self.latitude_extreme(t_end, radius)
        if abs(extreme.latitude) >= MAX_LATITUDE:
            raise InputError(
                "base.follow_latitude: the voyage would reach latitude "
                f"{math.degrees(extreme.latitude):.4g} deg at t = {extreme.time:.6g} s "
                f"(base.speed {self.speed:g} m/s); the track must stay within |latitude| < "
                "89 deg (it passes the pole there, and the equations divide by cos(latitude)): "
                "shorten simulation.duration, slow the ship or steer away from the pole"
            )

    def segments(self, t_end: float) -> tuple[Segment, ...]:
        """Split ``[0, t_end]`` into segments of constant speed rate and course rate."""
        out: list[Segment] = []
        t, v, k = 0.0, self.speed, self.course
        for leg in self.legs:
            if t >= t_end:
                break
            if leg.kind == "steady":
                assert leg.duration is not None
                dur, vr, kr = leg.duration, 0.0, 0.0
            elif leg.kind == "turn":
                assert leg.course is not None and leg.turn_rate is not None
                delta = math.remainder(leg.course - k, 2.0 * math.pi)
                dur = abs(delta) / leg.turn_rate
                vr, kr = 0.0, math.copysign(leg.turn_rate, delta)
                k += delta
            else:
                assert leg.speed is not None and leg.acceleration is not None
                dv = leg.speed - v
                dur = abs(dv) / leg.acceleration
                vr, kr = math.copysign(leg.acceleration, dv), 0.0
                v = leg.speed
            if dur <= 0.0:
                continue
            end = min(t + dur, t_end)
            out.append(Segment(t, end, vr, kr))
            t = end
        if t < t_end:
            out.append(Segment(t, t_end, 0.0, 0.0))
        return tuple(out)
