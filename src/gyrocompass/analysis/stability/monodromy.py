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
is exact and no finite difference enters.  The periodic solution is found by Newton
shooting on :math:`y(T; y_0) - y_0 = 0`, whose Jacobian :math:`M - I` the same
integration provides; a least-squares step handles the neutral directions
(:math:`\mu = 1`, e.g. the free azimuth of a laboratory base).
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

# Newton shooting for the periodic solution: at most this many integrations, stopping
# when the return map misses the start by less than this, relative to the state's size.
MAX_SHOOTING = 6
SHOOTING_TOLERANCE = 1e-13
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

    @property
    def verdict(self) -> str:
        """``"stable"``, ``"unstable"``, or ``"no periodic motion"`` when the shooting
        found none near the start (a direct resonance forcing the motion away)."""
        if not self.converged:
            return "no periodic motion"
        return "stable" if self.stable else "unstable"

    def to_dict(self) -> dict[str, Any]:
        return {
            "verdict": self.verdict,
            "multipliers": [[float(z.real), float(z.imag)] for z in self.multipliers],
            "multiplier_moduli": [float(abs(z)) for z in self.multipliers],
            "exponents_1_s": [float(x) for x in self.exponents],
            "largest_exponent_1_s": self.largest_exponent,
            "spectral_radius": self.spectral_radius,
            "margin": self.margin,
            "determinant_error": self.determinant_error,
            "pairing_error": self.pairing_error,
            "period_s": self.period,
            "orbit_start": [float(x) for x in self.orbit_start],
            "orbit_residual": self.orbit_residual,
            "steps": self.steps,
            "converged": self.converged,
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
    norm = float(np.linalg.norm(m, 2))
    eps_m = steps * max(tolerance, float(np.finfo(float).eps))
    if conservative:
        eps_m = max(det_error, pairing, eps_m)
    eps_m *= norm
    x, y = right[:, 0], left[:, 0]
    overlap = abs(np.vdot(y, x))
    kappa = np.linalg.norm(x) * np.linalg.norm(y) / overlap if overlap > 0.0 else math.inf
    margin = max(min(8.0 * kappa * eps_m, 2.0 * math.sqrt(eps_m)), 1e-13)
    with np.errstate(divide="ignore"):
        exponents = np.log(moduli) / period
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
    )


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
        Refine ``start`` by Newton shooting (otherwise ``start`` is taken to be on the
        periodic solution, as for a linear system about zero).
    conservative
        False for a system with dissipation (see :func:`classify`).
    """
    if not (math.isfinite(period) and period > 0.0):
        raise InputError(f"period must be a positive finite number; got {period!r} s")
    y0 = np.asarray(start, dtype=float).copy()
    scale = max(float(np.max(np.abs(y0))), 1.0)
    closed = False
    for _ in range(MAX_SHOOTING):
        y1, phi, steps = flow(y0, 0.0, period, pars)
        miss = y1 - y0
        residual = float(np.max(np.abs(miss)))
        closed = residual <= SHOOTING_TOLERANCE * scale
        if not find_orbit or closed:
            break
        step = np.linalg.lstsq(phi - np.eye(len(y0)), -miss, rcond=NEUTRAL_RCOND)[0]
        y0 = y0 + step
    # Rounding of the return map: the orbit is closed once the miss is at that level
    # (a slow direction, mu ~ 1, can keep it a few times above SHOOTING_TOLERANCE).
    converged = closed or not find_orbit or residual <= 1e3 * SHOOTING_TOLERANCE * scale
    return classify(
        phi,
        period,
        tolerance=flow.tolerance,
        steps=steps,
        orbit_start=y0,
        orbit_residual=residual,
        converged=converged,
        conservative=conservative,
    )
