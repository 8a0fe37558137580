r"""Floquet analysis of excitations far below the nutation: two methods, one verdict.

One period of an excitation near the north-seeking frequency spans some :math:`10^7`
nutation periods, out of reach of the full equations' variational flow.  Two methods
make it affordable; both yield the north-seeking (slow) pair of multipliers of the real
instrument through the pair's symmetric functions, the sum :math:`\sigma = \mu_1 +
\mu_2` and the product :math:`\pi = \mu_1\mu_2`, each with an error:

* ``"reduced"``: the Floquet analysis of the reduced model, the precession equations
  :math:`\dot q = u(t, q)` of the nutation-averaged model
  (:func:`~gyrocompass.solvers.averaged_system.periodic_slow_rates`, derived by heyoka
  from the same right-hand side as the full equations).  Its monodromy is 2×2 and its
  period takes a few Taylor steps (no nutation to follow).  The error of :math:`\sigma,
  \pi` is the change that the model's Newton step on the invariance equation makes (the
  precession rates :math:`u_a`, the limit :math:`J_e \to 0`, against :math:`u`): the
  neglected terms are a factor :math:`\epsilon` (slow rates over the nutation
  frequency) smaller again.
* ``"scaled"``: the full equations with :math:`J_e` multiplied by :math:`k, 2k, 4k`
  (:math:`k = \omega_n/(\text{separation}\cdot\max(\nu, \omega_s))`) and
  :math:`\sigma(s), \pi(s)` extrapolated quadratically to :math:`s = 1`, the error the
  quadratic correction's size.  The symmetric functions, not the exponent, are
  extrapolated: they are analytic in :math:`s` across a tongue's edge, where the
  exponent has a square-root branch (the scaled runs' tongues are shifted: near an edge
  the three runs can lie outside their own tongues although the real instrument's point
  lies inside).

The pair's multipliers at :math:`s = 1` are the roots of :math:`\mu^2 - \sigma\mu + \pi`;
the exponent's interval follows from the intervals of :math:`\sigma` and :math:`\pi`
(with the finest analysis's margin on the multipliers added), so the verdict is
``"unstable"`` only when its whole interval grows, ``"stable"`` when none of it does,
and ``"undecided"`` when it straddles zero (an edge closer than the error).  For a
conservative instrument :math:`\pi = 1` exactly (Liouville), so the exponent is never
negative.  The nutation pair's exponent is taken as the quiet base's
(:attr:`~gyrocompass.analysis.steady.Modes.nutation_growth`): zero for a conservative
instrument; with damping, the slow excitation's effect on it (of relative order
:math:`\epsilon` by averaging over the nutation) is not computed.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import cache
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.stability.monodromy import (
    FloquetError,
    FloquetResult,
    VariationalFlow,
    periodic_floquet,
)
from gyrocompass.analysis.stability.periodic import SEPARATION, TOLERANCE, PeriodicSystem
from gyrocompass.equations import System
from gyrocompass.model import InputError
from gyrocompass.solvers.averaged_system import periodic_slow_rates

__all__ = [
    "SLOW_METHODS",
    "QuietModes",
    "ReducedFlow",
    "SlowAnalysis",
    "SlowFloquetResult",
    "SlowMethod",
]

SlowMethod = Literal["reduced", "scaled"]
#: The slow analysis's methods, the default first.
SLOW_METHODS: tuple[SlowMethod, ...] = ("reduced", "scaled")


@dataclass(frozen=True)
class QuietModes:
    """What the slow analysis needs of the quiet base's modes (the state matrix at the
    rest point): the nutation's and the north-seeking mode's frequencies, rad/s, and the
    nutation's growth rate, 1/s (zero for a conservative instrument)."""

    nutation_frequency: float
    slow_frequency: float
    nutation_growth: float

    @classmethod
    def of(cls, ps: PeriodicSystem) -> QuietModes:
        _, a0 = ps.silent().jacobian(0.0, np.array(ps.rest))
        lam = np.linalg.eigvals(a0)
        lam = lam[np.argsort(-np.abs(lam))]
        growth = float(max(lam[0].real, lam[1].real)) if _dissipative(ps) else 0.0
        return cls(float(abs(lam[0].imag)), float(abs(lam[2].imag)), growth)


def _dissipative(ps: PeriodicSystem) -> bool:
    inst = ps.scenario.instrument
    return bool(inst.damping.active or inst.parts.friction)


@dataclass(frozen=True)
class SlowFloquetResult:
    r"""The slow analysis of one excitation (see the module notes).

    Attributes
    ----------
    method
        ``"reduced"`` or ``"scaled"``.
    multipliers
        The north-seeking pair of the real instrument, largest modulus first.
    largest_exponent
        :math:`\lambda_{max}`, 1/s: the larger of the pair's exponent and the
        nutation's (the quiet base's).
    exponent_error
        Its error bar, 1/s: the exponent lies in
        ``[largest_exponent - exponent_error, largest_exponent + exponent_error]``.
    lower_exponent, upper_exponent
        The exponent's interval, 1/s, from the intervals of :math:`\sigma` and :math:`\pi`.
    trace, trace_error
        :math:`\sigma = \mu_1 + \mu_2` and its error.
    product, product_error
        :math:`\pi = \mu_1\mu_2` and its error (zero for a conservative instrument).
    period
        :math:`T`, s.
    nutation_growth
        The nutation pair's exponent, 1/s (:class:`QuietModes`).
    reduced
        The reduced model's analysis with its Newton step (``"reduced"``), else None.
    precession
        The reduced model's analysis without it (the precession rates :math:`u_a`);
        None when the model has no periodic motion (its errors are then NaN).
    scaled, doubled, quadrupled
        The scaled runs at :math:`k, 2k, 4k` (``"scaled"``), else None.
    inertia_scale
        :math:`k` (``"scaled"``; NaN for ``"reduced"``).
    """

    method: SlowMethod
    multipliers: NDArray[np.complex128]
    largest_exponent: float
    exponent_error: float
    lower_exponent: float
    upper_exponent: float
    trace: float
    trace_error: float
    product: float
    product_error: float
    period: float
    nutation_growth: float
    reduced: FloquetResult | None = None
    precession: FloquetResult | None = None
    scaled: FloquetResult | None = None
    doubled: FloquetResult | None = None
    quadrupled: FloquetResult | None = None
    inertia_scale: float = math.nan

    @property
    def runs(self) -> tuple[FloquetResult, ...]:
        """The analyses behind it."""
        runs = (self.reduced, self.precession, self.scaled, self.doubled, self.quadrupled)
        return tuple(r for r in runs if r is not None)

    @property
    def converged(self) -> bool:
        """Whether every analysis behind it found its periodic motion."""
        return all(r.converged for r in self.runs)

    @property
    def spectral_radius(self) -> float:
        r""":math:`\rho = e^{\lambda_{max}T}` of the real instrument."""
        return math.exp(self.largest_exponent * self.period)

    @property
    def verdict(self) -> str:
        """``"stable"``, ``"unstable"``, ``"undecided"`` (the exponent's interval
        straddles zero) or ``"no periodic motion"``."""
        if not self.converged:
            return "no periodic motion"
        if self.nutation_growth > 0.0 or self.lower_exponent > 0.0:
            return "unstable"
        return "stable" if self.upper_exponent <= 0.0 else "undecided"

    @property
    def stable(self) -> bool:
        return self.verdict == "stable"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready values: the real instrument's exponent, its error and multipliers,
        the method, and what the method computed them from."""
        out: dict[str, Any] = {
            "verdict": self.verdict,
            "slow_method": self.method,
            "largest_exponent_1_s": self.largest_exponent,
            "exponent_error_1_s": self.exponent_error,
            "exponent_interval_1_s": [self.lower_exponent, self.upper_exponent],
            "spectral_radius": self.spectral_radius,
            "multipliers": [[float(z.real), float(z.imag)] for z in self.multipliers],
            "multiplier_moduli": [float(abs(z)) for z in self.multipliers],
            "multipliers_of": "the north-seeking pair of the real instrument",
            "trace": self.trace,
            "trace_error": self.trace_error,
            "product": self.product,
            "product_error": self.product_error,
            "nutation_growth_1_s": self.nutation_growth,
            "period_s": self.period,
            "converged": self.converged,
        }
        if self.method == "reduced":
            assert self.reduced is not None
            out["orbit_start"] = [float(x) for x in self.reduced.orbit_start]
            out["steps"] = self.reduced.steps
        else:
            assert self.scaled is not None
            out["inertia_scale"] = self.inertia_scale
            out["orbit_start"] = [float(x) for x in self.scaled.orbit_start]
            out["scaled_runs"] = [
                {"inertia_scale": s * self.inertia_scale, **r.to_dict()}
                for s, r in ((1.0, self.scaled), (2.0, self.doubled), (4.0, self.quadrupled))
                if r is not None
            ]
        return out


# --- the reduced model's flow ----------------------------------------------------------


@cache
def _reduced_integrator(system: System, n_pars: int, tolerance: float, corrected: bool) -> Any:
    """The reduced model's variational system, compiled once per process.  Compact mode:
    the differentiated right-hand side is large (as in the averaged model's)."""
    import heyoka as hy

    q = hy.make_vars("alpha", "beta")
    pars = [hy.par[i] for i in range(n_pars)]
    rates = periodic_slow_rates(system, hy, hy.time, q, pars, corrected=corrected)
    sys = hy.var_ode_sys(list(zip(q, rates, strict=True)), hy.var_args.vars, order=1)
    return hy.taylor_adaptive(sys, [0.0] * 6, pars=[0.0] * n_pars, tol=tolerance, compact_mode=True)


class ReducedFlow:
    """The flow of the reduced model (α, β) and its Jacobian over a time span, in the
    interface of :class:`~gyrocompass.analysis.stability.monodromy.VariationalFlow`.

    Parameters
    ----------
    system
        The 4-state periodic system it reduces.
    n_pars
        The length of its parameter vector.
    tolerance
        heyoka's relative tolerance.
    corrected
        With the Newton step of the averaged model (else the precession rates alone).
    """

    def __init__(self, system: System, n_pars: int, tolerance: float, corrected: bool) -> None:
        import copy

        self._ta = copy.deepcopy(_reduced_integrator(system, n_pars, tolerance, corrected))
        self.tolerance = tolerance

    def __call__(
        self,
        y0: Sequence[float] | NDArray[np.float64],
        t0: float,
        t1: float,
        pars: Sequence[float],
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], int]:
        """``(q(t1), dq(t1)/dq(t0), steps)`` from ``q(t0) = y0``."""
        import heyoka as hy

        ta = self._ta
        ta.time = t0
        ta.pars[:] = pars
        ta.state[:2] = y0
        ta.state[2:] = (1.0, 0.0, 0.0, 1.0)
        res = ta.propagate_until(t1)
        if res[0] != hy.taylor_outcome.time_limit or not np.all(np.isfinite(ta.state)):
            raise FloquetError(f"heyoka stopped with outcome {res[0]} at t = {ta.time:.9g} s")
        state = np.array(ta.state)
        return state[:2], state[2:].reshape(2, 2), int(res[3])


# --- the analysis ----------------------------------------------------------------------


@dataclass(frozen=True)
class SlowAnalysis:
    """The slow analysis's settings, shared by every point of a chart.

    Attributes
    ----------
    method
        ``"reduced"`` or ``"scaled"``.
    modes
        The quiet base's modes.
    tolerance
        heyoka's tolerance of the integrations over a period.
    separation
        The scaled route's separation of the nutation from the slow motion.
    """

    method: SlowMethod
    modes: QuietModes
    tolerance: float = TOLERANCE
    separation: float = SEPARATION

    @classmethod
    def of(
        cls,
        ps: PeriodicSystem,
        method: str = "reduced",
        *,
        tolerance: float = TOLERANCE,
        separation: float = SEPARATION,
    ) -> SlowAnalysis:
        """The settings for ``ps``'s scenario (its quiet modes computed here).

        Raises
        ------
        InputError
            An unknown method or a separation not above 1.
        """
        if method not in SLOW_METHODS:
            raise InputError(
                f"slow method must be one of {', '.join(SLOW_METHODS)}; got {method!r}"
            )
        if not (math.isfinite(separation) and separation > 1.0):
            raise InputError(f"separation must be a number above 1; got {separation!r}")
        return cls(method, QuietModes.of(ps), tolerance, separation)

    def check(self, ps: PeriodicSystem) -> None:
        """Refuse an excitation that is not slow: the nutation less than ``separation``
        times faster than it or the north-seeking mode."""
        w_n, w_s = self.modes.nutation_frequency, self.modes.slow_frequency
        if ps.inertia_scale(w_n, w_s, self.separation) <= 1.0:
            raise InputError(
                f"excitation.angular_frequency {ps.fastest:.6g} rad/s is not slow: the "
                f"nutation ({w_n:.6g} rad/s) is less than {self.separation:g} times faster; "
                "use floquet()"
            )

    def flows(self, ps: PeriodicSystem) -> tuple[Any, ...]:
        """The compiled flows the method integrates: the reduced model's two, or the full
        equations' variational flow."""
        if self.method == "reduced":
            n = len(ps.parameters)
            return tuple(ReducedFlow(ps.system, n, self.tolerance, c) for c in (True, False))
        return (ps.flow(self.tolerance),)

    def analyse(
        self, ps: PeriodicSystem, flows: tuple[Any, ...] | None = None
    ) -> SlowFloquetResult:
        """The slow analysis of ``ps`` (see the module notes), with ``flows`` from
        :meth:`flows` (compiled here if not given)."""
        self.check(ps)
        flows = self.flows(ps) if flows is None else flows
        if self.method == "reduced":
            return self._reduced(ps, flows[0], flows[1])
        return self._scaled(ps, flows[0])

    def _reduced(self, ps: PeriodicSystem, full: Any, precession: Any) -> SlowFloquetResult:
        start = ps.rest[:2]
        conservative = not _dissipative(ps)
        model = periodic_floquet(full, ps.parameters, ps.period, start, conservative=conservative)
        if not model.converged:
            # No periodic motion: no exponent to bound (and the precession rates'
            # shooting, started where the model's failed, may overflow).
            sig = _pair(model.monodromy)
            return self._result(ps, sig[0], math.nan, sig[1], math.nan, reduced=model)
        limit = periodic_floquet(
            precession, ps.parameters, ps.period, list(model.orbit_start), conservative=conservative
        )
        sig, pro = _pair(model.monodromy), _pair(limit.monodromy)
        trace_error = abs(sig[0] - pro[0]) + 2.0 * model.margin
        product_error = 0.0 if conservative else abs(sig[1] - pro[1]) + 2.0 * model.margin
        product = 1.0 if conservative else sig[1]
        return self._result(
            ps, sig[0], trace_error, product, product_error, reduced=model, precession=limit
        )

    def _scaled(self, ps: PeriodicSystem, flow: VariationalFlow) -> SlowFloquetResult:
        w_n, w_s = self.modes.nutation_frequency, self.modes.slow_frequency
        k = ps.inertia_scale(w_n, w_s, self.separation)
        # The periodic motion hardly depends on J_e (it is the slow one): each run starts
        # its shooting from the motion found at the next coarser scale, a Newton step or
        # two nearer.  The coarsest goes first: its nutation is 4 times slower, so each of
        # the more Newton steps a start from the rest point needs takes a quarter of the
        # Taylor steps.
        runs: list[FloquetResult] = []
        for scale in (4.0 * k, 2.0 * k, k):
            scaled = replace(ps, parameters=(scale * ps.parameters[0], *ps.parameters[1:]))
            found = runs[-1] if runs and runs[-1].converged else None
            runs.append(scaled.floquet(flow, None if found is None else found.orbit_start))
        quadrupled, doubled, finest = runs
        scales = (k, 2.0 * k, 4.0 * k)
        pairs = [_slow_pair(r.monodromy) for r in (finest, doubled, quadrupled)]
        conservative = not _dissipative(ps)
        values, errors = [], []
        for column in (0, 1):
            ys = [p[column] for p in pairs]
            value = _at_unit_scale(scales, ys)
            values.append(value)
            errors.append(abs(value - _at_unit_scale(scales[:2], ys[:2])) + 2.0 * finest.margin)
        product, product_error = (1.0, 0.0) if conservative else (values[1], errors[1])
        return self._result(
            ps,
            values[0],
            errors[0],
            product,
            product_error,
            scaled=finest,
            doubled=doubled,
            quadrupled=quadrupled,
            inertia_scale=k,
        )

    def _result(
        self,
        ps: PeriodicSystem,
        trace: float,
        trace_error: float,
        product: float,
        product_error: float,
        **runs: Any,
    ) -> SlowFloquetResult:
        period = ps.period
        mu = _roots(trace, product)
        growth = self.modes.nutation_growth
        lam = max(math.log(abs(mu[0])) / period, growth)
        if math.isnan(trace_error):  # no periodic motion: no error bar
            lo = hi = math.nan
        else:
            lower, upper = _radius_range(trace, trace_error, product, product_error)
            lo = max(math.log(lower) / period, growth)
            hi = max(math.log(upper) / period, growth)
        return SlowFloquetResult(
            method=self.method,
            multipliers=mu,
            largest_exponent=lam,
            exponent_error=max(hi - lam, lam - lo),
            lower_exponent=lo,
            upper_exponent=hi,
            trace=trace,
            trace_error=trace_error,
            product=product,
            product_error=product_error,
            period=period,
            nutation_growth=growth,
            **runs,
        )


def _pair(m: NDArray[np.float64]) -> tuple[float, float]:
    """:math:`(\\sigma, \\pi)` of a 2×2 monodromy: its trace and determinant."""
    return float(m[0, 0] + m[1, 1]), float(m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0])


def _slow_pair(m: NDArray[np.float64]) -> tuple[float, float]:
    """:math:`(\\sigma, \\pi)` of the north-seeking pair of a 4×4 monodromy of the full
    equations: the two multipliers whose eigenvectors have the smallest rates for their
    angles (the nutation's rates are :math:`\\omega_n/\\omega_s` times larger)."""
    mu, vec = np.linalg.eig(m)
    ratio = np.linalg.norm(vec[2:], axis=0) / np.linalg.norm(vec[:2], axis=0)
    a, b = mu[np.argsort(ratio, kind="stable")[:2]]
    return float((a + b).real), float((a * b).real)


def _roots(trace: float, product: float) -> NDArray[np.complex128]:
    """The roots of :math:`\\mu^2 - \\sigma\\mu + \\pi`, largest modulus first."""
    root = cmath.sqrt(trace * trace - 4.0 * product)
    mu = np.array([(trace + root) / 2.0, (trace - root) / 2.0], dtype=complex)
    return mu[np.argsort(-np.abs(mu), kind="stable")]


def _radius_range(
    trace: float, trace_error: float, product: float, product_error: float
) -> tuple[float, float]:
    """The least and the largest spectral radius of :math:`\\mu^2 - \\sigma\\mu + \\pi`
    over the box :math:`|\\sigma - \\text{trace}| \\le \\text{trace\\_error}`,
    :math:`|\\pi - \\text{product}| \\le \\text{product\\_error}`.

    The radius is :math:`\\sqrt\\pi` while :math:`\\sigma^2 \\le 4\\pi` (a complex pair),
    then :math:`(|\\sigma| + \\sqrt{\\sigma^2 - 4\\pi})/2`: it grows with :math:`|\\sigma|`,
    and in :math:`\\pi` it falls to its least, :math:`|\\sigma|/2`, at :math:`\\pi =
    \\sigma^2/4`; so the extremes lie at the box's corners, at :math:`|\\sigma|` least,
    or on that curve.
    """
    s_lo = max(abs(trace) - trace_error, 0.0)
    s_hi = abs(trace) + trace_error
    p_lo, p_hi = max(product - product_error, 0.0), product + product_error
    radii = [max(abs(z) for z in _roots(s, p)) for s in (s_lo, s_hi) for p in (p_lo, p_hi)]
    if p_lo <= s_lo * s_lo / 4.0 <= p_hi:
        radii.append(s_lo / 2.0)
    return min(radii), max(radii)


def _at_unit_scale(scales: Sequence[float], values: Sequence[float]) -> float:
    r"""The polynomial through :math:`(s_i, y_i)` at :math:`s = 1` (Lagrange):

    .. math::

        y(1) = \sum_i y_i \prod_{j \ne i} \frac{1 - s_j}{s_i - s_j}.
    """
    total = 0.0
    for i, (s_i, y_i) in enumerate(zip(scales, values, strict=True)):
        weight = math.prod((1.0 - s_j) / (s_i - s_j) for j, s_j in enumerate(scales) if j != i)
        total += weight * y_i
    return total
