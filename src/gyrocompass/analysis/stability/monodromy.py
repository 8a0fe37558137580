r"""Floquet analysis of a time-periodic system: monodromy, multipliers, exponents, verdict.

For :math:`\dot y = f(t, y)` with :math:`f(t + T, y) = f(t, y)` and a periodic solution
:math:`y_p(t + T) = y_p(t)`, a small disturbance obeys the variational equations

.. math::

    \dot\Phi = \frac{\partial f}{\partial y}(t, y_p(t))\,\Phi, \qquad \Phi(0) = I,

and the monodromy matrix :math:`M = \Phi(T)` maps it over one period.  Its eigenvalues,
the Floquet multipliers :math:`\mu_k`, decide stability: a disturbance grows when some
:math:`|\mu_k| > 1`, at the characteristic exponent :math:`\lambda = \ln|\mu|/T`.

The variational equations are heyoka's (``var_ode_sys``, first order in the initial
state), built from the same right-hand side text as the system itself, so the Jacobian
is exact and no finite difference enters.  The periodic solution is found by damped Newton
shooting on :math:`y(T; y_0) - y_0 = 0` (:func:`shoot`), whose Jacobian :math:`M - I` the
same integration provides; a least-squares step handles the neutral directions
(:math:`\mu = 1`, e.g. the free azimuth of a laboratory base).  Where Newton's method
from the first guess does not converge (next to a direct resonance, where the periodic
motion is far from the rest point or several coexist), :func:`continue_orbits` follows
the periodic motions by pseudo-arclength continuation in a parameter (the excitation's
amplitude), through turning points, and returns every one found at the target.
"""

from __future__ import annotations

import copy
import math
import threading
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import eig

from gyrocompass.model import InputError

Rhs = Callable[[Any, Any, Sequence[Any], Sequence[Any]], list[Any]]

# Newton shooting for the periodic solution: at most this many Newton steps, stopping
# when the return map misses the start by less than this, relative to the state's size.
# (Damped Newton from the rest point converges in 2-4 steps away from a direct resonance;
# next to it, where continuation is needed, its corrector takes 2-5 per arclength step.)
MAX_SHOOTING = 30
SHOOTING_TOLERANCE = 1e-13
# A miss this many times SHOOTING_TOLERANCE, where the Newton steps stop reducing it, is
# the rounding of the return map (a slow direction, mu ~ 1, keeps it above the tolerance).
ROUNDING_FACTOR = 1e3
# Newton steps after the tolerance is met, while each halves the miss, unless the miss
# is already below POLISHED (relative): the rounding of the angles (the rates, ~1 rad/s
# next to the direct resonance, round at 1e-16).
POLISH = 3
POLISHED = 2e-17
# Halvings of a Newton step that does not reduce the miss before the shooting gives up.
MAX_HALVINGS = 8
# Singular values of M - I below this fraction of the largest are neutral directions.
NEUTRAL_RCOND = 1e-10


@dataclass(frozen=True)
class FloquetResult:
    r"""Multipliers and verdict of one periodic system.

    Attributes
    ----------
    monodromy
        :math:`M = \Phi(T)`.
    multipliers
        Eigenvalues :math:`\mu_k` of :math:`M`, largest modulus first.
    exponents
        :math:`\ln|\mu_k|/T`, 1/s, in the same order.
    largest_exponent
        :math:`\lambda_{max} = \ln\rho/T`, :math:`\rho = \max|\mu_k|`.
    spectral_radius
        :math:`\rho`.
    margin
        How far above 1 the spectral radius must be to count as growth, given the
        integration error (see :func:`classify`).
    determinant_error
        :math:`|\det M - 1|`: zero for the conservative system (Liouville), so it
        measures the integration error.
    pairing_error
        :math:`\max_k ||\mu_k|\,|\mu_{n+1-k}| - 1|` over the moduli sorted: zero when the
        multipliers come in reciprocal pairs, as they do for a conservative system.
    stable
        True when :math:`\rho \le 1 + \text{margin}`.
    period
        :math:`T`, s.
    orbit_start
        :math:`y_p(0)`, the periodic solution's state at :math:`t = 0`.
    orbit_residual
        :math:`\|y(T; y_p(0)) - y_p(0)\|_\infty` reached by the shooting.
    steps
        Taylor steps of the final integration over one period.
    converged
        Whether the shooting closed the orbit.  When it did not, the multipliers are
        those of the return map at the last iterate, which is no periodic motion: the
        exponents are NaN and the verdict is ``"no periodic motion"``.
    iterations
        Newton steps the shooting took.
    reason
        Why there is no periodic motion (what was tried, how far it got), or ``""``.
    """

    monodromy: NDArray[np.float64]
    multipliers: NDArray[np.complex128]
    exponents: NDArray[np.float64]
    largest_exponent: float
    spectral_radius: float
    margin: float
    determinant_error: float
    pairing_error: float
    stable: bool
    period: float
    orbit_start: NDArray[np.float64]
    orbit_residual: float
    steps: int
    converged: bool = True
    iterations: int = 0
    reason: str = ""

    @property
    def verdict(self) -> str:
        """``"stable"``, ``"unstable"``, or ``"no periodic motion"`` when the shooting
        found none (:attr:`reason` says what was tried)."""
        if not self.converged:
            return "no periodic motion"
        return "stable" if self.stable else "unstable"

    def to_dict(self) -> dict[str, Any]:
        return {
            "verdict": self.verdict,
            "multipliers": [[float(z.real), float(z.imag)] for z in self.multipliers],
            "multiplier_moduli": [float(abs(z)) for z in self.multipliers],
            "exponents_1_s": [float(x) for x in self.exponents] if self.converged else None,
            "largest_exponent_1_s": self.largest_exponent if self.converged else None,
            "spectral_radius": self.spectral_radius,
            "margin": self.margin,
            "determinant_error": self.determinant_error,
            "pairing_error": self.pairing_error,
            "period_s": self.period,
            "orbit_start": [float(x) for x in self.orbit_start],
            "orbit_residual": self.orbit_residual,
            "steps": self.steps,
            "converged": self.converged,
            "iterations": self.iterations,
            "reason": self.reason or None,
        }


def classify(
    monodromy: NDArray[np.float64],
    period: float,
    *,
    tolerance: float,
    steps: int,
    orbit_start: Sequence[float] | NDArray[np.float64] | None = None,
    orbit_residual: float = 0.0,
    converged: bool = True,
    conservative: bool = True,
    iterations: int = 0,
    reason: str = "",
    scale: Sequence[float] | NDArray[np.float64] | None = None,
) -> FloquetResult:
    r"""Multipliers, exponents and verdict of a monodromy matrix.

    The margin bounds the error of :math:`\rho` caused by the integration error in
    :math:`M`.  That error is estimated as
    :math:`\varepsilon_M = \max(|\det M - 1|, \text{pairing error}, 2^{-52} n_{steps})`
    relative to :math:`\|M\|` (the first two vanish for the exact monodromy of a
    conservative system), and moves the multiplier :math:`\mu` of largest modulus by
    at most its condition number times it (first-order perturbation theory,
    :math:`\kappa = \|x\|\|y\|/|y^H x|` with :math:`x, y` the right and left
    eigenvectors), but never more than :math:`2\sqrt{\varepsilon_M\|M\|}`, the bound
    for two multipliers that meet (a tongue's edge, where :math:`\kappa \to \infty`):

    .. math::

        \text{margin} = \max\Big(\min\big(8\kappa\,\varepsilon_M\|M\|,\
            2\sqrt{\varepsilon_M\|M\|}\big),\ 10^{-13}\Big).

    The factor 8 covers the underestimate of :math:`\varepsilon_M`; the floor is the
    eigenvalue solver's rounding.

    ``scale`` gives each coordinate's natural size (for the gyrocompass the angles and
    the rates over the nutation frequency): :math:`\kappa` and :math:`\|M\|` are then
    also taken of :math:`D^{-1}MD`, :math:`D = \operatorname{diag}(\text{scale})`, and
    the smaller margin kept.  The multipliers do not depend on the coordinates, but the
    condition number does: in radians and rad/s the eigenvectors of the nutation mean
    the angles and rates differ by the nutation frequency, which inflates
    :math:`\kappa` (3189 against 2.8 at ν = 3648.3018785 rad/s, sway 1e-3 m/s², on the
    paper's example, whose :math:`\rho - 1 = 7.95\cdot10^{-11}` moved by less than
    :math:`7\cdot10^{-13}` from tolerance 1e-15 to 1e-11 while the unscaled margin was
    :math:`2.0\cdot10^{-10}`).

    ``converged = False`` (the shooting did not close the orbit) gives NaN exponents and
    the verdict "no periodic motion": no exponent of a motion that is not periodic is
    reported as if it were one.

    ``conservative = False`` says that ``monodromy`` comes from a system that is not
    (damping, friction): :math:`\det M` and the pairing then measure the dissipation,
    not the integration error, and :math:`\varepsilon_M` is the step count's term
    alone.  (Counted, the dissipation would set the margin: on a damped gyrocompass
    whose nutation grows at :math:`8.7\cdot10^{-5}` 1/s a margin of 1.5 % on
    :math:`\rho` over an 8-s period, and the verdict "stable".)
    """
    m = np.asarray(monodromy, dtype=float)
    mu, left, right = eig(m, left=True, right=True)
    order = np.argsort(-np.abs(mu), kind="stable")
    mu, left, right = mu[order], left[:, order], right[:, order]
    moduli = np.abs(mu)
    rho = float(moduli[0])
    det_error = abs(float(np.linalg.det(m)) - 1.0)
    sorted_moduli = np.sort(moduli)
    pairing = float(np.max(np.abs(sorted_moduli * sorted_moduli[::-1] - 1.0)))
    eps = steps * max(tolerance, float(np.finfo(float).eps))
    if conservative:
        eps = max(det_error, pairing, eps)
    x, y = right[:, 0], left[:, 0]
    margin = _margin(m, x, y, eps)
    if scale is not None:
        d = np.asarray(scale, dtype=float)
        margin = min(margin, _margin(m / d[:, None] * d[None, :], x / d, y * d, eps))
    with np.errstate(divide="ignore"):
        exponents = np.log(moduli) / period if converged else np.full(len(m), math.nan)
    start = np.zeros(len(m)) if orbit_start is None else np.asarray(orbit_start, dtype=float)
    return FloquetResult(
        monodromy=m,
        multipliers=mu,
        exponents=exponents,
        largest_exponent=float(exponents[0]),
        spectral_radius=rho,
        margin=margin,
        determinant_error=det_error,
        pairing_error=pairing,
        stable=converged and rho <= 1.0 + margin,
        period=period,
        orbit_start=start,
        orbit_residual=orbit_residual,
        steps=steps,
        converged=converged,
        iterations=iterations,
        reason="" if converged else reason,
    )


def _margin(
    m: NDArray[np.float64], x: NDArray[np.complex128], y: NDArray[np.complex128], eps: float
) -> float:
    """The margin of :func:`classify` for ``m`` with the right and left eigenvectors
    ``x``, ``y`` of its largest multiplier and the relative error ``eps``."""
    eps_m = eps * float(np.linalg.norm(m, 2))
    overlap = abs(np.vdot(y, x))
    kappa = np.linalg.norm(x) * np.linalg.norm(y) / overlap if overlap > 0.0 else math.inf
    return float(max(min(8.0 * kappa * eps_m, 2.0 * math.sqrt(eps_m)), 1e-13))


def _compile(rhs: Rhs, n_states: int, n_pars: int, tolerance: float) -> Any:
    # heyoka imports SymPy: load it on first use, not with the package.
    import heyoka as hy

    y = hy.make_vars(*(f"y{i}" for i in range(n_states)))
    f = rhs(hy, hy.time, y, [hy.par[i] for i in range(n_pars)])
    sys = hy.var_ode_sys(list(zip(y, f, strict=True)), hy.var_args.vars, order=1)
    return hy.taylor_adaptive(sys, [0.0] * n_states, pars=[0.0] * n_pars, tol=tolerance)


_COMPILED: dict[Hashable, Any] = {}
_COMPILING: dict[Hashable, threading.Lock] = {}
_LOCK = threading.Lock()


class VariationalFlow:
    """The flow of :math:`\\dot y = f(t, y; p)` and its Jacobian over a time span.

    One heyoka integrator per ``key`` and process, compiled on first use (a second or
    two) and reused by every later flow with the same key; each flow gets its own copy.

    Parameters
    ----------
    rhs
        ``rhs(m, t, y, p)``, generic in the math namespace ``m`` (heyoka here).
    n_states, n_pars
        Sizes of ``y`` and ``p``.
    tolerance
        heyoka's relative tolerance.
    key
        Hashable name of the right-hand side's shape (with ``n_states``, ``n_pars`` and
        ``tolerance`` it identifies the compiled code).
    """

    def __init__(self, rhs: Rhs, n_states: int, n_pars: int, tolerance: float, key: Hashable):
        full = (key, n_states, n_pars, tolerance)
        # One compilation per key: a thread asking for a key being compiled waits for it.
        with _LOCK:
            key_lock = _COMPILING.setdefault(full, threading.Lock())
        with key_lock:
            compiled = _COMPILED.get(full)
            if compiled is None:
                compiled = _compile(rhs, n_states, n_pars, tolerance)
                _COMPILED[full] = compiled
        self._ta = copy.deepcopy(compiled)
        self.n = n_states
        self.tolerance = tolerance
        self._identity = np.eye(n_states).ravel()

    def __call__(
        self,
        y0: Sequence[float] | NDArray[np.float64],
        t0: float,
        t1: float,
        pars: Sequence[float],
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], int]:
        """``(y(t1), dy(t1)/dy(t0), steps)`` from ``y(t0) = y0``."""
        import heyoka as hy

        ta, n = self._ta, self.n
        ta.time = t0
        ta.pars[:] = pars
        ta.state[:n] = y0
        ta.state[n:] = self._identity
        res = ta.propagate_until(t1)
        if res[0] != hy.taylor_outcome.time_limit or not np.all(np.isfinite(ta.state)):
            raise FloquetError(f"heyoka stopped with outcome {res[0]} at t = {ta.time:.9g} s")
        state = np.array(ta.state)
        return state[:n], state[n:].reshape(n, n), int(res[3])


class FloquetError(RuntimeError):
    """The integration over a period failed (the solution left the finite numbers)."""


@dataclass(frozen=True)
class Shooting:
    """The outcome of Newton shooting for a periodic solution.

    Attributes
    ----------
    start
        The last iterate :math:`y_0` (the periodic solution's start if converged).
    residual
        :math:`\\|y(T; y_0) - y_0\\|_\\infty` there.
    monodromy
        :math:`\\partial y(T)/\\partial y_0` there.
    steps
        Taylor steps of that integration.
    iterations
        Newton steps taken.
    converged
        Whether the miss fell to :data:`SHOOTING_TOLERANCE` (relative to the state's
        size), or stalled at :data:`ROUNDING_FACTOR` times it.
    reason
        Why it did not converge, or ``""``.
    """

    start: NDArray[np.float64]
    residual: float
    monodromy: NDArray[np.float64]
    steps: int
    iterations: int
    converged: bool
    reason: str = ""


def _newton_step(phi: NDArray[np.float64], miss: NDArray[np.float64]) -> NDArray[np.float64]:
    step = np.asarray(
        np.linalg.lstsq(phi - np.eye(len(miss)), -miss, rcond=NEUTRAL_RCOND)[0], dtype=float
    )
    return step


def shoot(
    flow: VariationalFlow,
    pars: Sequence[float],
    period: float,
    start: Sequence[float] | NDArray[np.float64],
    *,
    max_iterations: int = MAX_SHOOTING,
) -> Shooting:
    """Damped Newton shooting on :math:`y(T; y_0) - y_0 = 0` from ``start``.

    A Newton step that does not reduce the miss is halved (up to :data:`MAX_HALVINGS`
    times), so that the iteration cannot be thrown away from a solution by a step that
    overshoots (undamped, it left the paper's example 6 steps from the periodic motion
    next to the direct resonance at the nutation frequency).
    """
    y0 = np.asarray(start, dtype=float).copy()
    scale = max(float(np.max(np.abs(y0))), 1.0)
    y1, phi, steps = flow(y0, 0.0, period, pars)
    miss = y1 - y0
    residual = float(np.max(np.abs(miss)))
    for iteration in range(max_iterations + 1):
        if residual <= SHOOTING_TOLERANCE * scale:
            # Polish while a step halves the miss: next to a direct resonance M - I is
            # ~3e-7, so a miss at the tolerance leaves the orbit 3e-7 off, which moved
            # a combination tongue's exponent by 1 % (4.56e-8 against 4.61e-8 1/s).
            for _ in range(POLISH if residual > POLISHED * scale else 0):
                trial = y0 + _newton_step(phi, miss)
                t1, t_phi, t_steps = flow(trial, 0.0, period, pars)
                t_res = float(np.max(np.abs(t1 - trial)))
                if not t_res < 0.5 * residual:
                    break
                y0, miss, residual, phi, steps = trial, t1 - trial, t_res, t_phi, t_steps
                iteration += 1
            return Shooting(y0, residual, phi, steps, iteration, True)
        if iteration == max_iterations:
            break
        step = _newton_step(phi, miss)
        damping = 1.0
        for _ in range(MAX_HALVINGS + 1):
            trial = y0 + damping * step
            t1, t_phi, t_steps = flow(trial, 0.0, period, pars)
            t_miss = t1 - trial
            t_res = float(np.max(np.abs(t_miss)))
            if t_res < residual:
                break
            damping *= 0.5
        else:
            # No step reduces the miss: at the rounding level it is closed, else stuck.
            done = residual <= ROUNDING_FACTOR * SHOOTING_TOLERANCE * scale
            reason = (
                ""
                if done
                else (
                    f"no Newton step (down to 2^-{MAX_HALVINGS} of it) reduced the miss "
                    f"{residual:.3g} after {iteration} steps"
                )
            )
            return Shooting(y0, residual, phi, steps, iteration, done, reason)
        y0, miss, residual, phi, steps = trial, t_miss, t_res, t_phi, t_steps
        scale = max(float(np.max(np.abs(y0))), 1.0)
    done = residual <= ROUNDING_FACTOR * SHOOTING_TOLERANCE * scale
    reason = "" if done else f"the miss was still {residual:.3g} after {max_iterations} steps"
    return Shooting(y0, residual, phi, steps, max_iterations, done, reason)


def periodic_floquet(
    flow: VariationalFlow,
    pars: Sequence[float],
    period: float,
    start: Sequence[float],
    *,
    find_orbit: bool = True,
    conservative: bool = True,
) -> FloquetResult:
    """Floquet multipliers about the periodic solution near ``start``.

    Parameters
    ----------
    flow
        The variational flow of the system.
    pars
        Its parameter vector.
    period
        :math:`T`, s: the right-hand side's period in time.
    start
        A first guess of the periodic solution at :math:`t = 0` (the steady state).
    find_orbit
        Refine ``start`` by damped Newton shooting (:func:`shoot`; otherwise ``start``
        is taken to be on the periodic solution, as for a linear system about zero).
    conservative
        False for a system with dissipation (see :func:`classify`).
    """
    if not (math.isfinite(period) and period > 0.0):
        raise InputError(f"period must be a positive finite number; got {period!r} s")
    if find_orbit:
        sh = shoot(flow, pars, period, start)
    else:
        y0 = np.asarray(start, dtype=float).copy()
        y1, phi, steps = flow(y0, 0.0, period, pars)
        sh = Shooting(y0, float(np.max(np.abs(y1 - y0))), phi, steps, 0, True)
    return floquet_of(sh, period, flow.tolerance, conservative=conservative)


def floquet_of(
    sh: Shooting,
    period: float,
    tolerance: float,
    *,
    conservative: bool = True,
    scale: Sequence[float] | NDArray[np.float64] | None = None,
) -> FloquetResult:
    """The Floquet analysis (:func:`classify`) of a shooting's monodromy matrix."""
    reason = sh.reason and f"Newton shooting from the rest point: {sh.reason}"
    return classify(
        sh.monodromy,
        period,
        tolerance=tolerance,
        steps=sh.steps,
        orbit_start=sh.start,
        orbit_residual=sh.residual,
        converged=sh.converged,
        conservative=conservative,
        iterations=sh.iterations,
        reason=reason,
        scale=scale,
    )


# Pseudo-arclength continuation (see continue_orbits): the step in the scaled (state,
# parameter) space, its bounds, and the corrector's iterations and tolerance on its
# Newton step.  Next to the direct resonance M - I is ~3e-7 (the multipliers are within
# 2 pi omega_s/nu of 1), so the rounding of the return map moves the scaled state by
# ~8e-7 per Newton step on the paper's example: the path is followed to 1e-5 and each
# motion at the target closed to SHOOTING_TOLERANCE by shoot().
ARC_FIRST, ARC_LARGEST, ARC_SMALLEST = 0.05, 0.2, 1e-6
MAX_CORRECTOR = 8
CORRECTOR_TOLERANCE = 1e-5
# ... or once the return map misses by this, relative to the state's size: where the
# response is small (1.8e-7 rad at 2 omega_n, 5 m/s^2) the miss is the rounding of the
# rest point's coordinates, which the scaling magnifies beyond CORRECTOR_TOLERANCE.
CORRECTOR_MISS = 1e-15
# The parameter step of the forward difference for the residual's derivative in it: the
# return map is nearly affine in the amplitude over one period, and a smaller step would
# leave the difference in the rounding (1e-7 did on the paper's example).
PARAMETER_DIFFERENCE = 1e-2


@dataclass(frozen=True)
class Continuation:
    """The periodic motions found by continuation in a parameter.

    Attributes
    ----------
    solutions
        The shootings (converged) at the target, in the order the path met them.
    reached
        The largest :math:`|s|` the path reached, as a fraction of the target.
    turning_points
        The parameters (fractions of the target) where the path turned back.
    steps
        Arclength steps taken.
    integrations
        Integrations over a period, in all.
    stopped
        Why the path ended (it reached ``stop`` times the target, returned to zero,
        the corrector failed at the smallest step, ...).
    """

    solutions: tuple[Shooting, ...]
    reached: float
    turning_points: tuple[float, ...]
    steps: int
    integrations: int
    stopped: str


def continue_orbits(
    flow: VariationalFlow,
    pars_of: Callable[[float], Sequence[float]],
    period: float,
    start: Sequence[float] | NDArray[np.float64],
    weights: Sequence[float] | NDArray[np.float64],
    *,
    mirror: Callable[[NDArray[np.float64]], NDArray[np.float64]] | None = None,
    stop: float = 2.0,
    max_steps: int = 300,
) -> Continuation:
    r"""Follow the periodic solutions of :math:`\dot y = f(t, y; p(s))` from ``start``
    (a periodic solution at :math:`s = 0`, e.g. the rest point of the quiet base) by
    pseudo-arclength continuation in :math:`s`, and shoot each one at :math:`s = 1`.

    The unknowns are :math:`u = (x, s)` with :math:`y_0 = y_{start} + w \odot x`,
    :math:`G(x, s) = (y(T; y_0) - y_0)/w`, ``weights`` times the size of the first
    response per unit :math:`s` (so that :math:`x` is of order one along the path).
    Each step predicts along the tangent :math:`t` (the null vector of
    :math:`[G_x\ G_s]`, oriented as the last) and corrects by Newton's method on
    :math:`G = 0,\ t\cdot(u - u_{pred}) = 0`, which passes turning points in :math:`s`
    (folds of the response curve, where Newton in :math:`y_0` alone is singular).
    :math:`G_x = W^{-1}(M - I)W` comes with the integration, :math:`G_s` by a forward
    difference.  Wherever the path crosses :math:`s = 1`, :func:`shoot` closes the
    orbit there from the interpolated point.

    ``mirror`` maps a periodic solution at :math:`s = -1` to one at :math:`s = 1` (for a
    harmonic excitation, the state half a period on: :math:`-A\sin\nu t` shifted by
    :math:`T/2` is :math:`A\sin\nu t`).  With it the path goes on through
    :math:`s = 0` (where it has turned back along the branch that ends on a free
    oscillation of finite amplitude) to negative :math:`s`, and its crossings of
    :math:`s = -1` give the motions of the far side of that free oscillation; without
    it, a return to :math:`s \le 0` ends the path.  The path ends at
    :math:`|s| =` ``stop``, after ``max_steps``, or when the corrector fails at the
    smallest step.
    """
    n = len(start)
    count = [0]

    def closed(x: NDArray[np.float64], g: NDArray[np.float64]) -> bool:
        y0 = y_start + w * x
        return bool(np.max(np.abs(w * g)) <= CORRECTOR_MISS * max(float(np.max(np.abs(y0))), 1.0))

    def residual(x: NDArray[np.float64], s: float) -> tuple[NDArray[np.float64], Any]:
        y0 = y_start + w * x
        y1, phi, _ = flow(y0, 0.0, period, pars_of(s))
        count[0] += 1
        return (y1 - y0) / w, phi

    def jacobian(x: NDArray[np.float64], s: float) -> tuple[NDArray[np.float64], Any]:
        g, phi = residual(x, s)
        g_s = (residual(x, s + PARAMETER_DIFFERENCE)[0] - g) / PARAMETER_DIFFERENCE
        g_x = (phi - np.eye(n)) * w[None, :] / w[:, None]
        return g, np.hstack([g_x, g_s[:, None]])

    w = np.asarray(weights, dtype=float).copy()
    y_start = np.asarray(start, dtype=float)
    # The first response per unit s sets the scale of x.
    _, jac = jacobian(np.zeros(n), 0.0)
    slope = np.linalg.lstsq(jac[:, :n], -jac[:, n], rcond=NEUTRAL_RCOND)[0]
    size = float(np.max(np.abs(slope)))
    w = w * (size if size > 0.0 else 1.0)
    u = np.zeros(n + 1)
    tangent = np.zeros(n + 1)
    tangent[n] = 1.0
    _, jac = jacobian(u[:n], 0.0)
    tangent = _tangent(jac, tangent)
    h = ARC_FIRST
    solutions: list[Shooting] = []
    turning: list[float] = []
    reached, steps, stopped = 0.0, 0, f"the path took its {max_steps} steps"
    while steps < max_steps:
        corrected = _correct(jacobian, closed, u + h * tangent, tangent)
        if corrected is None:
            h *= 0.5
            if h < ARC_SMALLEST:
                stopped = f"the corrector failed at s = {u[n]:.6g} with the smallest step"
                break
            continue
        new, iterations, jac = corrected
        steps += 1
        new_tangent = _tangent(jac, tangent)
        s0, s1 = float(u[n]), float(new[n])
        if new_tangent[n] * tangent[n] < 0.0:
            turning.append(max(s0, s1) if tangent[n] > 0.0 else min(s0, s1))
        for side in (1.0, -1.0) if mirror is not None else (1.0,):
            if (s0 - side) * (s1 - side) > 0.0 or s1 == s0 or s0 == side:
                continue
            x = u[:n] + (side - s0) / (s1 - s0) * (new[:n] - u[:n])
            try:
                guess = y_start + w * x
                if side < 0.0 and mirror is not None:
                    guess = mirror(guess)
                sh: Shooting | None = shoot(flow, pars_of(1.0), period, guess)
            except FloquetError:
                sh = None
            if sh is not None:
                count[0] += sh.iterations + 1
                if sh.converged and not any(_same(sh.start, o.start, w) for o in solutions):
                    solutions.append(sh)
        u, tangent = new, new_tangent
        reached = max(reached, abs(s1))
        if abs(s1) >= stop:
            stopped = f"the path reached {stop:g} times the amplitude"
            break
        if s1 <= 0.0 and mirror is None:
            stopped = "the path returned to zero amplitude"
            break
        h = min(1.5 * h, ARC_LARGEST) if iterations <= 2 else h * (0.7 if iterations > 4 else 1.0)
    return Continuation(tuple(solutions), reached, tuple(turning), steps, count[0], stopped)


def _same(a: NDArray[np.float64], b: NDArray[np.float64], w: NDArray[np.float64]) -> bool:
    """Whether two periodic solutions are one (to 1e-6 of the response's scale)."""
    return bool(np.max(np.abs(a - b) / w) < 1e-6)


def _tangent(jac: NDArray[np.float64], previous: NDArray[np.float64]) -> NDArray[np.float64]:
    """The unit null vector of ``jac`` (n x n+1) on the side of ``previous``."""
    ext = np.vstack([jac, previous])
    rhs = np.zeros(len(previous))
    rhs[-1] = 1.0
    t = np.asarray(np.linalg.lstsq(ext, rhs, rcond=NEUTRAL_RCOND)[0], dtype=float)
    return t / np.linalg.norm(t)


def _correct(
    jacobian: Callable[[NDArray[np.float64], float], tuple[NDArray[np.float64], Any]],
    closed: Callable[[NDArray[np.float64], NDArray[np.float64]], bool],
    predicted: NDArray[np.float64],
    tangent: NDArray[np.float64],
) -> tuple[NDArray[np.float64], int, NDArray[np.float64]] | None:
    """Newton's method on ``G = 0`` in the hyperplane through ``predicted`` normal to
    ``tangent``: the corrected point, the iterations and the Jacobian there, or None
    (``closed(x, G)`` says when the return map's miss is at its rounding)."""
    n = len(predicted) - 1
    u = predicted.copy()
    for iteration in range(1, MAX_CORRECTOR + 1):
        try:
            g, jac = jacobian(u[:n], float(u[n]))
        except FloquetError:  # the prediction left the finite numbers: a shorter step
            return None
        if not np.all(np.isfinite(g)):
            return None
        if closed(u[:n], g) and abs(tangent @ (u - predicted)) <= CORRECTOR_TOLERANCE:
            return u, iteration, jac
        ext = np.vstack([jac, tangent])
        rhs = -np.append(g, tangent @ (u - predicted))
        du = np.linalg.lstsq(ext, rhs, rcond=NEUTRAL_RCOND)[0]
        u = u + du
        if np.max(np.abs(du)) <= CORRECTOR_TOLERANCE:
            return u, iteration, jac
    return None
