"""The first-order system integrated by every solver, assembled from the generated code.

State vector (7): :math:`(\\alpha, \\beta, \\dot\\alpha, \\dot\\beta, \\varphi, v, K)`.
The ship's latitude, speed and course are states so that a voyage of legs (turns,
speed changes) is integrated exactly; within a leg :math:`\\dot v` and :math:`\\dot K`
are constant parameters.

Parameter vector: see :data:`PARAMETERS`, then three numbers (amplitude, angular
frequency, phase) per harmonic, surge harmonics first, then sway, then heave, then the
products of parameters in :data:`DERIVED_PARAMETERS` (precomputed, since heyoka would
make each such product one more Taylor series).  The
same :func:`rhs` builds the heyoka expression graph (``m`` = heyoka, ``p`` = ``par[i]``)
and evaluates numerically for SciPy (``m`` = :mod:`math`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

from gyrocompass.equations import _generated as gen
from gyrocompass.model import Gyrocompass, Harmonic, Scenario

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
)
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


def instrument_parameters(instrument: Gyrocompass) -> list[float]:
    """Values of :data:`INSTRUMENT_PARAMETERS` for ``instrument`` (runtime parameters,
    so that one compiled integrator serves every damping design)."""
    dmp, parts = instrument.damping, instrument.parts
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


@dataclass(frozen=True)
class HarmonicLayout:
    """How many harmonics act along each ship axis (fixes the compiled system's shape)."""

    surge: int = 0
    sway: int = 0
    heave: int = 0

    @classmethod
    def of(cls, harmonics: Sequence[Harmonic]) -> HarmonicLayout:
        return cls(*(sum(h.axis == axis for h in harmonics) for axis in ("surge", "sway", "heave")))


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
    ]
    for axis in ("surge", "sway", "heave"):
        for h in base.harmonics:
            if h.axis == axis:
                p += [h.amplitude, h.angular_frequency, h.phase]
    return p + derived_parameters(p) + _options(inst)


def _options(instrument: Gyrocompass) -> list[float]:
    """The instrument parameters the generated function for its kind reads (heyoka
    counts a system's parameters by the highest index used)."""
    used = {"plain": 0, "damped": 6, "full": len(INSTRUMENT_PARAMETERS)}
    return instrument_parameters(instrument)[: used[instrument_kind(instrument)]]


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
    """Acceleration of the suspension point, geographic axes (E, N, Up)."""
    track = gen.track_acceleration(m, phi, v, K, phi_dot, p[_P["speed_rate"]], p[_P["course_rate"]])
    cor = gen.coriolis_acceleration(m, phi, v, K, p[_P["earth_rate"]], p[_P["earth_radius"]])
    flag = p[_P["coriolis"]]
    acc = [track[i] + flag * cor[i] for i in range(3)]
    return _add_given_acceleration(m, t, K, acc, p, layout)


def _add_given_acceleration(
    m: Any, t: Any, K: Any, acc: list[Any], p: Sequence[Any], layout: HarmonicLayout
) -> tuple[Any, Any, Any]:
    """``acc`` plus the constant acceleration and the harmonics of the parameters."""
    sin_k, cos_k = m.sin(K), m.cos(K)
    acc = [acc[i] + p[_P[name]] for i, name in enumerate(("accel_east", "accel_north", "accel_up"))]
    # Ship axes as (geographic index, component): surge along the track, sway to starboard.
    axes = {
        "surge": ((0, sin_k), (1, cos_k)),
        "sway": ((0, cos_k), (1, -sin_k)),
        "heave": ((2, 1.0),),
    }
    k = len(PARAMETERS)
    for axis, count in (("surge", layout.surge), ("sway", layout.sway), ("heave", layout.heave)):
        for _ in range(count):
            value = p[k] * m.sin(p[k + 1] * t + p[k + 2])
            k += 3
            for i, component in axes[axis]:
                acc[i] = acc[i] + value * component
    return acc[0], acc[1], acc[2]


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
    al, be, ald, bed, phi, v_over_r, K = y
    n = len(PARAMETERS) + 3 * (layout.surge + layout.sway + layout.heave)
    derived = p[n : n + len(DERIVED_PARAMETERS)]
    v_dot, K_dot = p[_P["speed_rate"]], p[_P["course_rate"]]
    kin = gen.voyage_kinematics(
        m, phi, v_over_r, K, p[_P["earth_rate"]], v_dot, K_dot, p[_P["follow_latitude"]], *derived
    )
    a = _add_given_acceleration(m, t, K, list(kin[6:9]), p, layout)
    args = (al, be, ald, bed, *kin[:6], *a, p[_P["Je"]], p[_P["H"]], p[_P["ml"]], p[_P["g"]])
    options = p[n + len(DERIVED_PARAMETERS) :]
    acc = gyro_accelerations(m, instrument, args, options)
    return [ald, bed, acc[0], acc[1], kin[9], derived[1], K_dot]


STEADY_STATE = STATE[:4]
STEADY_PARAMETERS = ("Je", "H", "ml", "g", "w0x", "w0y", "w0z", "a0x", "a0y", "a0z")


def is_steady(scenario: Scenario) -> bool:
    """True when the base rates and acceleration stay constant (no legs, no harmonics,
    latitude held): the gyro equations are then autonomous and integrated alone."""
    b = scenario.base
    return not b.legs and not b.harmonics and not b.follow_latitude


def steady_parameters(scenario: Scenario) -> list[float]:
    """Parameter vector of :func:`rhs_steady` (see :data:`STEADY_PARAMETERS`)."""
    kin = base_kinematics(scenario)
    inst = scenario.instrument
    return [
        inst.equatorial_inertia,
        inst.angular_momentum,
        inst.pendulosity,
        scenario.earth.gravity,
        *kin.rates,
        *kin.acceleration,
        *_options(inst),
    ]


def rhs_steady(
    m: Any, t: Any, y: Sequence[Any], p: Sequence[Any], instrument: InstrumentKind = "plain"
) -> list[Any]:
    """Right-hand side for a steadily moving base: constant
    :math:`\\boldsymbol\\omega_0` and :math:`\\mathbf a` as parameters, 4 states."""
    al, be, ald, bed = y
    args = (al, be, ald, bed, *p[4:7], 0.0, 0.0, 0.0, *p[7:10], *p[:4])
    acc = gyro_accelerations(m, instrument, args, p[len(STEADY_PARAMETERS) :])
    return [ald, bed, acc[0], acc[1]]


@dataclass(frozen=True)
class System:
    """Which first-order system a scenario needs: the 4-state steady one or the 7-state
    voyage one with a given harmonic layout.  Hashable, so compiled integrators are
    cached per system shape."""

    steady: bool
    layout: HarmonicLayout = HarmonicLayout()
    instrument: InstrumentKind = "plain"

    @classmethod
    def of(cls, scenario: Scenario) -> System:
        kind = instrument_kind(scenario.instrument)
        if is_steady(scenario):
            return cls(True, instrument=kind)
        return cls(False, HarmonicLayout.of(scenario.base.harmonics), kind)

    @property
    def states(self) -> tuple[str, ...]:
        return STEADY_STATE if self.steady else STATE

    def n_parameters(self, scenario: Scenario) -> int:
        return len(self.parameters(scenario))

    def rhs(self, m: Any, t: Any, y: Sequence[Any], p: Sequence[Any]) -> list[Any]:
        if self.steady:
            return rhs_steady(m, t, y, p, self.instrument)
        return rhs(m, t, y, p, self.layout, self.instrument)

    def initial_state(self, scenario: Scenario) -> list[float]:
        y = initial_state(scenario)
        return y[:4] if self.steady else y

    def parameters(
        self, scenario: Scenario, speed_rate: float = 0.0, course_rate: float = 0.0
    ) -> list[float]:
        if self.steady:
            return steady_parameters(scenario)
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
    layout = HarmonicLayout.of(scenario.base.harmonics)
    phi_dot = p[_P["follow_latitude"]] * v * math.cos(K) / p[_P["earth_radius"]]
    Omega, R = p[_P["earth_rate"]], p[_P["earth_radius"]]
    w = gen.base_rates(math, phi, v, K, Omega, R)
    dw = gen.base_rate_derivatives(
        math, phi, v, K, phi_dot, seg.speed_rate, seg.course_rate, Omega, R
    )
    a = base_acceleration(math, t, phi, v, K, phi_dot, p, layout)
    return BaseKinematics(tuple(w), tuple(dw), tuple(float(x) for x in a))  # type: ignore[arg-type]
