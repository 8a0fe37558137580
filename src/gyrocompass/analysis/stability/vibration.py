"""The gyrocompass on a vibrating base: the averaging method's instability boundaries
and the mean (rectified) error.

The equations are the generated :func:`gyrocompass.equations._generated.accelerations`
(the text every integrator runs), differentiated in
:mod:`gyrocompass.analysis.stability.vibration_linearisation`:
with the state :math:`y = (\\alpha, \\beta, \\dot\\alpha, \\dot\\beta)` and the base
quantities :math:`p = (\\boldsymbol\\omega_0, \\dot{\\boldsymbol\\omega}_0, \\mathbf a)`
(nine numbers, geographic axes),

.. math::

    \\dot y = f(y, p).

A harmonic excitation of the base, :math:`p = p^* + \\varepsilon\\operatorname{Re}(\\hat p
e^{i\\nu t})` about the steady base :math:`p^*`, acts twice.  It forces the motion: the
periodic response about the equilibrium :math:`y^*` is, to first order in
:math:`\\varepsilon`,

.. math::

    y = y^* + \\varepsilon\\operatorname{Re}(\\hat y e^{i\\nu t}), \\qquad
    (i\\nu I - A_0)\\hat y = f_p\\hat p, \\qquad A_0 = f_y(y^*, p^*).

And it modulates the coefficients: the variational equations about that periodic motion
are :math:`\\dot x = (A_0 + \\varepsilon A_1(t))x` with

.. math::

    A_1(t) = \\operatorname{Re}\\bigl(\\hat A e^{i\\nu t}\\bigr), \\qquad
    \\hat A = \\sum_k \\frac{\\partial f_y}{\\partial p_k}\\hat p_k
        + \\sum_i \\frac{\\partial f_y}{\\partial y_i}\\hat y_i :

the direct (parametric) term and the term of the response, of the same order in
:math:`\\varepsilon`.  :mod:`gyrocompass.analysis.stability.bogolyubov` averages that system.

The mean of the second order, :math:`y = y^* + \\varepsilon y_1 + \\varepsilon^2 y_2`,
:math:`\\dot y_2 = A_0y_2 + c(t)` with
:math:`c = \\tfrac12 f_{yy}y_1y_1 + f_{yp}y_1\\delta p + \\tfrac12 f_{pp}\\delta p\\,\\delta p`,
is driven by the constant part :math:`\\bar c` (the base acceleration times the
response, rectified): it shifts the mean position by :math:`-A_0^{-1}\\bar c` (the
intercardinal error of a vibrating base), and, before the slow north-seeking motion has
answered it, makes the spin axis precess at the rectified drift
:math:`\\dot q = -D^{-1}\\bar c_{\\ddot q}` (:math:`D` the gyroscopic block of
:math:`A_0`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.stability import bogolyubov as bg
from gyrocompass.analysis.stability.vibration_linearisation import (
    BASE_QUANTITIES,
    MODE_NAMES,
    Excitation,
    Linearisation,
    _unit_excitation,
    harmonic_excitation,
    oscillation_excitation,
)
from gyrocompass.equations import system
from gyrocompass.model import ComputationError, InputError, Scenario

__all__ = [
    "BASE_QUANTITIES",
    "MODE_NAMES",
    "BoundaryComparison",
    "DirectResonance",
    "EdgeErrors",
    "ExactEdges",
    "ExactExponent",
    "Excitation",
    "Linearisation",
    "PredictedBoundary",
    "RectifiedError",
    "VibrationAnalysis",
    "compare_with_exact",
    "edge_errors",
    "floquet_edges",
    "floquet_exponent",
    "harmonic_excitation",
    "oscillation_excitation",
    "predicted_boundaries",
    "rectified_error",
    "resonance_symbol",
    "vibration_analysis",
]


@dataclass(frozen=True)
class DirectResonance:
    """The forced response near :math:`\\nu = \\omega_n`, where the periodic motion about
    the steady state itself grows.

    Attributes
    ----------
    frequency
        :math:`\\omega_n`, rad/s.
    alpha_coefficient, beta_coefficient
        :math:`c` (rad/s per unit ε) with the forced amplitude
        :math:`\\approx c\\,\\varepsilon/|\\nu - \\omega_n|` near the resonance and the
        amplitude growing as :math:`c\\,\\varepsilon\\,t` at it.
    """

    frequency: float
    alpha_coefficient: float
    beta_coefficient: float

    def band(self, amplitude: float, limit: float) -> tuple[float, float]:
        """The frequencies where the first-order forced amplitude of the larger angle
        exceeds ``limit`` (rad) at ``amplitude``, rad/s."""
        half = max(self.alpha_coefficient, self.beta_coefficient) * amplitude / limit
        return self.frequency - half, self.frequency + half


@dataclass(frozen=True, eq=False)
class VibrationAnalysis:
    """Resonances of the gyrocompass under one harmonic base excitation.

    Attributes
    ----------
    scenario
        The steady scenario linearised about (its harmonics left out).
    axis
        The excited axis.
    linearisation
        Derivatives at the equilibrium.
    excitation
        :math:`\\hat p` per unit amplitude.
    response
        True if the periodic response enters the modulation (it should; ``False`` shows
        what leaving it out does).
    resonances
        The parametric and combination resonances (:class:`bogolyubov.Resonance`), up to
        the second harmonic.
    direct
        The direct resonance at the nutation frequency.
    nutation_frequency, slow_frequency
        :math:`\\omega_n, \\omega_s`, rad/s.
    """

    scenario: Scenario
    axis: str
    linearisation: Linearisation
    excitation: Excitation
    response: bool
    resonances: tuple[bg.Resonance, ...]
    direct: DirectResonance
    nutation_frequency: float
    slow_frequency: float

    def resonance(self, label: str) -> bg.Resonance:
        for r in self.resonances:
            if r.label == label:
                return r
        raise KeyError(
            f"no resonance {label!r}; have {', '.join(r.label for r in self.resonances)}"
        )

    def first_order(self) -> tuple[bg.Resonance, ...]:
        """The resonances of the first harmonic (the first approximation's)."""
        return tuple(r for r in self.resonances if r.harmonic == 1)


def vibration_analysis(
    scenario: Scenario, axis: str = "heave", *, response: bool = True
) -> VibrationAnalysis:
    """Averaging analysis of the gyrocompass under a harmonic base acceleration.

    Parameters
    ----------
    scenario
        Instrument, Earth and steady base; any harmonics in it are left out (they are
        what is analysed).
    axis
        ``"surge"``, ``"sway"`` or ``"heave"``: a harmonic acceleration along that ship
        axis, amplitudes ε in m/s²; ``"roll"``, ``"pitch"`` or ``"yaw"``: a harmonic
        oscillation of the deck about that axis (with the scenario's lever arm),
        amplitudes in rad.
    response
        Include the periodic response in the modulation of the coefficients.

    Returns
    -------
    VibrationAnalysis

    Raises
    ------
    InputError
        For an instrument with damping, friction or added inertias: the averaging rests on
        a conservative :math:`A_0` (imaginary eigenvalues), which these break; the
        Floquet analysis (:func:`~gyrocompass.analysis.stability.floquet`) covers them.
    """
    kind = system.instrument_kind(scenario.instrument)
    if kind != "plain":
        raise InputError(
            "vibration_analysis needs the conservative instrument of the paper (no damping, "
            f"friction or added inertias); got a {kind} instrument: use "
            "gyrocompass.analysis.stability.floquet for it"
        )
    quiet = replace(scenario, base=replace(scenario.base, harmonics=(), oscillations=()))
    p_hat = _unit_excitation(quiet, axis)
    lin = Linearisation.of(quiet)

    def harmonics(nu: float) -> Mapping[int, NDArray[np.complex128]]:
        return {1: 0.5 * lin.modulation(nu, p_hat(nu), response=response)}

    def second(nu: float) -> Mapping[int, NDArray[np.complex128]]:
        return lin.second_modulation(nu, p_hat(nu))

    # The coefficients to second order in the amplitude where the base quantities are
    # linear in it (an acceleration); a deck's attitude enters them nonlinearly, and
    # its second-order part is not derived: the first approximation only.
    complete = response and axis in ("surge", "sway", "heave")
    # On a laboratory base the azimuth is neutral: a double zero eigenvalue (a Jordan
    # block with the steady precession) that takes no part in the nutation's resonances.
    res = bg.resonances(
        lin.a0,
        harmonics,
        mode_names=MODE_NAMES[:1] if lin.laboratory else MODE_NAMES,
        max_order=2 if complete else 1,
        second=second if complete else None,
        neutral=2 if lin.laboratory else 0,
    )
    basis = res[0].basis
    w_n = basis.frequency(0)
    w_s = 0.0 if lin.laboratory else basis.frequency(2)
    forcing = basis.inverse[0] @ (lin.f_p @ p_hat(w_n))
    coeff = np.abs(basis.vectors[:2, 0] * forcing)
    return VibrationAnalysis(
        scenario=quiet,
        axis=axis,
        linearisation=lin,
        excitation=p_hat,
        response=response,
        resonances=res,
        direct=DirectResonance(w_n, float(coeff[0]), float(coeff[1])),
        nutation_frequency=w_n,
        slow_frequency=w_s,
    )


#: The short name of each mode in a resonance's symbol.
_MODE_SYMBOLS = {"nutation": "n", "slow": "s"}


def resonance_symbol(resonance: bg.Resonance) -> str:
    """The resonance in the chart's notation: ``"2ωn"``, ``"2ωs"``, ``"ωn+ωs"``,
    ``"(ωn−ωs)/2"`` (as :attr:`gyrocompass.analysis.stability.regions.Resonance.symbol`)."""
    a, b = (_MODE_SYMBOLS.get(s.rstrip("+-"), s.rstrip("+-")) for s in resonance.modes)
    if resonance.kind == "principal":
        core = f"2ω{a}"
    else:
        core = f"ω{a}{'+' if resonance.kind == 'combination (sum)' else '−'}ω{b}"
    if resonance.harmonic == 1:
        return core
    return (
        f"({core})/{resonance.harmonic}"
        if "+" in core or "−" in core
        else (f"{core}/{resonance.harmonic}")
    )


@dataclass(frozen=True)
class PredictedBoundary:
    """One tongue's boundary curves :math:`\\nu_\\pm(\\varepsilon)` for a chart.

    Attributes
    ----------
    label
        The resonance, e.g. ``"principal 2ω[nutation]"``.
    amplitudes
        :math:`\\varepsilon`: zero (the tongue's tip, at the resonance frequency), then
        those where the tongue is open.
    lower, upper
        :math:`\\nu_-` and :math:`\\nu_+`, rad/s.
    order
        The order of the averaging (1 or 2).
    symbol
        The resonance in the chart's notation (:func:`resonance_symbol`), e.g. ``"2ωn"``.
    """

    label: str
    amplitudes: tuple[float, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    order: int = 1
    symbol: str = ""

    @property
    def legend(self) -> str:
        """E.g. ``"averaging, first order: 2ωn"``."""
        which = {1: "first", 2: "second"}[self.order]
        return f"averaging, {which} order: {self.symbol or self.label}"

    def outline(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(frequencies, amplitudes) along the lower edge up and the upper edge down: the
        tongue as one curve, e.g. for ``gyrocompass.plots.BoundaryCurve``."""
        freq = np.array([*self.lower, *reversed(self.upper)])
        amp = np.array([*self.amplitudes, *reversed(self.amplitudes)])
        return freq, amp


def predicted_boundaries(
    analysis: VibrationAnalysis,
    amplitudes: Sequence[float],
    *,
    frequency_range: tuple[float, float] | None = None,
    order: int = 1,
) -> tuple[PredictedBoundary, ...]:
    """The averaging boundaries (``order`` 1 or 2) of every resonance of the first
    harmonic at each positive amplitude, from the tongue's tip at zero amplitude, for
    overlaying on a stability chart; resonances whose frequency lies outside
    ``frequency_range`` (rad/s) or whose tongue stays closed are left out, and so, for
    ``order=2``, are those whose second approximation is not derived (see
    :attr:`bogolyubov.Resonance.max_order`)."""
    if order not in (1, 2):
        raise InputError(f"order must be 1 or 2; got {order!r}")
    out = []
    for r in analysis.resonances:
        if frequency_range is not None and not (
            frequency_range[0] <= r.frequency <= frequency_range[1]
        ):
            continue
        if r.harmonic != 1 or order > r.max_order:
            continue
        rows = [(e, t) for e in amplitudes if e > 0.0 and (t := r.tongue(e, order)) is not None]
        if rows:
            out.append(
                PredictedBoundary(
                    r.label,
                    (0.0, *(e for e, _ in rows)),
                    (r.frequency, *(t.lower for _, t in rows)),
                    (r.frequency, *(t.upper for _, t in rows)),
                    order,
                    resonance_symbol(r),
                )
            )
    return tuple(out)


@dataclass(frozen=True)
class EdgeErrors:
    """A principal tongue's edges at one amplitude: exact (Floquet) and by averaging to
    first and second order.

    Attributes
    ----------
    amplitude
        :math:`\\varepsilon`.
    exact_lower, exact_upper
        The exact edges, rad/s (:func:`floquet_edges`).
    first, second
        The averaging's tongues, first and second order.
    """

    amplitude: float
    exact_lower: float
    exact_upper: float
    first: bg.Tongue
    second: bg.Tongue

    @property
    def first_error(self) -> float:
        """The larger of the first order's two edge errors, rad/s."""
        return max(
            abs(self.first.lower - self.exact_lower), abs(self.first.upper - self.exact_upper)
        )

    @property
    def second_error(self) -> float:
        """The larger of the second order's two edge errors, rad/s."""
        return max(
            abs(self.second.lower - self.exact_lower), abs(self.second.upper - self.exact_upper)
        )

    @property
    def shift(self) -> tuple[float, float]:
        """How far the second order moves the lower and the upper edge, rad/s."""
        return self.second.lower - self.first.lower, self.second.upper - self.first.upper


@dataclass(frozen=True)
class ExactEdges:
    """The exact edges of a principal tongue at one amplitude.

    Attributes
    ----------
    amplitude
        :math:`\\varepsilon`.
    lower, upper
        The frequencies where the two multipliers near :math:`-1` meet there, rad/s.
    evaluations
        Floquet analyses spent.
    """

    amplitude: float
    lower: float
    upper: float
    evaluations: int


def floquet_edges(
    scenario: Scenario, analysis: VibrationAnalysis, label: str, amplitude: float
) -> ExactEdges:
    """The exact edges of a principal tongue of the first harmonic (:math:`\\nu \\approx
    2\\omega`) by the Floquet engine.

    At such an edge the two multipliers that leave the unit circle meet at :math:`-1`:
    :math:`g(\\nu) = \\det(M(\\nu) + I)` changes sign there linearly (positive outside,
    where they are :math:`e^{\\pm i\\theta}`, negative inside, a real pair
    :math:`-r, -1/r`), so a root finder locates it to the rounding of :math:`\\nu`
    (:math:`M` taken in the modal basis of :math:`A_0`, where its entries are of one
    size).  Each edge is bracketed within a tenth of the first-order width of the
    first-order edge.

    Raises
    ------
    InputError
        If ``label`` is not a principal resonance of the first harmonic, or its tongue is
        closed at ``amplitude``.
    ComputationError
        If :math:`g` does not change sign within the bracket (the exact edge is
        elsewhere), or a Floquet analysis fails.
    """
    from scipy.optimize import brentq

    from gyrocompass.analysis.stability.floquet import floquet
    from gyrocompass.analysis.stability.periodic import Excitation

    r = analysis.resonance(label)
    if r.kind != "principal" or r.harmonic != 1:
        raise InputError(f"floquet_edges needs a principal tongue ν ≈ 2ω; got {label!r}")
    tongue = r.tongue(amplitude)
    if tongue is None:
        raise InputError(f"the tongue of {label} is closed at amplitude {amplitude:g}")
    v, v_inv = r.basis.vectors, r.basis.inverse
    count = 0

    def g(nu: float) -> float:
        nonlocal count
        count += 1
        res = floquet(scenario, Excitation(analysis.axis, amplitude, nu))  # type: ignore[arg-type]
        return float(np.linalg.det(v_inv @ (res.monodromy + np.eye(len(v))) @ v).real)

    edges = []
    for edge in (tongue.lower, tongue.upper):
        lo, hi = edge - 0.1 * tongue.width, edge + 0.1 * tongue.width
        g_lo, g_hi = g(lo), g(hi)
        if g_lo * g_hi >= 0.0:
            raise ComputationError(
                f"the exact edge of {label} near {edge:.12g} rad/s is not within 10% of "
                f"the predicted width ({tongue.width:.3g} rad/s) at amplitude {amplitude:g}"
            )
        edges.append(brentq(g, lo, hi, xtol=1e-13, rtol=4.0 * np.finfo(float).eps))
    return ExactEdges(amplitude, float(edges[0]), float(edges[1]), count)


def edge_errors(
    scenario: Scenario, analysis: VibrationAnalysis, label: str, amplitudes: Sequence[float]
) -> tuple[EdgeErrors, ...]:
    """The first- and second-order averaging's edges of a principal tongue against the
    exact ones (:func:`floquet_edges`) at each amplitude."""
    r = analysis.resonance(label)
    out = []
    for eps in amplitudes:
        exact = floquet_edges(scenario, analysis, label, eps)
        first, second = r.tongue(eps, 1), r.tongue(eps, 2)
        assert first is not None  # floquet_edges found it open
        if second is None:
            raise ComputationError(
                f"the second-order tongue of {label} is closed at amplitude {eps:g}"
            )
        out.append(EdgeErrors(eps, exact.lower, exact.upper, first, second))
    return tuple(out)


@dataclass(frozen=True)
class RectifiedError:
    """The mean effect of a harmonic base excitation at second order in its amplitude.

    Attributes
    ----------
    frequency, amplitude
        :math:`\\nu` (rad/s) and :math:`\\varepsilon`.
    mean_forcing
        :math:`\\varepsilon^2\\bar c` (4), the rectified part of the second-order forcing.
    offset
        :math:`(\\Delta\\alpha, \\Delta\\beta) = -[A_0^{-1}\\varepsilon^2\\bar c]_{1,2}`, rad:
        the shift of the mean position (the intercardinal error).
    drift
        :math:`(\\dot\\alpha, \\dot\\beta)`, rad/s: the precession the rectified torque
        starts from the equilibrium, before the north-seeking motion answers it.
    """

    frequency: float
    amplitude: float
    mean_forcing: tuple[float, float, float, float]
    offset: tuple[float, float]
    drift: tuple[float, float]


def rectified_error(
    analysis: VibrationAnalysis, frequency: float, amplitude: float
) -> RectifiedError:
    """Second-order averaging of the base acceleration times the response.

    .. math::

        \\bar c = \\tfrac14\\operatorname{Re}\\bigl[f_{yy}(\\hat y, \\bar{\\hat y})
            + 2f_{yp}(\\hat y, \\bar{\\hat p}) + f_{pp}(\\hat p, \\bar{\\hat p})\\bigr],

    the mean of :math:`\\tfrac12 f_{yy}y_1y_1 + f_{yp}y_1\\delta p + \\tfrac12
    f_{pp}\\delta p\\,\\delta p` with :math:`y_1 = \\operatorname{Re}(\\hat y e^{i\\nu t})`,
    :math:`\\delta p = \\operatorname{Re}(\\hat p e^{i\\nu t})`
    (:math:`\\langle\\operatorname{Re}(Xe^{i\\nu t})\\operatorname{Re}(Ye^{i\\nu t})\\rangle
    = \\tfrac12\\operatorname{Re}(X\\bar Y)`).
    """
    if not (math.isfinite(frequency) and frequency > 0.0):
        raise InputError(f"frequency must be a positive number of rad/s; got {frequency!r}")
    if not math.isfinite(amplitude):
        raise InputError(f"amplitude must be a finite number; got {amplitude!r}")
    lin, p_hat = analysis.linearisation, analysis.excitation(frequency)
    y_hat = lin.response(frequency, p_hat)
    c = (
        0.25
        * (
            np.einsum("rab,a,b->r", lin.f_yy, y_hat, y_hat.conj())
            + 2.0 * np.einsum("rak,a,k->r", lin.f_yp, y_hat, p_hat.conj())
            + np.einsum("rkl,k,l->r", lin.f_pp, p_hat, p_hat.conj())
        ).real
    )
    c = amplitude**2 * c
    offset = -np.linalg.solve(lin.a0, c)
    # The precession balancing the mean torque: D qdot + cbar_acc = 0 (q held at y*).
    drift = -np.linalg.solve(lin.a0[2:, 2:], c[2:])
    return RectifiedError(
        frequency=frequency,
        amplitude=amplitude,
        mean_forcing=(float(c[0]), float(c[1]), float(c[2]), float(c[3])),
        offset=(float(offset[0]), float(offset[1])),
        drift=(float(drift[0]), float(drift[1])),
    )


#: The largest Floquet exponent's real part (1/s) at excitation frequency ν (rad/s) and
#: amplitude ε, from an exact engine.
ExactExponent = Callable[[float, float], float]


@dataclass(frozen=True)
class BoundaryComparison:
    """A tongue by averaging beside the exact (Floquet) one at one amplitude.

    Attributes
    ----------
    label, amplitude
        The resonance and :math:`\\varepsilon`.
    predicted
        The averaging's tongue.
    exact_lower, exact_upper
        The exact boundaries, rad/s, by bisection to ``tolerance`` of the predicted width.
    exact_growth
        The exact largest exponent at the predicted centre, 1/s.
    """

    label: str
    amplitude: float
    predicted: bg.Tongue
    exact_lower: float
    exact_upper: float
    exact_growth: float

    @property
    def exact_width(self) -> float:
        return self.exact_upper - self.exact_lower

    @property
    def centre_difference(self) -> float:
        """(predicted − exact centre) / exact width."""
        exact_centre = 0.5 * (self.exact_lower + self.exact_upper)
        return (self.predicted.centre - exact_centre) / self.exact_width

    @property
    def width_difference(self) -> float:
        """(predicted − exact width) / exact width."""
        return (self.predicted.width - self.exact_width) / self.exact_width

    @property
    def growth_difference(self) -> float:
        """(predicted − exact growth at the centre) / exact growth."""
        return (self.predicted.growth_rate - self.exact_growth) / self.exact_growth


def compare_with_exact(
    resonance: bg.Resonance,
    amplitude: float,
    exact: ExactExponent,
    *,
    tolerance: float = 1e-4,
    threshold: float = 1e-4,
) -> BoundaryComparison:
    """Locate the exact boundaries of a predicted tongue by bisection.

    A frequency is inside the exact tongue where the exact exponent exceeds ``threshold``
    times the predicted largest growth (above the integration noise; since the growth
    rises like the square root of the distance from an edge, this moves an edge by
    about ``threshold²/2`` of the half-width).  Each edge is searched within a tenth of
    the predicted width either side of the predicted one, to ``tolerance`` of the width.

    Raises
    ------
    InputError
        If the predicted tongue is closed at ``amplitude``, or the exact exponent does not
        change sign across an edge's search interval (the edge is elsewhere).
    """
    tongue = resonance.tongue(amplitude)
    if tongue is None:
        raise InputError(f"the tongue of {resonance.label} is closed at amplitude {amplitude:g}")
    level = threshold * tongue.growth_rate

    def inside(nu: float) -> bool:
        return exact(nu, amplitude) > level

    edges = []
    for edge, sign in ((tongue.lower, -1.0), (tongue.upper, 1.0)):
        near, far = edge - sign * 0.1 * tongue.width, edge + sign * 0.1 * tongue.width
        if not inside(near) or inside(far):
            raise InputError(
                f"the exact edge of {resonance.label} near {edge:.12g} rad/s is not within "
                f"10% of the predicted width ({tongue.width:.3g} rad/s)"
            )
        while abs(far - near) > tolerance * tongue.width:
            mid = 0.5 * (near + far)
            near, far = (mid, far) if inside(mid) else (near, mid)
        edges.append(0.5 * (near + far))
    return BoundaryComparison(
        label=resonance.label,
        amplitude=amplitude,
        predicted=tongue,
        exact_lower=edges[0],
        exact_upper=edges[1],
        exact_growth=exact(tongue.centre, amplitude),
    )


def floquet_exponent(scenario: Scenario, axis: str) -> ExactExponent:
    """The exact engine for :func:`compare_with_exact`: the largest Floquet exponent of
    :func:`gyrocompass.analysis.stability.floquet.floquet` for ``axis`` at (ν, ε)."""
    from gyrocompass.analysis.stability.floquet import floquet
    from gyrocompass.analysis.stability.periodic import Excitation

    def exact(nu: float, amplitude: float) -> float:
        return floquet(scenario, Excitation(axis, amplitude, nu)).largest_exponent  # type: ignore[arg-type]

    return exact
