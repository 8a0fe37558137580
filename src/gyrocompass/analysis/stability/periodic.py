r"""The gyrocompass on a periodically moving base, as a periodic system.

An :class:`~gyrocompass.analysis.stability.excitation.Excitation` (one harmonic of the
base, :mod:`gyrocompass.analysis.stability.excitation`) added to a ship on a steady
course and speed makes the equations of motion of :func:`~gyrocompass.simulate` periodic
with :math:`T = 2\pi/\nu` (the 4-state periodic system of
:mod:`gyrocompass.equations.system`).  This module builds that system, the linear
periodic system about the quiet base's rest point (:func:`linear_periodic_system`) and
the Floquet analysis of the exact equations (:meth:`PeriodicSystem.floquet`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.stability.excitation import (
    EXCITATION_AXES,
    LINEAR_AXES,
    MAX_MULTIPLE,
    Excitation,
    ExcitationAxis,
    _check_steady_ship,
    base_period,
    excited,
    quiet,
    rest_point,
)
from gyrocompass.analysis.stability.monodromy import (
    Continuation,
    FloquetResult,
    Shooting,
    VariationalFlow,
    continue_orbits,
    floquet_of,
    shoot,
)
from gyrocompass.analysis.steady.linearise import Dual, DualMath, refuse_liquid
from gyrocompass.equations import System
from gyrocompass.model import InputError, Scenario

__all__ = [
    "EXCITATION_AXES",
    "LINEAR_AXES",
    "MAX_MULTIPLE",
    "SEPARATION",
    "TOLERANCE",
    "Excitation",
    "ExcitationAxis",
    "LinearPeriodicSystem",
    "PeriodicMotion",
    "PeriodicMotions",
    "PeriodicSystem",
    "base_period",
    "excited",
    "linear_periodic_system",
    "periodic_motions",
    "quiet",
    "rest_point",
]

# The Floquet integrations' tolerance: the multipliers' error is a few hundred times it
# over one period (see FloquetResult.margin), far below the growth the chart resolves.
TOLERANCE = 1e-15
# Slow excitations: the nutation is kept this many times faster than the excitation
# and the north-seeking mode when the equatorial inertia is scaled up (slow_floquet's
# finest scale k).  On the paper's example at the centre of the principal slow tongue
# (1 m/s²) the quadratic extrapolation from k, 2k, 4k at 500 lies 1.6e-9 (heave),
# 1.5e-11 (sway) and 2.2e-10 1/s (surge) from a cubic one through scales 4 times finer,
# within its stated errors 3.8e-8, 3.2e-9 and 7.0e-10; the linear one from k, 2k at
# 1000, with twice the steps, lay 9.1e-9, 8.0e-10 and 2.5e-10 from it.
SEPARATION = 500.0
# The continuation in amplitude takes some 100-700 integrations over a period: it is
# tried where one takes at most this many Taylor steps (a few seconds in all; a slow
# excitation's period takes 16 400, and its continuation would take minutes a point).
CONTINUATION_STEPS = 2000


@dataclass(frozen=True)
class PeriodicSystem:
    """The exact equations of motion of a scenario on a periodic base, ready to integrate.

    Attributes
    ----------
    scenario
        The scenario, with the base motion analysed.
    excitation
        The one excitation shaking the base (:meth:`of`), or None for the scenario's own
        harmonics and oscillations (:meth:`of_base`).
    system
        The 4-state periodic system (:class:`~gyrocompass.equations.System`).
    parameters
        Its parameter vector.
    rest
        The quiet base's rest point (the start of the search for the periodic motion).
    period
        :math:`T`, s: the base motion's period.
    fastest
        The largest angular frequency of the excitations, rad/s.
    """

    scenario: Scenario
    excitation: Excitation | None
    system: System
    parameters: tuple[float, ...]
    rest: tuple[float, float, float, float]
    period: float
    fastest: float

    @classmethod
    def of(cls, scenario: Scenario, excitation: Excitation) -> PeriodicSystem:
        """``scenario``'s ship shaken by ``excitation`` alone (see :func:`excited`)."""
        sc = excited(scenario, excitation)
        nu = excitation.angular_frequency
        return cls._build(sc, excitation, excitation.period, nu)

    @classmethod
    def of_base(cls, scenario: Scenario) -> PeriodicSystem:
        """``scenario`` shaken by its own harmonics and deck oscillations (any number of
        them), periodic with their common period (:func:`base_period`)."""
        base = scenario.base
        _check_steady_ship(base)
        period = base_period(base)
        shortest = min([h.period for h in base.harmonics] + [o.period for o in base.oscillations])
        return cls._build(scenario, None, period, 2.0 * math.pi / shortest)

    @classmethod
    def _build(
        cls, sc: Scenario, excitation: Excitation | None, period: float, fastest: float
    ) -> PeriodicSystem:
        refuse_liquid(sc, "the Floquet analysis")
        # The harmonics' directions as parameters: one compiled variational system for
        # surge, sway and heave (a compilation takes seconds; loading it, a tenth).
        system = System.of(sc, directed=True)
        assert system.periodic  # a steady ship with at least one harmonic or oscillation
        rest = rest_point(sc)
        r = (float(rest[0]), float(rest[1]), 0.0, 0.0)
        return cls(sc, excitation, system, tuple(system.parameters(sc)), r, period, fastest)

    @property
    def axis(self) -> ExcitationAxis:
        """The axis of the one excitation (:meth:`of`)."""
        if self.excitation is None:
            raise InputError("the scenario's own base motion has no single excitation axis")
        return self.excitation.axis

    def with_excitation(self, excitation: Excitation) -> PeriodicSystem:
        """The same scenario shaken by another excitation along the same axis (the rest
        point, which does not depend on it, is kept)."""
        if excitation.axis != self.axis:
            raise InputError(f"excitation.axis must stay {self.axis!r}; got {excitation.axis!r}")
        sc = excited(self.scenario, excitation)
        return replace(
            self,
            scenario=sc,
            excitation=excitation,
            parameters=tuple(self.system.parameters(sc)),
            period=excitation.period,
            fastest=excitation.angular_frequency,
        )

    def silent(self) -> PeriodicSystem:
        """The same system with every amplitude zero: the quiet base, same layout."""
        base = self.scenario.base
        sc = replace(
            self.scenario,
            base=replace(
                base,
                harmonics=tuple(replace(h, amplitude=0.0) for h in base.harmonics),
                oscillations=tuple(replace(o, amplitude=0.0) for o in base.oscillations),
            ),
        )
        ex = None if self.excitation is None else replace(self.excitation, amplitude=0.0)
        return replace(
            self, scenario=sc, excitation=ex, parameters=tuple(self.system.parameters(sc))
        )

    def mode_frequencies(self) -> tuple[float, float]:
        """:math:`(\\omega_n, \\omega_s)` of the quiet base: the largest and smallest
        imaginary parts of the state matrix's eigenvalues at the rest point (the split of
        :func:`~gyrocompass.analysis.steady.modes`; :math:`\\omega_s = 0` on a laboratory base)."""
        _, a0 = self.silent().jacobian(0.0, np.array(self.rest))
        lam = np.linalg.eigvals(a0)
        lam = lam[np.argsort(-np.abs(lam))]
        return float(abs(lam[0].imag)), float(abs(lam[2].imag))

    def inertia_scale(self, w_n: float, w_s: float, separation: float = SEPARATION) -> float:
        """:math:`k = \\omega_n/(\\text{separation}\\cdot\\max(\\nu, \\omega_s))` of
        the scaled-inertia analysis (:mod:`~gyrocompass.analysis.stability.slow`),
        :math:`\\nu` the fastest excitation."""
        return w_n / (separation * max(self.fastest, w_s))

    def floquet(
        self, flow: VariationalFlow, start: Sequence[float] | NDArray[np.float64] | None = None
    ) -> FloquetResult:
        """Floquet analysis about the periodic motion (see :func:`floquet`): damped Newton
        shooting from ``start`` (default: the quiet base's rest point), and where that
        does not converge, the first periodic motion that continuation in amplitude from
        the quiet base meets (:meth:`periodic_motions`); "no periodic motion", with the
        reason, where neither finds one."""
        first = self.rest if start is None else tuple(float(x) for x in start)
        sh = shoot(flow, self.parameters, self.period, first)
        direct = self._analysis(sh, flow)
        if direct.converged:
            return direct
        if sh.steps > CONTINUATION_STEPS:
            return replace(
                direct,
                reason=f"{direct.reason}; continuation in amplitude not tried: one period "
                f"takes {sh.steps} Taylor steps (more than {CONTINUATION_STEPS})",
            )
        found = self._continued(flow)
        if found.solutions:
            return self._analysis(found.solutions[0], flow)
        return replace(direct, reason=f"{direct.reason}; {_continuation_text(found)}")

    def periodic_motions(self, flow: VariationalFlow) -> PeriodicMotions:
        """Every periodic motion found: Newton shooting from the rest point, and
        pseudo-arclength continuation in the excitation's amplitude from the quiet base
        (through its turning points, to twice the amplitude), each with its Floquet
        analysis (:class:`PeriodicMotions`)."""
        sh = shoot(flow, self.parameters, self.period, self.rest)
        direct = self._analysis(sh, flow)
        found = self._continued(flow)
        shootings = list(found.solutions)
        if sh.converged:
            # The same motion twice: keep the closer shooting (the orbit's rounding moves a
            # combination tongue's exponent by up to 1 %).
            same = [
                k
                for k, o in enumerate(shootings)
                if np.max(np.abs(sh.start - o.start)) <= 1e-6 * max(1.0, np.max(np.abs(o.start)))
            ]
            if not same:
                shootings.append(sh)
            elif sh.residual < shootings[same[0]].residual:
                shootings[same[0]] = sh
        motions = sorted(
            (self._motion(self._analysis(o, flow)) for o in shootings),
            key=lambda m: max(m.alpha_amplitude, m.beta_amplitude),
        )
        reason = "" if motions else f"{direct.reason}; {_continuation_text(found)}"
        return PeriodicMotions(tuple(motions), direct, found, reason)

    def _analysis(self, sh: Shooting, flow: VariationalFlow) -> FloquetResult:
        inst = self.scenario.instrument
        conservative = not (inst.damping.active or inst.parts.friction)
        # The nutation's H/J_e sets the rates' natural size (that of the scaled J_e too).
        w_n = self.parameters[1] / self.parameters[0]
        return floquet_of(
            sh, self.period, flow.tolerance, conservative=conservative, scale=(1.0, 1.0, w_n, w_n)
        )

    def _continued(self, flow: VariationalFlow) -> Continuation:
        nu = 2.0 * math.pi / self.period
        half = 0.5 * self.period

        def mirror(y: NDArray[np.float64]) -> NDArray[np.float64]:
            # The motion under -A sin(nu t), half a period on, is one under A sin(nu t).
            return flow(y, 0.0, half, self._scaled_parameters(-1.0))[0]

        return continue_orbits(
            flow,
            self._scaled_parameters,
            self.period,
            self.rest,
            (1.0, 1.0, nu, nu),
            mirror=mirror if self.excitation is not None else None,
        )

    def _scaled_parameters(self, s: float) -> tuple[float, ...]:
        """The parameters with every amplitude of the base motion multiplied by ``s``."""
        base = self.scenario.base
        sc = replace(
            self.scenario,
            base=replace(
                base,
                harmonics=tuple(replace(h, amplitude=s * h.amplitude) for h in base.harmonics),
                oscillations=tuple(
                    replace(o, amplitude=s * o.amplitude) for o in base.oscillations
                ),
            ),
        )
        return tuple(self.system.parameters(sc))

    def _motion(self, res: FloquetResult) -> PeriodicMotion:
        nu = 2.0 * math.pi / self.period
        d = res.orbit_start - np.array(self.rest)
        return PeriodicMotion(
            res, float(math.hypot(d[0], d[2] / nu)), float(math.hypot(d[1], d[3] / nu))
        )

    def flow(self, tolerance: float = TOLERANCE) -> VariationalFlow:
        """The compiled variational flow (one per system shape, tolerance and process; the
        linear axes share their shape)."""
        return VariationalFlow(
            self.system.rhs, 4, len(self.parameters), tolerance, ("gyrocompass", self.system)
        )

    def jacobian(
        self, t: float, y: Sequence[float] | NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """:math:`f(t, y)` and :math:`\\partial f/\\partial y` (exact, forward-mode AD)."""
        eye = np.eye(4)
        yd = [Dual(y[i], eye[i].copy()) for i in range(4)]
        out = self.system.rhs(DualMath, t, yd, list(self.parameters))
        f = np.array([o.value if isinstance(o, Dual) else float(o) for o in out])
        jac = np.array([o.grad if isinstance(o, Dual) else np.zeros(4) for o in out])
        return f, jac


@dataclass(frozen=True)
class LinearPeriodicSystem:
    r"""The equations of motion linearised about the quiet base's rest point :math:`y^*`:

    .. math::

        \dot{\delta y} = \big(A_0 + A_1(t)\big)\,\delta y + b(t), \qquad
        A_1(t) = \sum_{k \ge 1} C_k\cos k\nu t + S_k\sin k\nu t,\quad
        b(t) = \sum_{k \ge 1} c_k\cos k\nu t + s_k\sin k\nu t,

    with :math:`A_0` the state matrix of the quiet base (that of
    :func:`~gyrocompass.analysis.steady.modes`), :math:`A_1` the parametric excitation and
    :math:`b = f(t, y^*)` the direct forcing.  Coefficients are the exact Fourier
    coefficients of the Jacobian sampled over one period (``harmonics`` of them; the
    excitation of amplitude :math:`A` enters :math:`A_1` at order :math:`A^k` in the
    :math:`k`-th harmonic, so a few suffice).

    Attributes
    ----------
    state_matrix
        :math:`A_0` (4×4), state :math:`(\alpha, \beta, \dot\alpha, \dot\beta)`.
    cos, sin
        :math:`C_k, S_k`, shape (harmonics, 4, 4), :math:`k = 1, 2, \dots`.
    forcing_cos, forcing_sin
        :math:`c_k, s_k`, shape (harmonics, 4).
    mean_matrix, mean_forcing
        The period-mean of :math:`A(t) - A_0` and of :math:`b(t)` (second order in the
        amplitude: a deck oscillation's :math:`\sin^2`, for instance).
    rest
        :math:`y^*`.
    angular_frequency, period
        :math:`\nu` (rad/s) and :math:`T`.
    excitation
        What shakes the base.
    """

    state_matrix: NDArray[np.float64]
    cos: NDArray[np.float64]
    sin: NDArray[np.float64]
    forcing_cos: NDArray[np.float64]
    forcing_sin: NDArray[np.float64]
    mean_matrix: NDArray[np.float64]
    mean_forcing: NDArray[np.float64]
    rest: NDArray[np.float64]
    angular_frequency: float
    period: float
    excitation: Excitation

    def matrix(self, t: float) -> NDArray[np.float64]:
        """:math:`A_0 + \\bar A_1 + A_1(t)` from the stored harmonics."""
        k = np.arange(1, len(self.cos) + 1)[:, None, None]
        phase = k * self.angular_frequency * t
        return (
            self.state_matrix
            + self.mean_matrix
            + np.sum(self.cos * np.cos(phase) + self.sin * np.sin(phase), axis=0)
        )


def periodic_motions(
    scenario: Scenario, excitation: Excitation, *, tolerance: float = TOLERANCE
) -> PeriodicMotions:
    """Every periodic motion of ``scenario``'s ship shaken by ``excitation`` that Newton
    shooting from the rest point and continuation in amplitude from the quiet base find,
    each with its Floquet analysis (:meth:`PeriodicSystem.periodic_motions`)."""
    ps = PeriodicSystem.of(scenario, excitation)
    return ps.periodic_motions(ps.flow(tolerance))


def linear_periodic_system(
    scenario: Scenario, excitation: Excitation, *, harmonics: int = 4, samples: int = 64
) -> LinearPeriodicSystem:
    """The linear periodic system about the quiet base's rest point (see
    :class:`LinearPeriodicSystem`), from the same equations as :func:`~gyrocompass.simulate`.

    ``samples`` points per period feed the discrete Fourier transform: exact for the
    harmonics below ``samples/2`` of a band-limited :math:`A(t)`, and the higher ones
    (powers of the amplitude) alias at order :math:`A^{samples/2}`.
    """
    if harmonics < 1 or samples < 2 * harmonics + 2:
        raise InputError(
            f"harmonics must be >= 1 and samples >= 2*harmonics + 2; got {harmonics}, {samples}"
        )
    ps = PeriodicSystem.of(scenario, excitation)
    quiet_ps = PeriodicSystem.of(scenario, replace(excitation, amplitude=0.0))
    rest = np.array(ps.rest)
    f0, a0 = quiet_ps.jacobian(0.0, rest)
    t = np.arange(samples) * excitation.period / samples
    jac = np.empty((samples, 4, 4))
    force = np.empty((samples, 4))
    for i, ti in enumerate(t):
        f, a = ps.jacobian(float(ti), rest)
        jac[i], force[i] = a - a0, f - f0
    cj, cf = np.fft.rfft(jac, axis=0) / samples, np.fft.rfft(force, axis=0) / samples
    return LinearPeriodicSystem(
        state_matrix=a0,
        cos=2.0 * cj[1 : harmonics + 1].real,
        sin=-2.0 * cj[1 : harmonics + 1].imag,
        forcing_cos=2.0 * cf[1 : harmonics + 1].real,
        forcing_sin=-2.0 * cf[1 : harmonics + 1].imag,
        mean_matrix=cj[0].real,
        mean_forcing=cf[0].real + f0,
        rest=rest,
        angular_frequency=excitation.angular_frequency,
        period=excitation.period,
        excitation=excitation,
    )


@dataclass(frozen=True)
class PeriodicMotion:
    """One periodic motion on the shaken base, with its Floquet analysis.

    Attributes
    ----------
    floquet
        Its multipliers, exponents and verdict (:attr:`FloquetResult.orbit_start` is the
        motion's state at :math:`t = 0`).
    alpha_amplitude, beta_amplitude
        The size of its response, rad: :math:`\\sqrt{\\Delta q^2 + (\\Delta\\dot q/\\nu)^2}`
        of its start about the rest point (the amplitude of a harmonic response).
    """

    floquet: FloquetResult
    alpha_amplitude: float
    beta_amplitude: float

    @property
    def verdict(self) -> str:
        return self.floquet.verdict

    def to_dict(self) -> dict[str, Any]:
        res = self.floquet
        return {
            "verdict": res.verdict,
            "alpha_amplitude_rad": self.alpha_amplitude,
            "beta_amplitude_rad": self.beta_amplitude,
            "largest_exponent_1_s": res.largest_exponent,
            "spectral_radius": res.spectral_radius,
            "margin": res.margin,
            "multiplier_moduli": [float(abs(z)) for z in res.multipliers],
            "orbit_start": [float(x) for x in res.orbit_start],
            "orbit_residual": res.orbit_residual,
        }


@dataclass(frozen=True)
class PeriodicMotions:
    """Every periodic motion found at one excitation (:meth:`PeriodicSystem.periodic_motions`).

    Attributes
    ----------
    motions
        The periodic motions, smallest response first.
    from_rest
        Damped Newton shooting from the quiet base's rest point (converged or not).
    continuation
        The continuation in amplitude from the quiet base: the motions it met, how far
        it got, its turning points and why it stopped.
    reason
        Why there is no periodic motion (empty when there is one).
    """

    motions: tuple[PeriodicMotion, ...]
    from_rest: FloquetResult
    continuation: Continuation
    reason: str

    @property
    def verdict(self) -> str:
        """``"stable"`` or ``"unstable"`` when every motion found says so,
        ``"stable and unstable periodic motions coexist"``, or ``"no periodic motion"``."""
        verdicts = {m.verdict for m in self.motions}
        if not verdicts:
            return "no periodic motion"
        if len(verdicts) == 1:
            return verdicts.pop()
        return "stable and unstable periodic motions coexist"

    def to_dict(self) -> dict[str, Any]:
        c = self.continuation
        return {
            "verdict": self.verdict,
            "motions": [m.to_dict() for m in self.motions],
            "newton_from_rest": {
                "converged": self.from_rest.converged,
                "iterations": self.from_rest.iterations,
                "residual": self.from_rest.orbit_residual,
            },
            "continuation": {
                "reached_amplitude_fraction": c.reached,
                "turning_points_amplitude_fraction": list(c.turning_points),
                "steps": c.steps,
                "integrations": c.integrations,
                "stopped": c.stopped,
            },
            "reason": self.reason or None,
        }


def _continuation_text(c: Continuation) -> str:
    turns = (
        f", turning at {', '.join(f'{s:.4g}' for s in c.turning_points)} of it"
        if c.turning_points
        else ""
    )
    return (
        f"continuation in amplitude from the quiet base reached {c.reached:.4g} times the "
        f"amplitude in {c.steps} steps{turns} without a converged periodic motion at it "
        f"({c.stopped})"
    )
