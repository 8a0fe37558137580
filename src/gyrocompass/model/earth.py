"""The rotating Earth: rate, radius (spherical model) and gravity."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from gyrocompass.model._checks import InputError, finite, positive


@dataclass(frozen=True)
class Earth:
    """A spherical rotating Earth.

    Parameters
    ----------
    rate
        :math:`\\omega`, sidereal rotation rate, rad/s.  Zero is a laboratory base (a
        vibration or Scorsby table) and a negative rate an Earth turning the other way:
        both are simulated and analysed for stability; only what needs north (the speed
        error, the north-seeking modes) is undefined without a positive rate.
    radius
        :math:`R`, radius used for the transport rate :math:`v/R` of eq. (1), m.
    gravity
        :math:`g`, magnitude of apparent gravity (it includes the centrifugal part), m/s².
    """

    rate: float
    radius: float
    gravity: float

    PRESETS: ClassVar[tuple[str, ...]] = ("paper", "wgs84")

    def __post_init__(self) -> None:
        object.__setattr__(self, "rate", finite("earth.rate", self.rate))
        object.__setattr__(self, "radius", positive("earth.radius", self.radius, "m"))
        object.__setattr__(self, "gravity", positive("earth.gravity", self.gravity, "m/s^2"))

    @classmethod
    def preset(cls, name: str) -> Earth:
        """``"paper"``: the values the paper prints (ω = 7.3e-5 rad/s, R = 6300 km,
        g = 9.81 m/s²).  ``"wgs84"``: ω = 7.292115e-5 rad/s (WGS-84/IERS), R = 6371008.8 m
        (WGS-84 mean radius R1), g = 9.80665 m/s² (standard gravity)."""
        if name == "paper":
            return cls(rate=7.3e-5, radius=6.3e6, gravity=9.81)
        if name == "wgs84":
            return cls(rate=7.292115e-5, radius=6371008.7714, gravity=9.80665)
        raise InputError(f"earth.preset must be one of {', '.join(cls.PRESETS)}; got {name!r}")
