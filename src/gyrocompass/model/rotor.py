"""The instrument: a spun-up axisymmetric rotor with a pendulous offset."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from gyrocompass.model._checks import InputError, finite, non_negative, positive
from gyrocompass.model.damping import Damping, NeglectedParts


@dataclass(frozen=True)
class Rotor:
    """An axisymmetric rotor spinning about its symmetry axis (the Resal axis :math:`y_1`).

    Parameters
    ----------
    axial_inertia
        :math:`J_0`, moment of inertia about the spin axis, kg·m².
    equatorial_inertia
        :math:`J_e`, moment of inertia about a diameter through the centre, kg·m².
    spin_rate
        :math:`\\omega_y`, spin rate relative to the inner gimbal, rad/s (sign gives the
        sense of :math:`H` along :math:`y_1`).
    mass
        Rotor mass, kg, when known (it is the default pendulum mass).
    radius
        Outer radius, m, when known (rim speed and rim acceleration need it).

    Notes
    -----
    The kinetic moment is :math:`H = J_0\\omega_y` (the spun-up rotor, paper §2).  An
    axisymmetric body obeys the triangle inequality :math:`J_0 \\le 2J_e`.
    """

    axial_inertia: float
    equatorial_inertia: float
    spin_rate: float
    mass: float | None = None
    radius: float | None = None

    def __post_init__(self) -> None:
        j0 = positive("rotor.axial_inertia", self.axial_inertia, "kg m^2")
        je = positive("rotor.equatorial_inertia", self.equatorial_inertia, "kg m^2")
        if j0 > 2.0 * je * (1.0 + 1e-12):
            raise InputError(
                "rotor inertias must satisfy axial_inertia <= 2*equatorial_inertia "
                f"(triangle inequality of a rigid body); got J0 = {j0:g} kg m^2, "
                f"Je = {je:g} kg m^2"
            )
        spin = finite("rotor.spin_rate", self.spin_rate)
        if spin == 0.0:
            raise InputError("rotor.spin_rate must be non-zero (a gyrocompass rotor spins); got 0")
        object.__setattr__(self, "axial_inertia", j0)
        object.__setattr__(self, "equatorial_inertia", je)
        object.__setattr__(self, "spin_rate", spin)
        if self.mass is not None:
            object.__setattr__(self, "mass", positive("rotor.mass", self.mass, "kg"))
        if self.radius is not None:
            object.__setattr__(self, "radius", positive("rotor.radius", self.radius, "m"))

    @classmethod
    def cylinder(
        cls,
        radius: float,
        height: float,
        spin_rate: float,
        *,
        mass: float | None = None,
        density: float | None = None,
    ) -> Rotor:
        """A homogeneous solid cylinder of the given ``mass`` or ``density``.

        Notes
        -----
        :math:`J_0 = \\tfrac12 m r^2`, :math:`J_e = \\tfrac14 m (r^2 + h^2/3)` (paper's example).
        """
        r = positive("rotor.radius", radius, "m")
        h = positive("rotor.height", height, "m")
        if (mass is None) == (density is None):
            raise InputError(
                "rotor needs exactly one of mass or density for a cylinder; "
                f"got mass={mass!r}, density={density!r}"
            )
        if mass is None:
            rho = positive("rotor.density", density, "kg/m^3")  # type: ignore[arg-type]
            mass = rho * math.pi * r * r * h
        m = positive("rotor.mass", mass, "kg")
        return cls(
            axial_inertia=0.5 * m * r * r,
            equatorial_inertia=0.25 * m * (r * r + h * h / 3.0),
            spin_rate=spin_rate,
            mass=m,
            radius=r,
        )

    @property
    def angular_momentum(self) -> float:
        """:math:`H = J_0\\omega_y`, N·m·s."""
        return self.axial_inertia * self.spin_rate

    @property
    def rim_speed(self) -> float | None:
        """Speed of the rim, :math:`\\omega_y r`, m/s (None if the radius is unknown)."""
        return None if self.radius is None else abs(self.spin_rate) * self.radius

    @property
    def rim_acceleration(self) -> float | None:
        """Centripetal acceleration of the rim, :math:`\\omega_y^2 r`, m/s²."""
        return None if self.radius is None else self.spin_rate**2 * self.radius


@dataclass(frozen=True)
class Gyrocompass:
    """Rotor plus pendulum: the centre of mass lies ``offset`` below the suspension point.

    Parameters
    ----------
    rotor
        The spinning rotor.
    offset
        :math:`l = |AC|`, distance of the centre of mass below the suspension point A along
        :math:`-z_1`, m.  Zero gives a free (astatic) gyroscope.
    pendulum_mass
        :math:`m`, kg; defaults to the rotor's mass.
    damping
        The damping designs (:class:`~gyrocompass.model.Damping`); none by default.
    parts
        The neglected parts switched on (:class:`~gyrocompass.model.NeglectedParts`);
        none by default.

    Notes
    -----
    As in the paper, the pendulum contributes only through the forces it feels (eq. 5):
    its own moment of inertia :math:`m l^2` is left out of :math:`T` unless
    ``parts.pendulum_inertia`` is set.  For the paper's example that is
    :math:`4.6\\cdot10^{-9}` kg·m², :math:`4\\cdot10^{-5}` of :math:`J_e`.
    """

    rotor: Rotor
    offset: float
    pendulum_mass: float | None = None
    damping: Damping = field(default_factory=Damping)
    parts: NeglectedParts = field(default_factory=NeglectedParts)

    def __post_init__(self) -> None:
        # A negative offset (centre of mass above the suspension point: a top-heavy rotor)
        # is a valid instrument; the analyses say that its steady position is unstable.
        off = finite("pendulum.offset", self.offset)
        object.__setattr__(self, "offset", off)
        mass = self.pendulum_mass if self.pendulum_mass is not None else self.rotor.mass
        if mass is None:
            raise InputError(
                "pendulum.mass is required when the rotor is given by its inertias "
                "(no rotor mass to default to); got none"
            )
        # A zero pendulum mass, like a zero offset, leaves no pendulosity: a free gyro.
        object.__setattr__(self, "pendulum_mass", non_negative("pendulum.mass", mass, "kg"))
        if not isinstance(self.damping, Damping) or not isinstance(self.parts, NeglectedParts):
            raise InputError(
                "instrument damping and parts must be gyrocompass.Damping and "
                f"gyrocompass.NeglectedParts; got {type(self.damping).__name__}, "
                f"{type(self.parts).__name__}"
            )

    @property
    def mass(self) -> float:
        """Pendulum mass :math:`m`, kg."""
        assert self.pendulum_mass is not None  # set in __post_init__
        return self.pendulum_mass

    @property
    def pendulosity(self) -> float:
        """:math:`m l`, kg·m."""
        return self.mass * self.offset

    @property
    def equatorial_inertia(self) -> float:
        return self.rotor.equatorial_inertia

    @property
    def angular_momentum(self) -> float:
        return self.rotor.angular_momentum
