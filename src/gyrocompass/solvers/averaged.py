"""The nutation-averaged (guiding-centre) model: the slow motion of the spin axis.

The full equations are :math:`\\ddot q = f(t, q, \\dot q)` for :math:`q = (\\alpha,
\\beta)`, with a gyroscopic part of size :math:`H/J_e` (the nutation frequency) in
:math:`\\partial f/\\partial\\dot q`.  Their slow manifold :math:`\\dot q = u(t, q)` is
invariant: :math:`f(t, q, u) = D_tu = \\partial_tu + (\\partial_qu)\\,u + \\dots` (the
ship's states move too).  Since :math:`f` is quadratic in :math:`\\dot q`,

.. math::

    f(t, q, \\dot q) = f_0 + B_0\\dot q + Q(\\dot q, \\dot q), \\qquad
    f_0 = f(t, q, 0), \\quad B_0 = \\partial f/\\partial\\dot q\\,|_{\\dot q = 0},

and one step of Newton's method on the invariance equation from the precession rates
:math:`u_a = -B_0^{-1}f_0` (the gyroscopic balance :math:`H\\times` rates = torques)
gives

.. math::

    u = u_a + B_0^{-1}\\left[D_tu_a - f(t, q, u_a)\\right],

exact up to :math:`O(\\epsilon^2)` with :math:`\\epsilon` the ratio of the slow rates
(precession, ship's manoeuvres, harmonics, the deck's oscillations) to the nutation
frequency: the two terms in
the bracket are the equatorial inertia of the precession (:math:`J_e\\ddot q`) and the
quadratic inertia terms, each :math:`O(\\epsilon)` against :math:`u_a`.  The derivatives
are taken symbolically by heyoka from the same right-hand side the exact solver
integrates (:meth:`~gyrocompass.equations.System.rhs`), so the two models share one set
of equations.

The solution of the full equations is the guiding centre :math:`q_c` on this manifold
plus the nutation, :math:`q = q_c + B_0^{-1}(\\dot q - u)` to first order (the nutation
velocity :math:`w = \\dot q - u` turns at the nutation frequency, :math:`\\dot w \\approx
B_0w`, so its displacement is :math:`B_0^{-1}w`).  The model starts from the guiding centre
of the initial state, and where a leg of the voyage begins the base acceleration jumps,
:math:`u` jumps while :math:`(q, \\dot q)` are continuous, so the guiding centre jumps by
:math:`B_0^{-1}(u^+ - u^-)`.
"""

from __future__ import annotations

import cmath
import copy
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cache
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.equations import System
from gyrocompass.equations.system import LIQUID_STATE, HarmonicLayout, instrument_kind
from gyrocompass.model import InputError, Scenario, Segment
from gyrocompass.solvers._grid import output_grid
from gyrocompass.solvers._run import (
    RunEnd,
    interrupted_message,
    run_settings,
    stopped_message,
    trajectory,
)
from gyrocompass.solvers.trajectory import Status, Trajectory

Progress = Callable[[float, float], None]
ModelName = Literal["exact", "averaged"]
MODELS = ("auto", "exact", "averaged")

#: Largest ratio of the base's fastest rate to the nutation frequency for which
#: ``auto`` takes the averaged model: its error is :math:`O(\epsilon^2)` of the slow
#: rates (see docs/voyages.md for the measured table).
MAX_RATE_RATIO = 1e-2

#: Largest growth of the nutation's amplitude over the run, :math:`\sigma_n T` (the
#: nutation pair's growth rate at the start times the duration), for which ``auto``
#: takes the averaged model: ``1e-3`` lets the amplitude grow by 0.1 %.  The averaged
#: model has no nutation, so it cannot show one that grows (a circulatory force, such as
#: damping in tilt without a nutation damper, destabilises it: Kelvin-Tait-Chetaev).
MAX_NUTATION_GROWTH = 1e-3

#: States of the averaged model: the guiding centre's angles and the ship (then the
#: liquid ballistic's imbalance, a slow state, when the instrument has one).
AVERAGED_STATE = ("alpha", "beta", "latitude", "speed_over_radius", "course")


def _states(system: System) -> tuple[str, ...]:
    return (*AVERAGED_STATE, LIQUID_STATE) if system.liquid else AVERAGED_STATE


@dataclass(frozen=True)
class _Expressions:
    """The averaged system as heyoka expressions (see the module notes)."""

    states: list[Any]
    rhs: list[Any]
    rates: list[Any]
    gyroscopic: list[Any]


def _expressions(system: System, n_pars: int) -> _Expressions:
    import heyoka as hy

    slow = hy.make_vars(*_states(system))
    al, be, phi, r, k = slow[:5]
    # heyoka differentiates with respect to variables only: time is a variable until the
    # end, then substituted.
    ad, bd, clock = hy.make_vars("alpha_rate", "beta_rate", "clock")
    p = [hy.par[i] for i in range(n_pars)]
    full = system.rhs(hy, clock, [al, be, ad, bd, phi, r, k, *slow[5:]], p)
    f = [full[2], full[3]]
    # The ship's states and the liquid's imbalance: rates free of the nutation's.
    ship = full[4:]
    rest = {"alpha_rate": hy.expression(0.0), "beta_rate": hy.expression(0.0)}
    f0 = hy.subs(f, rest)
    b0 = hy.subs([hy.diff(fi, v) for fi in f for v in (ad, bd)], rest)
    solve = _solver(b0)
    ua = solve([-f0[0], -f0[1]])
    # One Newton step on the invariance equation (see the module notes); a second one
    # gains a factor eps but costs 4x the run time and 10x the compile time.
    flow = [ua[0], ua[1], *ship, hy.expression(1.0)]
    args = [*slow, clock]
    dua = [hy.sum([hy.diff(ui, a) * fa for a, fa in zip(args, flow, strict=True)]) for ui in ua]
    fa = hy.subs(f, {"alpha_rate": ua[0], "beta_rate": ua[1]})
    corr = solve([dua[0] - fa[0], dua[1] - fa[1]])
    u = [ua[0] + corr[0], ua[1] + corr[1]]
    now = {"clock": hy.time}
    rates, ship, b0 = hy.subs(u, now), hy.subs(ship, now), hy.subs(b0, now)
    return _Expressions(list(slow), [*rates, *ship], rates, b0)


def _voyage_system(scenario: Scenario) -> System:
    """The 7-state voyage system of ``scenario``'s base and instrument (its damping and
    added parts included, and the liquid ballistic's state), which the averaged model
    reduces."""
    layout = HarmonicLayout.of_base(scenario.base)
    inst = scenario.instrument
    return System(
        False, layout, instrument=instrument_kind(inst), liquid=inst.damping.has_ballistic
    )


def _solver(b: list[Any]) -> Callable[[list[Any]], list[Any]]:
    """``x -> B^{-1} x`` for the 2x2 matrix ``b`` (row-major), by Cramer's rule."""
    det = b[0] * b[3] - b[1] * b[2]

    def solve(x: list[Any]) -> list[Any]:
        return [(b[3] * x[0] - b[1] * x[1]) / det, (b[0] * x[1] - b[2] * x[0]) / det]

    return solve


@cache
def _expressions_cached(system: System, n_pars: int) -> _Expressions:
    return _expressions(system, n_pars)


@cache
def _integrator(system: System, tolerance: float, n_pars: int) -> Any:
    """JIT-compile the averaged system (cached per process).  Compact mode: the
    differentiated right-hand side is large, and the default mode's compile time grows
    with it far faster than its run time falls."""
    import heyoka as hy

    ex = _expressions_cached(system, n_pars)
    return hy.taylor_adaptive(
        list(zip(ex.states, ex.rhs, strict=True)),
        [0.0] * len(ex.states),
        pars=[0.0] * n_pars,
        tol=tolerance,
        compact_mode=True,
    )


@cache
def _fields_function(system: System, n_pars: int) -> Any:
    """Compiled (u_alpha, u_beta, B0 row-major) of the averaged state (cached)."""
    import heyoka as hy

    ex = _expressions_cached(system, n_pars)
    return hy.cfunc(ex.rates + ex.gyroscopic, ex.states, compact_mode=True)


class _Fields:
    """Numeric slow rates :math:`u` and gyroscopic matrix :math:`B_0` at one point."""

    def __init__(self, system: System, n_pars: int) -> None:
        self._cf = _fields_function(system, n_pars)

    def __call__(
        self, state: NDArray[np.float64], pars: list[float], t: float
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        out = self._cf(np.asarray(state, dtype=float), pars=np.asarray(pars), time=t)
        return np.asarray(out[:2]), np.asarray(out[2:]).reshape(2, 2)

    def rates(
        self, states: NDArray[np.float64], pars: list[float], t: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """:math:`u` at many points at once: ``states`` is ``(n, 5)`` (``(n, 6)`` with a
        liquid ballistic), the result ``(n, 2)``."""
        n = len(t)
        p = np.repeat(np.asarray(pars, dtype=float)[:, None], n, axis=1)
        out = self._cf(np.ascontiguousarray(states.T), pars=p, time=np.asarray(t, dtype=float))
        return np.asarray(out[:2]).T


@dataclass(frozen=True)
class ModelChoice:
    """Which model a run uses and why.

    Attributes
    ----------
    model
        ``"exact"`` (the full equations, nutation resolved) or ``"averaged"``.
    requested
        What was asked for: ``"auto"``, ``"exact"`` or ``"averaged"``.
    reason
        One sentence: the rule and the numbers it was decided on.
    valid
        Whether the averaged model's validity rule holds for the scenario.
    nutation_angular_frequency
        :math:`\\omega_n = \\sqrt{\\det B_0}` at the start, rad/s.
    fastest_rate
        The base's fastest rate: the largest of the angular frequencies of the harmonics
        and of the deck's roll, pitch and yaw, the turn rates and the precession rate at
        the start, rad/s.
    rate_ratio
        ``fastest_rate / nutation_angular_frequency``; the rule asks for at most
        :data:`MAX_RATE_RATIO`.
    resolves_nutation
        Whether the output step is shorter than half a nutation period (the samples
        would show the nutation, which the averaged model leaves out).
    nutation_growth
        :math:`\\sigma_n`, 1/s: the largest real part of the nutation pair of the
        linearised full equations at the start (:func:`start_nutation_growth`);
        positive grows.
    nutation_grows
        Whether :math:`\\sigma_n T` exceeds :data:`MAX_NUTATION_GROWTH` over the run's
        duration :math:`T` (the averaged model is then invalid).
    """

    model: ModelName
    requested: str
    reason: str
    valid: bool
    nutation_angular_frequency: float
    fastest_rate: float
    rate_ratio: float
    resolves_nutation: bool
    nutation_growth: float
    nutation_grows: bool

    def to_dict(self) -> dict[str, Any]:
        return {
            "model": self.model,
            "requested": self.requested,
            "reason": self.reason,
            "averaged_valid": self.valid,
            "nutation_rad_s": self.nutation_angular_frequency,
            "fastest_base_rate_rad_s": self.fastest_rate,
            "rate_ratio": self.rate_ratio,
            "max_rate_ratio": MAX_RATE_RATIO,
            "output_resolves_nutation": self.resolves_nutation,
            "nutation_growth_1_s": self.nutation_growth,
            "nutation_grows": self.nutation_grows,
            "max_nutation_growth": MAX_NUTATION_GROWTH,
        }


def check_model(model: str) -> str:
    """``model`` if it is one of :data:`MODELS`, else :class:`InputError`."""
    if model not in MODELS:
        raise InputError(f"model must be one of {', '.join(MODELS)}; got {model!r}")
    return model


def choose_model(scenario: Scenario, model: str = "auto") -> ModelChoice:
    """Apply the averaged model's validity rule and pick the model for a run.

    Parameters
    ----------
    scenario
        The problem (its start state gives :math:`\\omega_n` and the precession rate)
        and the run's settings (output step, solver).
    model
        ``"auto"``, ``"exact"`` or ``"averaged"``.  An explicit choice is honoured and
        the rule still reported.

    Raises
    ------
    InputError
        For an unknown ``model``, or ``"averaged"`` with a solver other than
        ``"taylor"`` (the averaged model is built and integrated by heyoka).

    Notes
    -----
    The rule: the base's fastest rate :math:`\\nu` (angular frequencies of the harmonics
    and of the deck's oscillations, turn rates, the precession rate) satisfies
    :math:`\\nu/\\omega_n \\le 10^{-2}`, :math:`\\omega_n` is real
    (:math:`\\det B_0 > 0`: the spin dominates, the nutation is an oscillation), and the
    nutation does not grow over the run: :math:`\\sigma_n T \\le`
    :data:`MAX_NUTATION_GROWTH`, with :math:`\\sigma_n` the nutation pair's growth rate
    at the start (:func:`start_nutation_growth`) and :math:`T` the duration.
    The neglected terms are of relative order :math:`(\\nu/\\omega_n)^2` (measured:
    the error of a forced oscillation is that fraction of its amplitude, see
    docs/voyages.md); the ship's harmonics themselves are followed, not averaged, so the
    slow mode's resonances with them are in the model.  The resonances of the nutation
    with the base (at :math:`\\nu \\approx \\omega_n`, :math:`2\\omega_n`,
    :math:`\\omega_n \\pm \\omega_s`) all lie far above the rule's bound.  ``auto``
    takes the averaged model where the rule holds and the output step does not resolve the
    nutation (samples closer than half a nutation period are asked for to see it).  An
    explicit ``"averaged"`` on an instrument whose nutation grows is honoured (the slow
    motion it computes is still the guiding centre's) and its ``reason`` says that the
    nutation grows and the averaged model cannot show it.
    """
    check_model(model)
    settings = scenario.simulation
    if model == "averaged" and settings.solver != "taylor":
        raise InputError(
            "model 'averaged' is integrated with heyoka: simulation.solver must be taylor; "
            f"got {settings.solver!r}"
        )
    step = settings.step()
    system = _voyage_system(scenario)
    pars = system.parameters(scenario)
    fields = _Fields(system, len(pars))
    y0 = system.initial_state(scenario)
    u, b = fields(_averaged_state(y0), pars, 0.0)
    det = float(np.linalg.det(b))
    w_n = math.sqrt(det) if det > 0.0 else 0.0
    rates = [float(np.hypot(*u))]
    rates += [h.angular_frequency for h in scenario.base.harmonics]
    rates += [o.angular_frequency for o in scenario.base.oscillations]
    rates += [leg.turn_rate for leg in scenario.base.legs if leg.turn_rate is not None]
    nu = max(rates)
    ratio = nu / w_n if w_n > 0.0 else math.inf
    growth = _nutation_growth(system, y0, pars)
    grows = growth * settings.duration > MAX_NUTATION_GROWTH
    valid = ratio <= MAX_RATE_RATIO and not grows
    resolves = w_n > 0.0 and step < math.pi / w_n
    if grows:
        why = (
            f"the nutation grows at {growth:.3g} 1/s (e-fold in {_duration(1.0 / growth)}): "
            "the averaged model cannot follow it"
        )
    elif not valid:
        why = (
            f"the base's fastest rate {nu:.3g} rad/s is not below {MAX_RATE_RATIO:g} of the "
            f"nutation frequency {w_n:.6g} rad/s"
            if w_n > 0.0
            else "the gyroscopic matrix has no oscillating nutation (det B0 <= 0)"
        )
    else:
        why = (
            f"the base's fastest rate {nu:.3g} rad/s is {ratio:.2g} of the nutation "
            f"frequency {w_n:.6g} rad/s (rule: at most {MAX_RATE_RATIO:g})"
        )
    if model == "auto":
        taylor = settings.solver == "taylor"
        chosen: ModelName = "averaged" if valid and not resolves and taylor else "exact"
        if valid and resolves:
            why += f"; but the output step {step:.3g} s resolves the nutation"
        elif valid and not taylor:
            why += f"; but the solver {settings.solver} was asked for (averaged: taylor only)"
        reason = f"auto chose the {chosen} model: {why}"
    else:
        chosen = "averaged" if model == "averaged" else "exact"
        reason = f"{chosen} model as requested; averaged-model rule: {why}"
    return ModelChoice(chosen, model, reason, valid, w_n, nu, ratio, resolves, growth, grows)


def _duration(seconds: float) -> str:
    """A time span in the unit that reads best (s, min or h)."""
    if seconds < 120.0:
        return f"{seconds:.3g} s"
    if seconds < 7200.0:
        return f"{seconds / 60.0:.3g} min"
    return f"{seconds / 3600.0:.3g} h"


def start_nutation_growth(scenario: Scenario) -> float:
    """Growth rate of the nutation of the full equations linearised at the start.

    Parameters
    ----------
    scenario
        The problem; linearised at its initial state, the base frozen at :math:`t = 0`.

    Returns
    -------
    float
        :math:`\\sigma_n = \\max \\operatorname{Re}\\lambda` over the nutation pair
        (the two eigenvalues of largest modulus) of :math:`A = \\partial f/\\partial y`,
        1/s, for :math:`y = (\\alpha, \\beta, \\dot\\alpha, \\dot\\beta)` and the
        liquid ballistic's imbalance if the instrument has one.

    Notes
    -----
    :math:`A` is taken by the complex step, :math:`\\partial f/\\partial y_k =
    \\operatorname{Im} f(y + ih\\,e_k)/h` with :math:`h = 10^{-30}`, on the same
    right-hand side (:meth:`~gyrocompass.equations.System.rhs`) the integrators run: no
    subtraction, so exact to rounding.  Without damping the nutation is neutral
    (:math:`\\sigma_n = 0` to rounding); viscous damping at the gimbal axes makes it
    decay; a circulatory torque, such as damping in tilt
    :math:`Q_\\alpha = -c_t\\sin\\beta`, makes it grow at the rate the slow mode decays
    (the trace of :math:`A` is zero without viscous damping).  At the settle point this
    is :func:`gyrocompass.analysis.steady.modes`' ``nutation_growth``.
    """
    system = _voyage_system(scenario)
    return _nutation_growth(system, system.initial_state(scenario), system.parameters(scenario))


#: Step of the complex-step derivative: far below any change of f, so the first-order
#: term is exact to rounding, and far above the smallest normal number.
_COMPLEX_STEP = 1e-30


def _nutation_growth(system: System, y0: list[float], pars: list[float]) -> float:
    gyro = [0, 1, 2, 3, *([len(system.states) - 1] if system.liquid else [])]
    a = np.empty((len(gyro), len(gyro)))
    for j, k in enumerate(gyro):
        y = [complex(v) for v in y0]
        y[k] += 1j * _COMPLEX_STEP
        f = system.rhs(cmath, 0.0, y, pars)
        a[:, j] = [complex(f[i]).imag / _COMPLEX_STEP for i in gyro]
    lam = sorted(np.linalg.eigvals(a), key=abs, reverse=True)
    return float(max(lam[0].real, lam[1].real))


def _averaged_state(y: list[float] | NDArray[np.float64]) -> NDArray[np.float64]:
    """The averaged model's state (α, β, φ, v/R, K and the liquid's imbalance, if any)
    from the voyage vector."""
    return np.array([y[0], y[1], *y[4:]], dtype=float)


def guiding_centre(
    scenario: Scenario, state: tuple[float, float, float, float] | None = None
) -> tuple[float, float]:
    """The guiding centre :math:`q_c = q - B_0^{-1}(\\dot q - u)` of a full state at the
    start of the voyage.

    Parameters
    ----------
    scenario
        The problem.
    state
        (α, β, α̇, β̇), rad and rad/s; default the scenario's initial state.

    Returns
    -------
    tuple of float
        :math:`(\\alpha_c, \\beta_c)`, rad, to first order in the nutation's amplitude.
    """
    system = _voyage_system(scenario)
    pars = system.parameters(scenario)
    y = system.initial_state(scenario)
    if state is not None:
        y[:4] = list(state)
    fields = _Fields(system, len(pars))
    centre = _centre(fields, np.asarray(y, dtype=float), pars, 0.0)
    return float(centre[0]), float(centre[1])


def _centre(
    fields: _Fields, y: NDArray[np.float64], pars: list[float], t: float
) -> NDArray[np.float64]:
    x = _averaged_state(y)
    u, b = fields(x, pars, t)
    x[:2] -= np.linalg.solve(b, y[2:4] - u)
    return x


def _each_step(ta: Any) -> bool:
    """heyoka's step callback: some Python at every step, so that a signal handler (a
    Ctrl-C's :class:`KeyboardInterrupt`) runs within a step, not when a propagation of
    hours returns; it never stops the run itself."""
    return True


def simulate_averaged(
    scenario: Scenario,
    *,
    duration: float | None = None,
    output_step: float | None = None,
    tolerance: float | None = None,
    progress: Progress | None = None,
    choice: ModelChoice | None = None,
    times: ArrayLike | None = None,
) -> Trajectory:
    """Integrate the nutation-averaged model over the scenario's voyage.

    Parameters
    ----------
    scenario
        Instrument, Earth, base motion, initial state and default settings.
    duration, output_step, tolerance
        Override the scenario's :class:`~gyrocompass.model.SimulationSettings`.
    progress
        Called as ``progress(t, t_end)`` after each leg of the voyage.
    choice
        How the model was chosen (default: requested explicitly).
    times
        Sample at these times instead of every output step (as
        :func:`~gyrocompass.solvers.simulate`).

    Returns
    -------
    Trajectory
        The guiding centre's angles (``alpha``, ``beta``) and its rates (``alpha_rate``,
        ``beta_rate`` = :math:`u`), with ``model = "averaged"``.  The guiding centre
        differs from the mean of the exact angles over one nutation period by the
        neglected :math:`O(\\epsilon^2)` terms; the nutation itself is left out.

    Notes
    -----
    See the module notes: the start is the guiding centre of the initial state, and
    the guiding centre jumps by :math:`B_0^{-1}(u^+ - u^-)` where a leg begins.
    """
    settings = run_settings(
        scenario, duration=duration, output_step=output_step, solver="taylor", tolerance=tolerance
    )
    scenario = replace(scenario, simulation=settings)
    if choice is None:
        choice = choose_model(scenario, "averaged")
    grid = output_grid(settings, times)
    system = _voyage_system(scenario)
    n_pars = system.n_parameters(scenario)
    start = time.perf_counter()
    ta = copy.deepcopy(_integrator(system, settings.tolerance, n_pars))
    fields = _Fields(system, n_pars)
    setup = time.perf_counter() - start
    plan = [
        (seg, system.parameters(scenario, seg.speed_rate, seg.course_rate))
        for seg in scenario.base.segments(settings.duration)
    ]
    y0 = np.asarray(system.initial_state(scenario))
    legs = _Legs(ta, fields, grid, progress, settings.duration)
    end = legs.run(y0, plan)
    n_slow = len(_states(system))
    data = np.concatenate(legs.chunks) if legs.chunks else np.empty((0, n_slow + 2))
    t = np.asarray(grid[: len(data)], dtype=np.float64)
    t_reached = float(ta.time) if math.isfinite(ta.time) else (float(t[-1]) if len(t) else 0.0)
    return trajectory(
        t,
        _trajectory_columns(data, n_slow, scenario.earth.radius, system.liquid),
        None,
        scenario=scenario,
        solver="taylor",
        tolerance=settings.tolerance,
        steps=legs.steps,
        wall_time=end.wall_time,
        setup_time=setup,
        status=end.status,
        message=stopped_message(end.status, end.message, t_reached, settings.duration),
        t_reached=t_reached,
        model="averaged",
        model_reason=choice.reason,
    )


class _Legs:
    """The averaged model's integration, leg by leg of the voyage; the samples and the
    step count so far are kept when it stops."""

    def __init__(
        self,
        ta: Any,
        fields: _Fields,
        grid: NDArray[np.float64],
        progress: Progress | None,
        t_end: float,
    ) -> None:
        self.ta, self.fields, self.grid = ta, fields, grid
        self.progress, self.t_end = progress, t_end
        self.chunks: list[NDArray[np.float64]] = []
        self.steps = 0

    def run(self, y0: NDArray[np.float64], plan: list[tuple[Segment, list[float]]]) -> RunEnd:
        """Integrate from the guiding centre of the full state ``y0``; a
        ``KeyboardInterrupt`` or a failure of the integrator ends the run."""
        status: Status = "completed"
        message = "completed"
        start = time.perf_counter()
        try:
            self._legs(y0, plan)
        except KeyboardInterrupt:
            status, message = "interrupted", interrupted_message(None)
        except _AveragedError as exc:
            status, message = "failed", str(exc)
        return RunEnd(status, message, time.perf_counter() - start)

    def _legs(self, y0: NDArray[np.float64], plan: list[tuple[Segment, list[float]]]) -> None:
        ta, fields, grid = self.ta, self.fields, self.grid
        ta.time = 0.0
        ta.state[:] = _centre(fields, y0, plan[0][1], 0.0)
        previous = plan[0][1]
        for k, (seg, pars) in enumerate(plan):
            if k:  # the base acceleration jumps: so does the guiding centre
                x = np.array(ta.state)
                u_before, _ = fields(x, previous, seg.start)
                u_after, b = fields(x, pars, seg.start)
                ta.state[0:2] = x[:2] + np.linalg.solve(b, u_after - u_before)
            ta.pars[:] = pars
            previous = pars
            last = k == len(plan) - 1
            pts = grid[(grid >= seg.start) & ((grid <= seg.end) if last else (grid < seg.end))]
            if len(pts):
                if pts[0] > ta.time:
                    self._count(ta.propagate_until(float(pts[0]), callback=_each_step))
                res = ta.propagate_grid(pts, callback=_each_step)
                self._count(res)
                out = np.asarray(res[-1])
                self.chunks.append(np.column_stack([out, fields.rates(out, pars, pts)]))
            self._count(ta.propagate_until(seg.end, callback=_each_step))
            if self.progress is not None:
                self.progress(float(ta.time), self.t_end)

    def _count(self, res: Any) -> None:
        """Count a propagation's steps; fail unless it reached its time."""
        self.steps += int(res[3])
        _check(res[0], self.ta)


def _trajectory_columns(
    data: NDArray[np.float64], n_slow: int, radius: float, liquid: bool
) -> NDArray[np.float64]:
    """The output columns (those of :func:`~gyrocompass.solvers.simulate`) of the
    averaged states ``data`` followed by the slow rates :math:`u`."""
    columns = [data[:, 0], data[:, 1], data[:, n_slow], data[:, n_slow + 1]]
    columns += [data[:, 2], data[:, 3] * radius, data[:, 4]]
    if liquid:
        columns.append(data[:, 5])
    return np.column_stack(columns)


def _check(outcome: Any, ta: Any) -> None:
    import heyoka as hy

    if outcome != hy.taylor_outcome.time_limit:
        raise _AveragedError(f"heyoka stopped with outcome {outcome} at t = {ta.time:.9g} s")


class _AveragedError(RuntimeError):
    pass
