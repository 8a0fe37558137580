"""Options of the instrument beyond the paper's model: damping designs and the parts the
paper neglects (the pendulum's own inertia, gimbal inertias, bearing friction).

Each option is a torque law or a kinetic-energy term with its coefficients, entered into
Lagrange's equations by :func:`gyrocompass.equations.derivation.derive_instrument`.  All
default to zero (off): an instrument without them is exactly the paper's.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from gyrocompass.model._checks import InputError, finite, non_negative, positive


@dataclass(frozen=True)
class Damping:
    """Damping designs of the gyrocompass, as torque laws on the gimbal axes.

    Parameters
    ----------
    tilt
        :math:`c_t`, N·m/rad.  *Damping in tilt* (the offset of a liquid ballistic, the
        classical Sperry kind): a torque about the vertical proportional to the tilt,
        :math:`Q_\\alpha = -c_t\\sin\\beta`.  It makes the spin axis precess in tilt
        against the tilt and damps the north-seeking oscillation when
        :math:`c_t H > 0`; it leaves the *latitude (damping) error*
        :math:`\\alpha^* \\approx -c_t\\tan\\varphi/(m l g)`.
    azimuth
        :math:`c_a`, N·m·s/rad.  *Damping in azimuth* (a liquid damping vessel whose
        fluid lags the tilt by a quarter of the slow period, the classical Anschütz
        kind): a torque about the inner-gimbal (east–west) axis proportional to the
        tilt rate, :math:`Q_\\beta = -c_a\\dot\\beta`.  It makes the axis precess in
        azimuth towards the meridian; no latitude error.  In this rigid model the law has
        the form of viscous friction at the inner gimbal; the real fluid would not follow
        the nutation, which the law here damps as well.
    outer_viscous, inner_viscous
        :math:`c_\\alpha, c_\\beta`, N·m·s/rad: viscous damping at the outer (vertical)
        and inner (horizontal) gimbal axes, :math:`Q_\\alpha = -c_\\alpha\\dot\\alpha`,
        :math:`Q_\\beta = -c_\\beta\\dot\\beta`.
    """

    tilt: float = 0.0
    azimuth: float = 0.0
    outer_viscous: float = 0.0
    inner_viscous: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "tilt", finite("damping.tilt", self.tilt))
        for name in ("azimuth", "outer_viscous", "inner_viscous"):
            value = non_negative(f"damping.{name}", getattr(self, name), "N m s/rad")
            object.__setattr__(self, name, value)

    @property
    def active(self) -> bool:
        """True if any coefficient is non-zero."""
        return any(getattr(self, f.name) != 0.0 for f in fields(self))

    @property
    def inner_rate_coefficient(self) -> float:
        """:math:`c_a + c_\\beta`: both laws are a torque about :math:`x_1` in
        :math:`-\\dot\\beta`, N·m·s/rad."""
        return self.azimuth + self.inner_viscous


# Rate below which the smoothed Coulomb friction torque grows linearly (rad/s): far below
# the north-seeking rates (1e-5 rad/s and up) only where friction matters least.
FRICTION_RATE = 1e-7


@dataclass(frozen=True)
class NeglectedParts:
    """The parts of a real instrument the paper's model leaves out; all off by default.

    Parameters
    ----------
    pendulum_inertia
        Include the pendulum's own moment of inertia :math:`m l^2` (a point mass at
        :math:`C`, rigid with the inner gimbal) about :math:`x_1` and :math:`y_1`.
    inner_gimbal
        Principal moments of the inner gimbal (the rotor case, which turns with the Resal
        axes but does not spin) about :math:`x_1, y_1, z_1`, kg·m².
    outer_gimbal
        Moment of the outer gimbal about the vertical :math:`z_0`, kg·m².
    outer_friction, inner_friction
        Coulomb (dry) friction torque of the outer and inner gimbal bearings, N·m:
        :math:`Q = -f\\tanh(\\dot q/\\dot q_f)` with the smoothing rate
        :math:`\\dot q_f` = ``friction_rate`` (rad/s), a law an integrator can follow.
    friction_rate
        :math:`\\dot q_f`, rad/s.
    """

    pendulum_inertia: bool = False
    inner_gimbal: tuple[float, float, float] = (0.0, 0.0, 0.0)
    outer_gimbal: float = 0.0
    outer_friction: float = 0.0
    inner_friction: float = 0.0
    friction_rate: float = FRICTION_RATE

    def __post_init__(self) -> None:
        if not isinstance(self.pendulum_inertia, bool):
            raise InputError(
                f"parts.pendulum_inertia must be true or false; got {self.pendulum_inertia!r}"
            )
        gimbal = tuple(self.inner_gimbal)
        if len(gimbal) != 3:
            raise InputError(
                f"parts.inner_gimbal must have 3 moments (x1, y1, z1); got {len(gimbal)}"
            )
        object.__setattr__(
            self,
            "inner_gimbal",
            tuple(
                non_negative(f"parts.inner_gimbal[{i}]", j, "kg m^2") for i, j in enumerate(gimbal)
            ),
        )
        for name, unit in (
            ("outer_gimbal", "kg m^2"),
            ("outer_friction", "N m"),
            ("inner_friction", "N m"),
        ):
            object.__setattr__(self, name, non_negative(f"parts.{name}", getattr(self, name), unit))
        object.__setattr__(
            self, "friction_rate", positive("parts.friction_rate", self.friction_rate, "rad/s")
        )

    @property
    def inertial(self) -> bool:
        """True if a kinetic-energy term is added (pendulum or gimbal inertia)."""
        return self.pendulum_inertia or any(self.inner_gimbal) or self.outer_gimbal != 0.0

    @property
    def friction(self) -> bool:
        return self.outer_friction != 0.0 or self.inner_friction != 0.0

    def names(self) -> tuple[str, ...]:
        """The parts switched on, for output (empty when none)."""
        out = []
        if self.pendulum_inertia:
            out.append("pendulum inertia m l^2")
        if any(self.inner_gimbal):
            out.append("inner gimbal inertia")
        if self.outer_gimbal:
            out.append("outer gimbal inertia")
        if self.friction:
            out.append("bearing friction")
        return tuple(out)
