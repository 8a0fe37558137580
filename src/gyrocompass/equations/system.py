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
from gyrocompass.equations.deck import (
    DIRECTED_PARAMETERS as DIRECTED_PARAMETERS,
)
from gyrocompass.equations.deck import (
    OSCILLATION_PARAMETERS as OSCILLATION_PARAMETERS,
)
from gyrocompass.equations.deck import (
    HarmonicLayout,
    add_harmonics,
    deck_motion,
    harmonic_parameters,
    turn_z,
)
from gyrocompass.equations.deck import (
    Vector as Vector,
)
from gyrocompass.equations.deck import (
    harmonic_direction as harmonic_direction,
)
from gyrocompass.model import Gyrocompass, InputError, Scenario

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
        *harmonic_parameters(base),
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
    return add_harmonics(m, t, m.sin(K), m.cos(K), acc, p[len(PARAMETERS) :], layout)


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
        k = len(PARAMETERS) + layout.nharmonic_parameters
        lever = turn_z(m.cos(K), m.sin(K), p[n - 3 : n]) if layout.lever else None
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
    p += [sin_k, cos_k, *harmonic_parameters(base, directed)]
    if HarmonicLayout.of_base(base).lever:
        p += turn_z(cos_k, sin_k, base.lever_arm)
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
    a: Sequence[Any] = add_harmonics(m, t, sin_k, cos_k, list(p[_S_ACCEL]), p[n0:], layout)
    n = n0 + layout.n_parameters
    if layout.deck:
        k = n0 + layout.nharmonic_parameters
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
    layout: HarmonicLayout = HarmonicLayout()  # noqa: RUF009 (a frozen dataclass)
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
