"""The nutation-averaged model's system: the slow rates on the invariant manifold.

:mod:`gyrocompass.solvers.averaged` explains the model; here it is built as heyoka
expressions from the voyage system (:func:`voyage_system`), compiled once per system
shape (:func:`integrator`, :class:`Fields`), and used to find the guiding centre of a
full state (:func:`guiding_centre`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass.equations import System
from gyrocompass.equations.system import LIQUID_STATE, HarmonicLayout, instrument_kind
from gyrocompass.model import Scenario

#: States of the averaged model: the guiding centre's angles and the ship (then the
#: liquid ballistic's imbalance, a slow state, when the instrument has one).
AVERAGED_STATE = ("alpha", "beta", "latitude", "speed_over_radius", "course")


def averaged_states(system: System) -> tuple[str, ...]:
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

    slow = hy.make_vars(*averaged_states(system))
    al, be, phi, r, k = slow[:5]
    # heyoka differentiates with respect to variables only: time is a variable until the
    # end, then substituted.
    ad, bd, clock = hy.make_vars("alpha_rate", "beta_rate", "clock")
    p = [hy.par[i] for i in range(n_pars)]
    full = system.rhs(hy, clock, [al, be, ad, bd, phi, r, k, *slow[5:]], p)
    # The ship's states and the liquid's imbalance: rates free of the nutation's.
    ship = full[4:]
    u, _, b0 = _slow_manifold(hy, full[2:4], [*slow, clock], [*ship, hy.expression(1.0)])
    now = {"clock": hy.time}
    rates, ship, b0 = hy.subs(u, now), hy.subs(ship, now), hy.subs(b0, now)
    return _Expressions(list(slow), [*rates, *ship], rates, b0)


def _slow_manifold(
    hy: Any, f: list[Any], args: list[Any], rest_of_flow: list[Any]
) -> tuple[list[Any], list[Any], list[Any]]:
    """The slow rates :math:`u` (one Newton step), the precession rates :math:`u_a` and
    :math:`B_0` (row-major) of the accelerations ``f`` of (α, β), which are functions of
    the variables ``alpha_rate``, ``beta_rate`` and of ``args`` (α, β first, then the
    other slow states and the clock), ``rest_of_flow`` the rates of ``args[2:]``."""
    rest = {"alpha_rate": hy.expression(0.0), "beta_rate": hy.expression(0.0)}
    ad, bd = hy.make_vars("alpha_rate", "beta_rate")
    f0 = hy.subs(f, rest)
    b0 = hy.subs([hy.diff(fi, v) for fi in f for v in (ad, bd)], rest)
    solve = _solver(b0)
    ua = solve([-f0[0], -f0[1]])
    # One Newton step on the invariance equation (see the module notes); a second one
    # gains a factor eps but costs 4x the run time and 10x the compile time.
    flow = [ua[0], ua[1], *rest_of_flow]
    dua = [hy.sum([hy.diff(ui, a) * fa for a, fa in zip(args, flow, strict=True)]) for ui in ua]
    fa = hy.subs(f, {"alpha_rate": ua[0], "beta_rate": ua[1]})
    corr = solve([dua[0] - fa[0], dua[1] - fa[1]])
    return [ua[0] + corr[0], ua[1] + corr[1]], ua, b0


def periodic_slow_rates(
    system: System, m: Any, t: Any, q: Sequence[Any], p: Sequence[Any], *, corrected: bool = True
) -> list[Any]:
    r"""The averaged model of the 4-state periodic system ``system`` (a steady ship on a
    periodically moving base): :math:`\dot q = u(t, q)` for :math:`q = (\alpha,
    \beta)`, as heyoka expressions of the variables ``q``, time ``t`` and parameters
    ``p``, in the signature of :meth:`~gyrocompass.equations.System.rhs` (``m`` is
    heyoka).  ``corrected``: :math:`u` with its Newton step (the model's own); else the
    precession rates :math:`u_a = -B_0^{-1}f_0` alone (the limit :math:`J_e \to 0`)."""
    ad, bd, clock = m.make_vars("alpha_rate", "beta_rate", "clock")
    f = system.rhs(m, clock, [q[0], q[1], ad, bd], list(p))[2:4]
    u, ua, _ = _slow_manifold(m, f, [q[0], q[1], clock], [m.expression(1.0)])
    return list(m.subs(u if corrected else ua, {"clock": t}))


def voyage_system(scenario: Scenario) -> System:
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
def integrator(system: System, tolerance: float, n_pars: int) -> Any:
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


class Fields:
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


def averaged_state(y: list[float] | NDArray[np.float64]) -> NDArray[np.float64]:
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
    system = voyage_system(scenario)
    pars = system.parameters(scenario)
    y = system.initial_state(scenario)
    if state is not None:
        y[:4] = list(state)
    fields = Fields(system, len(pars))
    centre = centre_of(fields, np.asarray(y, dtype=float), pars, 0.0)
    return float(centre[0]), float(centre[1])


def centre_of(
    fields: Fields, y: NDArray[np.float64], pars: list[float], t: float
) -> NDArray[np.float64]:
    x = averaged_state(y)
    u, b = fields(x, pars, t)
    x[:2] -= np.linalg.solve(b, y[2:4] - u)
    return x
