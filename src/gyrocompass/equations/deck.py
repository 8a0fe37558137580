"""The base's motion in the first-order systems: the harmonics and deck oscillations.

How the harmonics (surge, sway, heave) and the deck's angular oscillations (roll, pitch,
yaw) sit in a system's parameter vector (:class:`HarmonicLayout`), the acceleration the
harmonics add, and the deck frame's rates and effective acceleration
(:func:`deck_motion`).  Like :func:`gyrocompass.equations.system.rhs`, every function
builds a heyoka expression graph (``m`` = heyoka) or evaluates numerically (``m`` =
:mod:`math`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from gyrocompass.model import BaseMotion, Harmonic, Oscillation


@dataclass(frozen=True)
class HarmonicLayout:
    """How many harmonics act along each ship axis, how many angular oscillations about
    each deck axis, and whether the suspension point sits off the roll centre (together
    they fix the compiled system's shape).

    ``directed`` counts harmonics whose direction is a parameter too (the geographic
    components of their ship axis, :func:`harmonic_direction`): one compiled system
    then serves surge, sway and heave alike.  Only for a ship on a steady course (the
    periodic system), whose ship axes keep their geographic directions.
    """

    surge: int = 0
    sway: int = 0
    heave: int = 0
    roll: int = 0
    pitch: int = 0
    yaw: int = 0
    lever: bool = False
    directed: int = 0

    @classmethod
    def of(
        cls,
        harmonics: Sequence[Harmonic],
        oscillations: Sequence[Oscillation] = (),
        lever: bool = False,
        directed: bool = False,
    ) -> HarmonicLayout:
        n = {axis: 0 for axis in ("surge", "sway", "heave", "roll", "pitch", "yaw")}
        for axis in [h.axis for h in harmonics] + [o.axis for o in oscillations]:
            n[axis] += 1
        if directed:
            pooled = n.pop("surge") + n.pop("sway") + n.pop("heave")
            return cls(**n, lever=lever, directed=pooled)
        return cls(**n, lever=lever)

    @classmethod
    def of_base(cls, base: BaseMotion) -> HarmonicLayout:
        """The layout of a base motion (the lever arm counts only when it is not zero)."""
        return cls.of(base.harmonics, base.oscillations, any(x != 0.0 for x in base.lever_arm))

    @property
    def n_harmonics(self) -> int:
        return self.surge + self.sway + self.heave + self.directed

    @property
    def nharmonic_parameters(self) -> int:
        """Parameters taken by the harmonics (those of the oscillations follow them)."""
        return 3 * (self.surge + self.sway + self.heave) + DIRECTED_PARAMETERS * self.directed

    @property
    def n_oscillations(self) -> int:
        return self.roll + self.pitch + self.yaw

    @property
    def deck(self) -> bool:
        """True when the deck turns or the suspension is off the roll centre."""
        return self.n_oscillations > 0 or self.lever

    @property
    def n_parameters(self) -> int:
        """Parameters taken by the harmonics, oscillations and lever arm."""
        return (
            self.nharmonic_parameters
            + OSCILLATION_PARAMETERS * self.n_oscillations
            + 3 * self.lever
        )


# Per oscillation: amplitude A, angular frequency nu, phase psi, and the products A*nu,
# A*nu**2 (precomputed: a product of parameters would be one more Taylor series).
OSCILLATION_PARAMETERS = 5
# Per directed harmonic: amplitude, angular frequency, phase and the direction (E, N, Up).
DIRECTED_PARAMETERS = 6


def harmonic_direction(axis: str, sin_k: Any, cos_k: Any) -> tuple[Any, Any, Any]:
    """The geographic components (E, N, Up) of the ship axis ``axis`` (``"surge"``: along
    the track, ``"sway"``: to starboard, ``"heave"``: up) at the course :math:`K`."""
    return {
        "surge": (sin_k, cos_k, 0.0),
        "sway": (cos_k, -sin_k, 0.0),
        "heave": (0.0, 0.0, 1.0),
    }[axis]


def harmonic_parameters(base: BaseMotion, directed: bool = False) -> list[float]:
    """Harmonics (surge, sway, heave), oscillations (roll, pitch, yaw) as parameters;
    ``directed``: each harmonic followed by its direction (see :class:`HarmonicLayout`)."""
    p: list[float] = []
    sin_k, cos_k = math.sin(base.course), math.cos(base.course)
    for axis in ("surge", "sway", "heave"):
        for h in base.harmonics:
            if h.axis == axis:
                p += [h.amplitude, h.angular_frequency, h.phase]
                if directed:
                    p += harmonic_direction(axis, sin_k, cos_k)
    for axis in ("roll", "pitch", "yaw"):
        for o in base.oscillations:
            if o.axis == axis:
                a, nu = o.amplitude, o.angular_frequency
                p += [a, nu, o.phase, a * nu, a * nu * nu]
    return p


def add_harmonics(
    m: Any, t: Any, sin_k: Any, cos_k: Any, acc: list[Any], p: Sequence[Any], layout: HarmonicLayout
) -> tuple[Any, Any, Any]:
    """``acc`` plus the surge, sway and heave harmonics whose parameters start ``p``,
    then the directed ones."""
    k = 0
    for axis, count in (("surge", layout.surge), ("sway", layout.sway), ("heave", layout.heave)):
        direction = harmonic_direction(axis, sin_k, cos_k)
        for _ in range(count):
            value = p[k] * m.sin(p[k + 1] * t + p[k + 2])
            k += 3
            # Only the components that can be nonzero: heave adds nothing east or north.
            for i, component in enumerate(direction):
                if not (isinstance(component, float) and component == 0.0):
                    acc[i] = acc[i] + value * component
    for _ in range(layout.directed):
        value = p[k] * m.sin(p[k + 1] * t + p[k + 2])
        acc = [acc[i] + value * p[k + 3 + i] for i in range(3)]
        k += DIRECTED_PARAMETERS
    return acc[0], acc[1], acc[2]


Vector = list[Any]


def _cross(a: Sequence[Any], b: Sequence[Any]) -> Vector:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


# Turns of a vector's components into a frame turned by an angle (cosine c, sine s)
# about z, x, y: the rows of derivation.rot_z, rot_x, rot_y applied to v.
def turn_z(c: Any, s: Any, v: Sequence[Any]) -> Vector:
    return [c * v[0] + s * v[1], c * v[1] - s * v[0], v[2]]


def turn_x(c: Any, s: Any, v: Sequence[Any]) -> Vector:
    return [v[0], c * v[1] + s * v[2], c * v[2] - s * v[1]]


def turn_y(c: Any, s: Any, v: Sequence[Any]) -> Vector:
    return [c * v[0] - s * v[2], v[1], s * v[0] + c * v[2]]


@dataclass(frozen=True)
class _Angle:
    """An oscillation angle and its first two derivatives, with its sine and cosine."""

    angle: Any
    rate: Any
    acceleration: Any
    sin: Any
    cos: Any


def _angles(m: Any, t: Any, p: Sequence[Any], layout: HarmonicLayout) -> dict[str, _Angle | None]:
    """Roll, pitch and yaw :math:`\\theta = \\sum A\\sin(\\nu t + \\psi)` and their rates from
    the oscillation parameters that start ``p``; ``None`` for an axis without any."""
    out: dict[str, _Angle | None] = {}
    k = 0
    for axis, count in (("roll", layout.roll), ("pitch", layout.pitch), ("yaw", layout.yaw)):
        if count == 0:
            out[axis] = None
            continue
        angle: Any = 0.0
        rate: Any = 0.0
        acc: Any = 0.0
        for _ in range(count):
            arg = p[k + 1] * t + p[k + 2]
            sin_arg, cos_arg = m.sin(arg), m.cos(arg)
            angle = angle + p[k] * sin_arg
            rate = rate + p[k + 3] * cos_arg
            acc = acc - p[k + 4] * sin_arg
            k += OSCILLATION_PARAMETERS
        out[axis] = _Angle(angle, rate, acc, m.sin(angle), m.cos(angle))
    return out


@dataclass(frozen=True)
class _Attitude:
    """The deck's roll, pitch and yaw (``None`` for an axis without any) and the course
    :math:`K` (its sine and cosine)."""

    roll: _Angle | None
    pitch: _Angle | None
    yaw: _Angle | None
    sin_k: Any
    cos_k: Any

    def to_deck(self, v: Sequence[Any]) -> Vector:
        """``v`` (geographic axes) in deck axes."""
        roll, pitch, yaw, sin_k, cos_k = self.roll, self.pitch, self.yaw, self.sin_k, self.cos_k
        w = turn_z(cos_k, -sin_k, v)
        if yaw is not None:
            w = turn_z(yaw.cos, -yaw.sin, w)
        if pitch is not None:
            w = turn_x(pitch.cos, pitch.sin, w)
        if roll is not None:
            w = turn_y(roll.cos, roll.sin, w)
        return turn_z(cos_k, sin_k, w)


@dataclass(frozen=True)
class _Turns:
    """The heading axis in deck axes, and each turn's axis, rate and angular acceleration
    (deck axes)."""

    up: Vector
    turns: list[tuple[Vector, Any, Any]]


@dataclass(frozen=True)
class _RelativeRate:
    """The deck's rate relative to the geographic frame and its derivative, deck axes."""

    w_r: Vector
    dw_r: Vector


def _turns(att: _Attitude, k_dot: Any) -> _Turns:
    """The turns of :math:`D`, heading, pitch, roll, course, in deck components."""
    roll, pitch, yaw, sin_k, cos_k = att.roll, att.pitch, att.yaw, att.sin_k, att.cos_k
    e_z: Vector = [0.0, 0.0, 1.0]
    turns: list[tuple[Vector, Any, Any]] = []
    up = [0.0, 0.0, 1.0]  # heading axis, carried through the pitch and roll turns
    if pitch is not None:
        up = turn_x(pitch.cos, pitch.sin, up)
    if roll is not None:
        up = turn_y(roll.cos, roll.sin, up)
    up = turn_z(cos_k, sin_k, up)
    heading_rate: Any = 0.0 if k_dot is None else -k_dot
    heading_acc: Any = 0.0
    if yaw is not None:
        heading_rate, heading_acc = heading_rate - yaw.rate, -yaw.acceleration
    if yaw is not None or k_dot is not None:
        turns.append((up, heading_rate, heading_acc))
    if pitch is not None:
        ex = [1.0, 0.0, 0.0] if roll is None else [roll.cos, 0.0, roll.sin]
        turns.append((turn_z(cos_k, sin_k, ex), pitch.rate, pitch.acceleration))
    if roll is not None:
        turns.append(([sin_k, cos_k, 0.0], roll.rate, roll.acceleration))
    if k_dot is not None:
        turns.append((e_z, k_dot, 0.0))
    return _Turns(up, turns)


def _relative_rate(turns: list[tuple[Vector, Any, Any]]) -> _RelativeRate:
    """:math:`\\boldsymbol\\omega_r` and :math:`\\dot{\\boldsymbol\\omega}_r` of the ``turns``."""
    w_r: Vector = [0.0, 0.0, 0.0]
    dw_r: Vector = [0.0, 0.0, 0.0]
    for k, (u, rate, acc) in enumerate(turns):
        w_r = [w_r[i] + rate * u[i] for i in range(3)]
        dw_r = [dw_r[i] + acc * u[i] for i in range(3)]
        for u_j, rate_j, _ in turns[k + 1 :]:
            c = _cross(u, u_j)
            dw_r = [dw_r[i] + (rate * rate_j) * c[i] for i in range(3)]
    return _RelativeRate(w_r, dw_r)


def _with_lever(acc: Vector, w_r: Vector, dw_r: Vector, k_dot: Any, lever: Sequence[Any]) -> Vector:
    """``acc`` plus the tangential and centripetal accelerations of the ``lever`` arm."""
    w_s, eps = list(w_r), list(dw_r)
    if k_dot is not None:
        w_s[2] = w_s[2] - k_dot
        eps = [eps[0] - k_dot * w_r[1], eps[1] + k_dot * w_r[0], eps[2]]
    tangential = _cross(eps, lever)
    centripetal = _cross(w_s, _cross(w_s, lever))
    return [acc[i] + tangential[i] + centripetal[i] for i in range(3)]


def deck_motion(
    m: Any,
    t: Any,
    sin_k: Any,
    cos_k: Any,
    k_dot: Any,
    rates: Sequence[Any],
    rate_derivatives: Sequence[Any] | None,
    acceleration: Sequence[Any],
    g: Any,
    p: Sequence[Any],
    lever: Sequence[Any] | None,
    layout: HarmonicLayout,
) -> tuple[Vector, Vector, Vector]:
    r"""Base rates, their derivatives and the effective acceleration in the deck frame.

    The outer gimbal axis is fixed to the deck, so the frame of :math:`\alpha` is the deck
    frame :math:`D`, the geographic frame carried by the ship's roll, pitch and yaw:

    .. math::

        D = R_z(K)\,R_y(\rho)\,R_x(\theta)\,R_z(-K-\psi),

    (rows are the turned axes; heading :math:`K+\psi`, then pitch :math:`\theta` about the
    athwartships axis, then roll :math:`\rho` about the fore-and-aft axis; the last turn
    :math:`R_z(K)` makes :math:`D` the geographic frame when the deck is level, so
    :math:`\alpha` is still the azimuth from north on a level deck).  With the turns'
    axes :math:`\mathbf u_k` and rates :math:`\dot\theta_k` (heading
    :math:`-(\dot K + \dot\psi)`, pitch, roll, then :math:`\dot K`) in deck axes, the
    deck's rate relative to the geographic frame and its derivative are

    .. math::

        \boldsymbol\omega_r = \sum_k \dot\theta_k\mathbf u_k, \qquad
        \dot{\boldsymbol\omega}_r = \sum_k \ddot\theta_k\mathbf u_k
            + \sum_{j>k}\dot\theta_k\dot\theta_j\,\mathbf u_k\times\mathbf u_j,

    and the quantities of the equations of motion (derived for an arbitrary frame) are

    .. math::

        \boldsymbol\omega_0^D = D\boldsymbol\omega_0 + \boldsymbol\omega_r,\quad
        \dot{\boldsymbol\omega}_0^D = D\dot{\boldsymbol\omega}_0
            - \boldsymbol\omega_r\times D\boldsymbol\omega_0 + \dot{\boldsymbol\omega}_r,
        \quad
        \mathbf a^D = D\mathbf a + \boldsymbol\varepsilon\times\boldsymbol\ell
            + \boldsymbol\omega_s\times(\boldsymbol\omega_s\times\boldsymbol\ell)
            + g\,(D\mathbf e_z - \mathbf e_z).

    The last term carries gravity's tilt in deck axes: the generalised force is
    :math:`m(\mathbf g - \mathbf a)` with :math:`\mathbf g = -gD\mathbf e_z` in deck axes,
    which is :math:`m(-g\mathbf e_z - \mathbf a^D)`.  :math:`\boldsymbol\ell` is the lever
    arm from the roll centre to the suspension point (deck axes),
    :math:`\boldsymbol\omega_s = \boldsymbol\omega_r - \dot K\mathbf e_z` the ship's
    rate and :math:`\boldsymbol\varepsilon = \dot{\boldsymbol\omega}_r - \dot K\,
    \boldsymbol\omega_r\times\mathbf e_z` its angular acceleration, both relative to
    the geographic frame: the transport rate :math:`v/R` and the Earth's rate (below
    :math:`10^{-4}` rad/s) are left out of the lever-arm terms.

    ``k_dot`` and ``rate_derivatives`` may be ``None`` (zero: a constant course and
    constant base rates); ``lever`` is ``None`` when the arm is zero.
    """
    ang = _angles(m, t, p, layout)
    att = _Attitude(ang["roll"], ang["pitch"], ang["yaw"], sin_k, cos_k)
    # Turn axes in deck components, with their rates and angular accelerations.
    axes = _turns(att, k_dot)
    up = axes.up
    relative = _relative_rate(axes.turns)
    w_r, dw_r = relative.w_r, relative.dw_r

    w0 = att.to_deck(rates)
    cross = _cross(w_r, w0)
    dw0 = [dw_r[i] - cross[i] for i in range(3)]
    if rate_derivatives is not None:
        d = att.to_deck(rate_derivatives)
        dw0 = [dw0[i] + d[i] for i in range(3)]
    acc = att.to_deck(acceleration)
    acc = [acc[0] + g * up[0], acc[1] + g * up[1], acc[2] + g * up[2] - g]
    if lever is not None:
        acc = _with_lever(acc, w_r, dw_r, k_dot, lever)
    return [w0[i] + w_r[i] for i in range(3)], dw0, acc
