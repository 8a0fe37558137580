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
from gyrocompass.model import InputError, Scenario

__all__ = [
    "BASE_QUANTITIES",
    "MODE_NAMES",
    "BoundaryComparison",
    "DirectResonance",
    "ExactExponent",
    "Excitation",
    "Linearisation",
    "PredictedBoundary",
    "RectifiedError",
    "VibrationAnalysis",
    "compare_with_exact",
    "floquet_exponent",
    "harmonic_excitation",
    "oscillation_excitation",
    "predicted_boundaries",
    "rectified_error",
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

    # The coefficients are kept to first order in the amplitude: the first approximation.
    res = bg.resonances(lin.a0, harmonics, mode_names=MODE_NAMES, max_order=1)
    basis = res[0].basis
    w_n, w_s = basis.frequency(0), basis.frequency(2)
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


@dataclass(frozen=True)
class PredictedBoundary:
    """One tongue's boundary curves :math:`\\nu_\\pm(\\varepsilon)` for a chart.

    Attributes
    ----------
    label
        The resonance, e.g. ``"principal 2ω[nutation]"``.
    amplitudes
        :math:`\\varepsilon` where the tongue is open.
    lower, upper
        :math:`\\nu_-` and :math:`\\nu_+`, rad/s.
    """

    label: str
    amplitudes: tuple[float, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]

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
) -> tuple[PredictedBoundary, ...]:
    """The first-order averaging boundaries of every resonance at each amplitude, for
    overlaying on a stability chart; resonances whose frequency lies outside
    ``frequency_range`` (rad/s) or whose tongue stays closed are left out."""
    out = []
    for r in analysis.resonances:
        if frequency_range is not None and not (
            frequency_range[0] <= r.frequency <= frequency_range[1]
        ):
            continue
        if r.harmonic != 1:
            continue
        rows = [(e, t) for e in amplitudes if (t := r.tongue(e)) is not None]
        if rows:
            out.append(
                PredictedBoundary(
                    r.label,
                    tuple(e for e, _ in rows),
                    tuple(t.lower for _, t in rows),
                    tuple(t.upper for _, t in rows),
                )
            )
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
