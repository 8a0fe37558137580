"""The first-order system integrated by every solver, assembled from the generated code.

State vector (7): :math:`(\\alpha, \\beta, \\dot\\alpha, \\dot\\beta, \\varphi, v, K)`,
followed, for an instrument with a liquid ballistic, by the liquid's imbalance :math:`x`
(:class:`~gyrocompass.model.Damping`; the 4-state systems likewise gain it as a fifth).
The ship's latitude, speed and course are states so that a voyage of legs (turns,
speed changes) is integrated exactly; within a leg :math:`\\dot v` and :math:`\\dot K`
are constant parameters.

Parameter vector: see :data:`PARAMETERS`, then three numbers (amplitude, angular
frequency, phase) per harmonic, surge harmonics first, then sway, then heave (or, in
the periodic system of a Floquet analysis, six per harmonic, its direction included:
:class:`HarmonicLayout`), then the products of parameters in
:data:`DERIVED_PARAMETERS` (precomputed, since heyoka would make each such product one
more Taylor series).  The
same :func:`rhs` builds the heyoka expression graph (``m`` = heyoka, ``p`` = ``par[i]``)
and evaluates numerically for SciPy (``m`` = :mod:`math`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any, Literal

from gyrocompass.equations import _generated as gen
from gyrocompass.model import (
    BaseMotion,
    Gyrocompass,
    Harmonic,
    InputError,
    Oscillation,
    Scenario,
)

STATE = ("alpha", "beta", "alpha_rate", "beta_rate", "latitude", "speed_over_radius", "course")
PARAMETERS = (
    "Je",
    "H",
    "ml",
    "g",
    "earth_rate",
    "earth_radius",
    "speed_rate",
    "course_rate",
    "follow_latitude",
    "coriolis",
    "accel_east",
    "accel_north",
    "accel_up",
)
_P = {name: i for i, name in enumerate(PARAMETERS)}
# follow_latitude*earth_rate, speed_rate/earth_radius, earth_radius*course_rate,
# coriolis*earth_radius, 2*coriolis*earth_rate*earth_radius (see derived_parameters).
DERIVED_PARAMETERS = (
    "follow_omega",
    "speed_rate_over_radius",
    "radius_course_rate",
    "coriolis_radius",
    "coriolis_2_omega_radius",
)


# The instrument's options (gyrocompass.model.Damping, NeglectedParts), appended to either
# parameter vector when the instrument has any: see instrument_parameters.
INSTRUMENT_PARAMETERS = (
    "c_tilt",
    "c_outer",
    "c_inner",
    "f_outer",
    "f_inner",
    "k_f",
    "J_x",
    "J_y",
    "J_z",
    "J_o",
    "ml_b",
    "ml_be",
    "lag_gain",
)
#: The liquid ballistic's state, appended to a system's states when it is fitted.
LIQUID_STATE = "liquid"
InstrumentKind = Literal["plain", "damped", "full"]


def instrument_kind(instrument: Gyrocompass) -> InstrumentKind:
    """Which generated accelerations the instrument needs: ``"plain"`` (the paper's
    model), ``"damped"`` (damping or friction torques: the Resal form with them) or
    ``"full"`` (added inertias: the expanded form of ``derive_instrument``)."""
    if instrument.parts.inertial:
        return "full"
    if instrument.damping.active or instrument.parts.friction:
        return "damped"
    return "plain"


def instrument_parameters(instrument: Gyrocompass, gravity: float) -> list[float]:
    """Values of :data:`INSTRUMENT_PARAMETERS` for ``instrument`` under ``gravity``
    (m/s²) (runtime parameters, so that one compiled integrator serves every damping
    design)."""
    dmp, parts = instrument.damping, instrument.parts
    ml_b = lag_gain = 0.0  # the liquid's pendulosity k_b/g, and 1/(g tau)
    if dmp.has_ballistic:
        if not gravity > 0.0:  # k_b and tau are the liquid's under this gravity
            raise InputError(
                f"a liquid ballistic (damping.ballistic) needs earth.gravity > 0; got {gravity:g}"
            )
        ml_b, lag_gain = dmp.ballistic / gravity, 1.0 / (gravity * dmp.ballistic_lag)
    pendulum = instrument.mass * instrument.offset**2 if parts.pendulum_inertia else 0.0
    jx, jy, jz = parts.inner_gimbal
    return [
        dmp.tilt,
        dmp.outer_viscous,
        dmp.inner_rate_coefficient,
        parts.outer_friction,
        parts.inner_friction,
        1.0 / parts.friction_rate,
        jx + pendulum,
        jy + pendulum,
        jz,
        parts.outer_gimbal,
        ml_b,
        dmp.ballistic_offset * ml_b,
        lag_gain,
    ]


def gyro_accelerations(
    m: Any, kind: InstrumentKind, args: Sequence[Any], options: Sequence[Any]
) -> tuple[Any, Any]:
    """:math:`(\\ddot\\alpha, \\ddot\\beta)` from the generated function for ``kind``;
    ``args`` are those of :func:`~gyrocompass.equations._generated.accelerations`,
    ``options`` the :data:`INSTRUMENT_PARAMETERS` (unused when ``kind`` is plain)."""
    if kind == "plain":
        out = gen.accelerations(m, *args)
    elif kind == "damped":
        out = gen.damped_accelerations(m, *args, *options[:6])
    else:
        out = gen.instrument_accelerations(m, *args, *options[:10])
    return out[0], out[1]


def gyro_rates(
    m: Any, kind: InstrumentKind, args: Sequence[Any], options: Sequence[Any], liquid: Any = None
) -> list[Any]:
    """:math:`[\\ddot\\alpha, \\ddot\\beta]` as :func:`gyro_accelerations`, and with the
    liquid ballistic's imbalance ``liquid`` (None: no ballistic) its torques added,
    :math:`Q_i^b/M_{ii}` (the mass matrix is diagonal), and the imbalance's rate
    :math:`\\dot x` appended."""
    acc = gyro_accelerations(m, kind, args, options)
    if liquid is None:
        return [acc[0], acc[1]]
    al, be, a, je, g = args[0], args[1], args[10:13], args[13], args[16]
    q_alpha, q_beta, rate = gen.ballistic(m, al, be, *a, g, liquid, *options[10:13])
    # Without added inertias the parts' moments are literal zeros (heyoka drops them).
    parts = options[6:10] if kind == "full" else (0.0, 0.0, 0.0, 0.0)
    m_alpha, m_beta = gen.mass_diagonal(m, be, je, *parts)
    return [acc[0] + q_alpha / m_alpha, acc[1] + q_beta / m_beta, rate]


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
    def n_harmonic_parameters(self) -> int:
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
            self.n_harmonic_parameters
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


def _harmonic_parameters(base: BaseMotion, directed: bool = False) -> list[float]:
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


def parameters(
    scenario: Scenario, speed_rate: float = 0.0, course_rate: float = 0.0
) -> list[float]:
    """The numeric parameter vector for ``scenario`` with the given leg rates."""
    inst, base, earth = scenario.instrument, scenario.base, scenario.earth
    p = [
        inst.equatorial_inertia,
        inst.angular_momentum,
        inst.pendulosity,
        earth.gravity,
        earth.rate,
        earth.radius,
        speed_rate,
        course_rate,
        1.0 if base.follow_latitude else 0.0,
        1.0 if base.coriolis else 0.0,
        *base.acceleration,
        *_harmonic_parameters(base),
    ]
    if HarmonicLayout.of_base(base).lever:
        p += base.lever_arm
    return p + derived_parameters(p) + _options(inst, earth.gravity)


def _options(instrument: Gyrocompass, gravity: float) -> list[float]:
    """The instrument parameters the generated function for its kind reads (heyoka
    counts a system's parameters by the highest index used)."""
    used = {"plain": 0, "damped": 6, "full": 10}[instrument_kind(instrument)]
    if instrument.damping.has_ballistic:
        used = len(INSTRUMENT_PARAMETERS)
    return instrument_parameters(instrument, gravity)[:used]


def derived_parameters(p: Sequence[float]) -> list[float]:
    """The values of :data:`DERIVED_PARAMETERS` for the leading entries of ``p``
    (:data:`PARAMETERS`)."""
    follow, cor = p[_P["follow_latitude"]], p[_P["coriolis"]]
    omega, radius = p[_P["earth_rate"]], p[_P["earth_radius"]]
    speed_rate, course_rate = p[_P["speed_rate"]], p[_P["course_rate"]]
    return [
        follow * omega,
        speed_rate / radius,
        radius * course_rate,
        cor * radius,
        2.0 * cor * omega * radius,
    ]


def initial_state(scenario: Scenario) -> list[float]:
    """The 7-state start vector; the speed enters as v/R (see :func:`rhs`)."""
    b = scenario.base
    return [*scenario.initial.as_tuple(), b.latitude, b.speed / scenario.earth.radius, b.course]


def base_acceleration(
    m: Any, t: Any, phi: Any, v: Any, K: Any, phi_dot: Any, p: Sequence[Any], layout: HarmonicLayout
) -> tuple[Any, Any, Any]:
    """Acceleration of the roll centre, geographic axes (E, N, Up)."""
    track = gen.track_acceleration(m, phi, v, K, phi_dot, p[_P["speed_rate"]], p[_P["course_rate"]])
    cor = gen.coriolis_acceleration(m, phi, v, K, p[_P["earth_rate"]], p[_P["earth_radius"]])
    flag = p[_P["coriolis"]]
    acc = [track[i] + flag * cor[i] for i in range(3)]
    return _add_given_acceleration(m, t, K, acc, p, layout)


def _add_given_acceleration(
    m: Any, t: Any, K: Any, acc: list[Any], p: Sequence[Any], layout: HarmonicLayout
) -> tuple[Any, Any, Any]:
    """``acc`` plus the constant acceleration and the harmonics of the parameters."""
    acc = [acc[i] + p[_P[name]] for i, name in enumerate(("accel_east", "accel_north", "accel_up"))]
    return _add_harmonics(m, t, m.sin(K), m.cos(K), acc, p[len(PARAMETERS) :], layout)


def _add_harmonics(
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
def _turn_z(c: Any, s: Any, v: Sequence[Any]) -> Vector:
    return [c * v[0] + s * v[1], c * v[1] - s * v[0], v[2]]


def _turn_x(c: Any, s: Any, v: Sequence[Any]) -> Vector:
    return [v[0], c * v[1] + s * v[2], c * v[2] - s * v[1]]


def _turn_y(c: Any, s: Any, v: Sequence[Any]) -> Vector:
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
    roll, pitch, yaw = ang["roll"], ang["pitch"], ang["yaw"]
    e_z: Vector = [0.0, 0.0, 1.0]

    def to_deck(v: Sequence[Any]) -> Vector:
        w = _turn_z(cos_k, -sin_k, v)
        if yaw is not None:
            w = _turn_z(yaw.cos, -yaw.sin, w)
        if pitch is not None:
            w = _turn_x(pitch.cos, pitch.sin, w)
        if roll is not None:
            w = _turn_y(roll.cos, roll.sin, w)
        return _turn_z(cos_k, sin_k, w)

    # Turn axes in deck components, with their rates and angular accelerations.
    turns: list[tuple[Vector, Any, Any]] = []
    up = [0.0, 0.0, 1.0]  # heading axis, carried through the pitch and roll turns
    if pitch is not None:
        up = _turn_x(pitch.cos, pitch.sin, up)
    if roll is not None:
        up = _turn_y(roll.cos, roll.sin, up)
    up = _turn_z(cos_k, sin_k, up)
    heading_rate: Any = 0.0 if k_dot is None else -k_dot
    heading_acc: Any = 0.0
    if yaw is not None:
        heading_rate, heading_acc = heading_rate - yaw.rate, -yaw.acceleration
    if yaw is not None or k_dot is not None:
        turns.append((up, heading_rate, heading_acc))
    if pitch is not None:
        ex = [1.0, 0.0, 0.0] if roll is None else [roll.cos, 0.0, roll.sin]
        turns.append((_turn_z(cos_k, sin_k, ex), pitch.rate, pitch.acceleration))
    if roll is not None:
        turns.append(([sin_k, cos_k, 0.0], roll.rate, roll.acceleration))
    if k_dot is not None:
        turns.append((e_z, k_dot, 0.0))

    w_r: Vector = [0.0, 0.0, 0.0]
    dw_r: Vector = [0.0, 0.0, 0.0]
    for k, (u, rate, acc) in enumerate(turns):
        w_r = [w_r[i] + rate * u[i] for i in range(3)]
        dw_r = [dw_r[i] + acc * u[i] for i in range(3)]
        for u_j, rate_j, _ in turns[k + 1 :]:
            c = _cross(u, u_j)
            dw_r = [dw_r[i] + (rate * rate_j) * c[i] for i in range(3)]

    w0 = to_deck(rates)
    cross = _cross(w_r, w0)
    dw0 = [dw_r[i] - cross[i] for i in range(3)]
    if rate_derivatives is not None:
        d = to_deck(rate_derivatives)
        dw0 = [dw0[i] + d[i] for i in range(3)]
    acc = to_deck(acceleration)
    acc = [acc[0] + g * up[0], acc[1] + g * up[1], acc[2] + g * up[2] - g]
    if lever is not None:
        w_s, eps = list(w_r), list(dw_r)
        if k_dot is not None:
            w_s[2] = w_s[2] - k_dot
            eps = [eps[0] - k_dot * w_r[1], eps[1] + k_dot * w_r[0], eps[2]]
        tangential = _cross(eps, lever)
        centripetal = _cross(w_s, _cross(w_s, lever))
        acc = [acc[i] + tangential[i] + centripetal[i] for i in range(3)]
    return [w0[i] + w_r[i] for i in range(3)], dw0, acc


def rhs(
    m: Any,
    t: Any,
    y: Sequence[Any],
    p: Sequence[Any],
    layout: HarmonicLayout,
    instrument: InstrumentKind = "plain",
) -> list[Any]:
    """Right-hand side :math:`\\dot y = f(t, y; p)` of the full nonlinear system.

    The sixth state is the speed divided by the Earth's radius, :math:`v/R` (rad/s): a
    Taylor integrator's error is relative to the largest state, and the speed in m/s
    (tens) would otherwise set it, loosening the angles by the same factor.  The base
    kinematics are :func:`~gyrocompass.equations._generated.voyage_kinematics`, written
    in :math:`v/R` with the products of parameters precomputed
    (:data:`DERIVED_PARAMETERS`).
    """
    al, be, ald, bed, phi, v_over_r, K = y[:7]
    n = len(PARAMETERS) + layout.n_parameters
    derived = p[n : n + len(DERIVED_PARAMETERS)]
    v_dot, K_dot = p[_P["speed_rate"]], p[_P["course_rate"]]
    kin = gen.voyage_kinematics(
        m, phi, v_over_r, K, p[_P["earth_rate"]], v_dot, K_dot, p[_P["follow_latitude"]], *derived
    )
    a: Sequence[Any] = _add_given_acceleration(m, t, K, list(kin[6:9]), p, layout)
    w: Sequence[Any] = kin[:3]
    dw: Sequence[Any] = kin[3:6]
    if layout.deck:
        k = len(PARAMETERS) + layout.n_harmonic_parameters
        lever = _turn_z(m.cos(K), m.sin(K), p[n - 3 : n]) if layout.lever else None
        w, dw, a = deck_motion(
            m, t, m.sin(K), m.cos(K), K_dot, w, dw, a, p[_P["g"]], p[k:], lever, layout
        )
    args = (al, be, ald, bed, *w, *dw, *a, p[_P["Je"]], p[_P["H"]], p[_P["ml"]], p[_P["g"]])
    options = p[n + len(DERIVED_PARAMETERS) :]
    rates = gyro_rates(m, instrument, args, options, _liquid(y, 7))
    return [ald, bed, *rates[:2], kin[9], derived[1], K_dot, *rates[2:]]


def _liquid(y: Sequence[Any], n: int) -> Any:
    """The liquid ballistic's imbalance, the state after the first ``n`` (None without)."""
    return y[n] if len(y) > n else None


STEADY_STATE = STATE[:4]
STEADY_PARAMETERS = ("Je", "H", "ml", "g", "w0x", "w0y", "w0z", "a0x", "a0y", "a0z")
_S = {name: i for i, name in enumerate(STEADY_PARAMETERS)}
# The instrument's four (Je, H, ml, g), the base rates and the base acceleration.
_S_GYRO = slice(_S["Je"], _S["g"] + 1)
_S_RATES = slice(_S["w0x"], _S["w0z"] + 1)
_S_ACCEL = slice(_S["a0x"], _S["a0z"] + 1)


def is_steady(scenario: Scenario) -> bool:
    """True when the base rates and acceleration stay constant (no legs, no harmonics, no
    deck oscillation, latitude held): the gyro equations are then autonomous and
    integrated alone."""
    return _ship_steady(scenario) and not HarmonicLayout.of_base(scenario.base).n_parameters


def _ship_steady(scenario: Scenario) -> bool:
    """True when the ship's latitude, speed and course stay constant."""
    b = scenario.base
    return not b.legs and not b.follow_latitude


def steady_parameters(scenario: Scenario) -> list[float]:
    """Parameter vector of :func:`rhs_steady` (see :data:`STEADY_PARAMETERS`)."""
    return _steady_values(scenario) + _options(scenario.instrument, scenario.earth.gravity)


def _steady_values(scenario: Scenario) -> list[float]:
    """The values of :data:`STEADY_PARAMETERS`."""
    kin = base_kinematics(scenario)
    inst = scenario.instrument
    return [
        inst.equatorial_inertia,
        inst.angular_momentum,
        inst.pendulosity,
        scenario.earth.gravity,
        *kin.rates,
        *kin.acceleration,
    ]


def rhs_steady(
    m: Any, t: Any, y: Sequence[Any], p: Sequence[Any], instrument: InstrumentKind = "plain"
) -> list[Any]:
    """Right-hand side for a steadily moving base: constant
    :math:`\\boldsymbol\\omega_0` and :math:`\\mathbf a` as parameters, 4 states."""
    al, be, ald, bed = y[:4]
    args = (al, be, ald, bed, *p[_S_RATES], 0.0, 0.0, 0.0, *p[_S_ACCEL], *p[_S_GYRO])
    rates = gyro_rates(m, instrument, args, p[len(STEADY_PARAMETERS) :], _liquid(y, 4))
    return [ald, bed, *rates]


# The periodic system's parameters: the steady ones, the course's sine and cosine, then
# the harmonics, the oscillations and the lever arm (deck axes) as in the voyage system.
PERIODIC_PARAMETERS = (*STEADY_PARAMETERS, "sin_course", "cos_course")


def periodic_parameters(scenario: Scenario, directed: bool = False) -> list[float]:
    """Parameter vector of :func:`rhs_periodic` (``directed``: for the layout with the
    harmonics' directions as parameters, :class:`HarmonicLayout`)."""
    base = scenario.base
    p = _steady_values(replace(scenario, base=replace(base, harmonics=())))
    sin_k, cos_k = math.sin(base.course), math.cos(base.course)
    p += [sin_k, cos_k, *_harmonic_parameters(base, directed)]
    if HarmonicLayout.of_base(base).lever:
        p += _turn_z(cos_k, sin_k, base.lever_arm)
    return p + _options(scenario.instrument, scenario.earth.gravity)


def rhs_periodic(
    m: Any,
    t: Any,
    y: Sequence[Any],
    p: Sequence[Any],
    layout: HarmonicLayout,
    instrument: InstrumentKind = "plain",
) -> list[Any]:
    """Right-hand side for a ship on a steady course and speed whose deck oscillates or
    whose suspension point is shaken: the base rates and the roll centre's acceleration
    are constant parameters, the harmonics and oscillations explicit functions of time
    (4 states, periodic in time when every excitation shares one period)."""
    al, be, ald, bed = y[:4]
    n0 = len(PERIODIC_PARAMETERS)
    sin_k, cos_k = p[n0 - 2], p[n0 - 1]  # the last two of PERIODIC_PARAMETERS
    w: Sequence[Any] = p[_S_RATES]
    dw: Sequence[Any] = (0.0, 0.0, 0.0)
    a: Sequence[Any] = _add_harmonics(m, t, sin_k, cos_k, list(p[_S_ACCEL]), p[n0:], layout)
    n = n0 + layout.n_parameters
    if layout.deck:
        k = n0 + layout.n_harmonic_parameters
        lever = p[n - 3 : n] if layout.lever else None
        g = p[_S["g"]]
        w, dw, a = deck_motion(m, t, sin_k, cos_k, None, w, None, a, g, p[k:], lever, layout)
    args = (al, be, ald, bed, *w, *dw, *a, *p[_S_GYRO])
    return [ald, bed, *gyro_rates(m, instrument, args, p[n:], _liquid(y, 4))]


@dataclass(frozen=True)
class System:
    """Which first-order system a scenario needs: the 4-state steady one, the 4-state
    periodic one (steady ship, harmonics or deck oscillations) or the 7-state voyage one,
    with a given harmonic layout.  Hashable, so compiled integrators are cached per
    system shape."""

    steady: bool
    layout: HarmonicLayout = HarmonicLayout()
    periodic: bool = False
    instrument: InstrumentKind = "plain"
    liquid: bool = False

    @classmethod
    def of(cls, scenario: Scenario, *, directed: bool = False) -> System:
        """The system of ``scenario``; ``directed``: a periodic system takes the harmonics'
        directions as parameters (:class:`HarmonicLayout`), so that one compiled system
        serves every linear axis (the Floquet analyses shake one axis after another)."""
        kind = instrument_kind(scenario.instrument)
        liquid = scenario.instrument.damping.has_ballistic
        if is_steady(scenario):
            return cls(True, instrument=kind, liquid=liquid)
        base, periodic = scenario.base, _ship_steady(scenario)
        lever = any(x != 0.0 for x in base.lever_arm)
        layout = HarmonicLayout.of(base.harmonics, base.oscillations, lever, directed and periodic)
        return cls(False, layout, periodic, kind, liquid)

    @property
    def states(self) -> tuple[str, ...]:
        states = STEADY_STATE if self.steady or self.periodic else STATE
        return (*states, LIQUID_STATE) if self.liquid else states

    def n_parameters(self, scenario: Scenario) -> int:
        return len(self.parameters(scenario))

    def rhs(self, m: Any, t: Any, y: Sequence[Any], p: Sequence[Any]) -> list[Any]:
        if self.steady:
            return rhs_steady(m, t, y, p, self.instrument)
        if self.periodic:
            return rhs_periodic(m, t, y, p, self.layout, self.instrument)
        return rhs(m, t, y, p, self.layout, self.instrument)

    def initial_state(self, scenario: Scenario) -> list[float]:
        """The start vector; a liquid ballistic starts settled at the initial tilt in
        the apparent gravity at the start, :math:`x_0 = \\mathbf G\\cdot\\mathbf y_1/
        \\mathbf G\\cdot\\mathbf z_1` (the imbalance's rate is affine in :math:`x`, so
        its zero follows from two evaluations)."""
        y = initial_state(scenario)[: len(self.states) - self.liquid]
        if not self.liquid:
            return y
        seg = scenario.base.segments(scenario.simulation.duration)[0]
        p = self.parameters(scenario, seg.speed_rate, seg.course_rate)
        level, full = (self.rhs(math, 0.0, [*y, x], p)[-1] for x in (0.0, 1.0))
        return [*y, level / (level - full)]

    def parameters(
        self, scenario: Scenario, speed_rate: float = 0.0, course_rate: float = 0.0
    ) -> list[float]:
        if self.steady:
            return steady_parameters(scenario)
        if self.periodic:
            return periodic_parameters(scenario, self.layout.directed > 0)
        return parameters(scenario, speed_rate, course_rate)


@dataclass(frozen=True)
class BaseKinematics:
    """Numeric :math:`\\boldsymbol\\omega_0`, :math:`\\dot{\\boldsymbol\\omega}_0` and
    :math:`\\mathbf a` (geographic E, N, Up) at one instant."""

    rates: tuple[float, float, float]
    rate_derivatives: tuple[float, float, float]
    acceleration: tuple[float, float, float]


def base_kinematics(
    scenario: Scenario, t: float = 0.0, state: Sequence[float] | None = None
) -> BaseKinematics:
    """Base rates and acceleration at time ``t`` for the ship state (φ, v, K) in ``state``
    (default: the start of the voyage, with the first segment's rates)."""
    seg = scenario.base.segments(max(t, 1e-12) + 1e-9)[-1]
    p = parameters(scenario, seg.speed_rate, seg.course_rate)
    if state is None:
        b = scenario.base
        state = (b.latitude, b.speed, b.course)
    phi, v, K = state
    layout = HarmonicLayout.of_base(scenario.base)
    phi_dot = p[_P["follow_latitude"]] * v * math.cos(K) / p[_P["earth_radius"]]
    Omega, R = p[_P["earth_rate"]], p[_P["earth_radius"]]
    w = gen.base_rates(math, phi, v, K, Omega, R)
    dw = gen.base_rate_derivatives(
        math, phi, v, K, phi_dot, seg.speed_rate, seg.course_rate, Omega, R
    )
    a = base_acceleration(math, t, phi, v, K, phi_dot, p, layout)
    return BaseKinematics(tuple(w), tuple(dw), tuple(float(x) for x in a))  # type: ignore[arg-type]
