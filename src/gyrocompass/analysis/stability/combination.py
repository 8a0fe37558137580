r"""The combination tongues next to the direct resonance, located.

An excitation at :math:`\nu \approx \omega_n \pm \omega_s` is only :math:`\omega_s` from
the direct resonance at the nutation frequency, where the forced response is large
(:math:`c\varepsilon/|\nu - \omega_n|`, 1.4e-4 rad at 1e-3 m/s² of sway on the paper's
example).  The combination resonance is then between the modes of the motion linearised
about that forced periodic response, not about the rest point: the response's size
shifts the modes' frequencies (the nutation's by terms of second order in the response,
which the direct resonance's small denominator makes as large as the first-order
coupling), and the tongue moves with them.  First-order averaging about the rest point
(:mod:`gyrocompass.analysis.stability.vibration`) has the coupling right but not that
shift: on the paper's example it puts the sum tongue 45.6 widths too low at 1e-4 m/s²
of sway and 354 widths at 1e-3 m/s².

This module predicts the tongue by averaging about the forced response, and locates it
by Floquet analysis on the converged periodic motions:

1. :func:`forced_response`: the periodic response by harmonic balance (trigonometric
   collocation of the equations of motion at :math:`N` instants of a period, Newton's
   method with the exact Jacobian of the dual numbers, continued in amplitude from the
   rest point); it shares the equations with the Floquet engine, not its shooting.
2. :func:`response_exponents`: the characteristic exponents of the equations
   linearised about that response, :math:`\dot x = A(t)x`, by averaging: the Hill
   matrix :math:`H_{pq} = \hat A_{p-q} - ip\nu\,\delta_{pq}I` over the harmonics
   :math:`|p|, |q| \le M` of :math:`A(t)` (:math:`M = 1` is first-order averaging of
   the combination's coupling about the response, :math:`M = 2` adds the second
   order); its four eigenvalues whose eigenvectors lie mostly in the block
   :math:`p = 0` are the exponents.  The mean :math:`\hat A_0` alone gives the modes'
   frequencies :math:`\omega_n', \omega_s'` about the response, and the tongue's
   centre is near :math:`\nu = \omega_n' \pm \omega_s'`.
3. :func:`combination_tongue`: the predicted tongue (centre where the averaged growth
   is largest, edges where it falls to :data:`INSIDE` of that) beside the first-order
   one and the Floquet-located one (the same on the largest exponent of the periodic
   motion continued from the rest point; a frequency without a converged periodic
   motion counts as outside, never by the exponent of an unclosed orbit).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq, minimize_scalar

from gyrocompass.analysis.stability.bogolyubov import Tongue
from gyrocompass.analysis.stability.excitation import Excitation, ExcitationAxis
from gyrocompass.analysis.stability.periodic import TOLERANCE, PeriodicSystem
from gyrocompass.model import ComputationError, InputError, Scenario

__all__ = [
    "CombinationTongue",
    "ForcedResponse",
    "ResponseExponents",
    "combination_tongue",
    "forced_response",
    "response_exponents",
]

# Collocation instants per period: the response's k-th harmonic is of order a^k
# (a ~ 1e-4 rad), so 9 (harmonics up to 4) leave the truncation far below rounding.
SAMPLES = 9
MAX_NEWTON = 30
# Newton's method on the collocation stops one step after a step below this fraction of
# the response: next to the direct resonance its Jacobian's inverse is ~5e3 (1/(nu -
# omega_n) in units of the rates), so the residual's rounding (1e-13) leaves steps of
# ~1e-10 rad, 1e-5 of a 1.4e-5 rad response, however long it runs.
NEWTON_TOLERANCE = 1e-4
# Steps of w_s/16 the search for the tongue's centre marches (from 3 w_s beyond it).
MARCH = 96
# Amplitude steps of the continuation from the rest point (halved on a failure).
CONTINUATION_STEPS = 8
# The scan for a tongue: windows of 3 widths either side of the guess, and how far its
# largest growth must stand out of the window's median (the noise) to be the tongue
# (18 times for the Floquet exponents at 1e-4 m/s^2 on the paper's example, whose noise
# next to the direct resonance is 2e-10 1/s).
WINDOWS = 8
SIGNIFICANT = 8.0
# ... and reach this fraction of the growth first-order averaging gives at its centre
# (the coupling is right: 4.2e-9 against 4.12e-9 1/s at 1e-4 m/s^2, 4.6e-8 against
# 4.12e-8 at 1e-3; the averaging's noise alone passed SIGNIFICANT at 2.4e-11).
STRENGTH = 0.2
# A tongue's edges are where the growth falls to this fraction of its largest: the
# exponents' noise, from the periodic motion's rounding next to the direct resonance,
# is ~1e-10 1/s (Floquet and averaging alike; 4e-9 at the centre at 1e-4 m/s^2 on the
# paper's example), and the growth sqrt(1 - x^2) at x = 0.995 of the half-width is 0.1.
INSIDE = 0.1


@dataclass(frozen=True)
class ForcedResponse:
    """A periodic response by harmonic balance.

    Attributes
    ----------
    frequency, amplitude
        :math:`\\nu` (rad/s) and the excitation's amplitude.
    times
        The collocation instants :math:`t_j = jT/N`, s.
    states
        :math:`y(t_j)`, shape (N, 4).
    residual
        :math:`\\max|Dy - f(t, y)|` at the instants (D the spectral derivative).
    """

    frequency: float
    amplitude: float
    times: NDArray[np.float64]
    states: NDArray[np.float64]
    residual: float

    @property
    def start(self) -> NDArray[np.float64]:
        """:math:`y(0)`."""
        return np.asarray(self.states[0], dtype=float)


def _derivative_matrix(n: int, period: float) -> NDArray[np.float64]:
    """The spectral derivative on ``n`` (odd) equispaced instants of a period."""
    k = np.fft.fftfreq(n, d=1.0 / n)
    omega = 2.0 * math.pi / period
    d = np.fft.ifft(1j * k[:, None] * omega * np.fft.fft(np.eye(n), axis=0), axis=0)
    return np.asarray(d.real, dtype=float)


def forced_response(
    system: PeriodicSystem,
    *,
    samples: int = SAMPLES,
    start: ForcedResponse | None = None,
) -> ForcedResponse:
    """The periodic response of ``system`` by harmonic balance.

    From ``start`` (a response at a nearby frequency or amplitude) Newton's method is
    run at once; without it the amplitude is raised from zero in
    :data:`CONTINUATION_STEPS` steps, each started from the last.

    Raises
    ------
    ComputationError
        If Newton's method does not converge (no periodic response near the start, e.g.
        beyond a fold of the response curve).
    """
    if samples < 3 or samples % 2 == 0:
        raise InputError(f"samples must be an odd number >= 3; got {samples}")
    if system.excitation is None:
        raise InputError("forced_response needs a system shaken by one excitation")
    times = np.arange(samples) * system.period / samples
    d = _derivative_matrix(samples, system.period)
    if start is not None:
        return _collocate(system, times, d, np.array(start.states))
    states = np.tile(np.array(system.rest), (samples, 1))
    amp = system.excitation.amplitude
    done, step = 0.0, 1.0 / CONTINUATION_STEPS
    while done < 1.0:
        s = min(1.0, done + step)
        part = system.with_excitation(replace(system.excitation, amplitude=s * amp))
        try:
            states = _collocate(part, times, d, states).states
        except ComputationError:
            step *= 0.5
            if step < 1e-3:
                raise
            continue
        done = s
    return _collocate(system, times, d, states)


def _collocate(
    system: PeriodicSystem,
    times: NDArray[np.float64],
    d: NDArray[np.float64],
    states: NDArray[np.float64],
) -> ForcedResponse:
    n = len(times)
    y = states.copy()
    small = False
    for _ in range(MAX_NEWTON):
        f = np.empty((n, 4))
        jac = np.zeros((4 * n, 4 * n))
        for j, t in enumerate(times):
            f[j], a = system.jacobian(float(t), y[j])
            jac[4 * j : 4 * j + 4, 4 * j : 4 * j + 4] = -a
        jac += np.kron(d, np.eye(4))
        r = d @ y - f
        step = np.linalg.solve(jac, -r.ravel()).reshape(n, 4)
        y = y + step
        scale = float(np.max(np.abs(y - np.array(system.rest))[:, :2]))
        done, small = small, float(np.max(np.abs(step[:, :2]))) <= NEWTON_TOLERANCE * scale
        if done:
            f = np.array([system.jacobian(float(t), y[j])[0] for j, t in enumerate(times)])
            ex = system.excitation
            assert ex is not None
            return ForcedResponse(
                ex.angular_frequency,
                ex.amplitude,
                times,
                y,
                float(np.max(np.abs(d @ y - f))),
            )
    raise ComputationError(
        f"harmonic balance found no periodic response at nu = {system.fastest:.12g} rad/s "
        f"(Newton's method did not converge in {MAX_NEWTON} steps)"
    )


@dataclass(frozen=True)
class ResponseExponents:
    """The characteristic exponents about a forced response, by averaging.

    Attributes
    ----------
    exponents
        The four exponents (1/s), largest real part first, imaginary parts in
        :math:`(-\\nu/2, \\nu/2]`.
    growth_rate
        The largest real part, 1/s.
    nutation_frequency, slow_frequency
        :math:`\\omega_n', \\omega_s'`: the frequencies of the modes of the mean
        linearisation :math:`\\hat A_0` about the response, rad/s.
    """

    exponents: tuple[complex, complex, complex, complex]
    growth_rate: float
    nutation_frequency: float
    slow_frequency: float


def response_exponents(
    system: PeriodicSystem, response: ForcedResponse, *, harmonics: int = 2
) -> ResponseExponents:
    """The exponents of the equations linearised about ``response`` (module notes, 2)."""
    if harmonics < 1:
        raise InputError(f"harmonics must be >= 1; got {harmonics}")
    n = len(response.times)
    if n < 4 * harmonics + 1:
        raise InputError(
            f"harmonics {harmonics} need at least {4 * harmonics + 1} samples; got {n}"
        )
    nu = 2.0 * math.pi / system.period
    # Rates over the nutation frequency: the matrix is balanced, so that the exponents'
    # rounding is 1e-16 of nu rather than of nu^2.
    w = system.parameters[1] / system.parameters[0]
    scale = np.array([1.0, 1.0, w, w])
    jac = np.array(
        [
            system.jacobian(float(t), y)[1]
            for t, y in zip(response.times, response.states, strict=True)
        ]
    )
    jac = jac * scale[None, None, :] / scale[None, :, None]  # D^-1 A D
    coeff = np.fft.fft(jac, axis=0) / n  # coeff[k]: the harmonic e^{ik nu t}
    mean = coeff[0].real
    lam0 = np.linalg.eigvals(mean)
    lam0 = lam0[np.argsort(-np.abs(lam0.imag))]
    size = 2 * harmonics + 1
    hill = np.zeros((4 * size, 4 * size), dtype=complex)
    for a, p in enumerate(range(-harmonics, harmonics + 1)):
        for b, q in enumerate(range(-harmonics, harmonics + 1)):
            hill[4 * a : 4 * a + 4, 4 * b : 4 * b + 4] = coeff[(p - q) % n]
        hill[4 * a : 4 * a + 4, 4 * a : 4 * a + 4] -= 1j * p * nu * np.eye(4)
    lam, vec = np.linalg.eig(hill)
    centre = slice(4 * harmonics, 4 * harmonics + 4)
    weight = np.linalg.norm(vec[centre], axis=0) / np.linalg.norm(vec, axis=0)
    chosen = lam[np.argsort(-weight)[:4]]
    chosen = chosen[np.argsort(-chosen.real)]
    return ResponseExponents(
        exponents=(complex(chosen[0]), complex(chosen[1]), complex(chosen[2]), complex(chosen[3])),
        growth_rate=float(chosen[0].real),
        nutation_frequency=float(abs(lam0[0].imag)),
        slow_frequency=float(abs(lam0[2].imag)),
    )


@dataclass(frozen=True)
class CombinationTongue:
    """A combination tongue at one amplitude: where first-order averaging about the rest
    point puts it, where averaging about the forced response puts it, and where the
    Floquet analysis of the periodic motion finds it.

    Attributes
    ----------
    axis, amplitude, kind
        The excitation's axis and amplitude, ``"sum"`` (:math:`\\omega_n + \\omega_s`) or
        ``"difference"``.
    first_order
        The tongue of first-order averaging about the rest point (None if closed).
    predicted
        The tongue of averaging about the forced response (:func:`response_exponents`).
    floquet
        The tongue of the Floquet analysis: edges by bisection on the largest exponent
        of the converged periodic motion, centre where it is largest.
    nutation_frequency, slow_frequency
        :math:`\\omega_n', \\omega_s'` about the forced response at the predicted centre.
    """

    axis: str
    amplitude: float
    kind: str
    first_order: Tongue | None
    predicted: Tongue
    floquet: Tongue
    nutation_frequency: float
    slow_frequency: float

    @property
    def displacement(self) -> float:
        """(Floquet − first-order centre) in first-order widths."""
        if self.first_order is None:
            return math.nan
        return (self.floquet.centre - self.first_order.centre) / self.first_order.width

    @property
    def prediction_error(self) -> float:
        """(predicted − Floquet centre) in Floquet widths."""
        return (self.predicted.centre - self.floquet.centre) / self.floquet.width

    def to_dict(self) -> dict[str, object]:
        def tongue(t: Tongue | None) -> dict[str, float] | None:
            if t is None:
                return None
            return {
                "lower_rad_s": t.lower,
                "upper_rad_s": t.upper,
                "centre_rad_s": t.centre,
                "width_rad_s": t.width,
                "growth_rate_1_s": t.growth_rate,
            }

        return {
            "axis": self.axis,
            "amplitude": self.amplitude,
            "kind": self.kind,
            "first_order_about_rest": tongue(self.first_order),
            "averaged_about_response": tongue(self.predicted),
            "floquet": tongue(self.floquet),
            "displacement_first_order_widths": self.displacement,
            "prediction_error_floquet_widths": self.prediction_error,
            "nutation_frequency_about_response_rad_s": self.nutation_frequency,
            "slow_frequency_about_response_rad_s": self.slow_frequency,
        }


def combination_tongue(
    scenario: Scenario,
    axis: ExcitationAxis,
    amplitude: float,
    *,
    kind: Literal["sum", "difference"] = "sum",
    harmonics: int = 2,
    tolerance: float = TOLERANCE,
) -> CombinationTongue:
    """Locate the combination tongue :math:`\\nu \\approx \\omega_n \\pm \\omega_s` at
    ``amplitude`` (module notes).

    Raises
    ------
    InputError
        A bad axis, amplitude or kind; an instrument the averaging does not cover.
    ComputationError
        No forced response near the tongue (the amplitude is past the fold of the
        response curve there), no tongue in the averaging about the response, or a
        Floquet analysis whose periodic motion did not converge.
    """
    from gyrocompass.analysis.stability.vibration import vibration_analysis

    if kind not in ("sum", "difference"):
        raise InputError(f"kind must be 'sum' or 'difference'; got {kind!r}")
    if not (math.isfinite(amplitude) and amplitude > 0.0):
        raise InputError(f"amplitude must be a positive number; got {amplitude!r}")
    va = vibration_analysis(scenario, axis)
    sign = "+" if kind == "sum" else "−"
    res = va.resonance(f"combination (ω[nutation] {sign} ω[slow])")
    first = res.tongue(amplitude)
    w_n, w_s = va.nutation_frequency, va.slow_frequency
    nominal = w_n + w_s if kind == "sum" else w_n - w_s
    # The width the averaging would give at the rest point: the scale of the search.
    coupling = res.coefficients(res.frequency, amplitude).coupling
    width = 4.0 * math.sqrt(abs(coupling)) if coupling != 0.0 else 1e-9 * nominal
    ps = PeriodicSystem.of(scenario, Excitation(axis, amplitude, nominal))
    cache: dict[float, tuple[ResponseExponents, ForcedResponse]] = {}

    def about(nu: float) -> tuple[ResponseExponents, ForcedResponse]:
        if nu not in cache:  # from the response at the nearest frequency done
            near = min(cache, key=lambda f: abs(f - nu)) if cache else None
            sys_nu = ps.with_excitation(Excitation(axis, amplitude, nu))
            r = forced_response(sys_nu, start=None if near is None else cache[near][1])
            cache[nu] = (response_exponents(sys_nu, r, harmonics=harmonics), r)
        return cache[nu]

    def detuning(nu: float) -> float:
        """omega_n' +- omega_s' - nu, the modes about the response at nu."""
        e = about(nu)[0]
        return (
            e.nutation_frequency + (e.slow_frequency if kind == "sum" else -e.slow_frequency) - nu
        )

    # The centre is near the root of the detuning, bracketed by marching towards the
    # direct resonance from 3 omega_s beyond the nominal frequency, the response at each
    # frequency continued from the last: so it stays on the branch of small response,
    # which next to the resonance ends at a fold (at 1e-3 m/s^2 of sway before the
    # nominal frequency; a fixed-point iteration there diverged).
    toward = -1.0 if kind == "sum" else 1.0
    far = nominal - toward * 3.0 * w_s
    g_far = detuning(far)
    near = far
    for _ in range(MARCH):
        near, g_near = far, g_far
        far = near + toward * w_s / 16.0
        try:
            g_far = detuning(far)
        except ComputationError:
            raise ComputationError(
                f"the forced response ends (a fold) at nu = {near:.13g} rad/s before the "
                f"modes about it meet: no {kind} combination tongue on its branch"
            ) from None
        if g_far * g_near <= 0.0:
            break
    else:
        raise ComputationError(f"the modes about the response never meet near {nominal:.13g} rad/s")
    lo, hi = sorted((near, far))
    nu = brentq(detuning, lo, hi, xtol=1e-3 * width, rtol=1e-15)

    def averaged(f: float) -> float:
        try:
            return about(f)[0].growth_rate
        except ComputationError:  # past the fold of the response's branch
            return math.nan

    expected = res.coefficients(res.frequency, amplitude).growth_rate
    predicted = replace(_tongue(averaged, nu, width, expected), amplitude=amplitude)
    e, _ = about(predicted.centre)
    flow = ps.flow(tolerance)

    def exact(f: float) -> float:
        # NaN (outside) where there is no periodic motion: no exponent without one.
        return ps.with_excitation(Excitation(axis, amplitude, f)).floquet(flow).largest_exponent

    located = replace(_tongue(exact, predicted.centre, width, expected), amplitude=amplitude)
    return CombinationTongue(
        axis, amplitude, kind, first, predicted, located, e.nutation_frequency, e.slow_frequency
    )


def _tongue(
    measured: Callable[[float], float], guess: float, width: float, expected: float
) -> Tongue:
    """The tongue of the growth ``measured(nu)`` near ``guess``.

    Its centre is the largest of a scan at a twentieth of ``width``, in windows of 3
    widths from ``guess`` outwards, that stands out of the noise (:data:`SIGNIFICANT`)
    and reaches :data:`STRENGTH` of the ``expected`` growth, refined within a grid step;
    its edges are where the growth falls to :data:`INSIDE` of it, bracketed by stepping
    out from the centre and found by Brent's method.  (A scan, not a search assuming one
    peak: outside the tongue the growth is noise.)
    """
    seen: dict[float, float] = {}

    def growth(f: float) -> float:  # once per frequency: brentq must see the same values
        if f not in seen:
            seen[f] = measured(f)
        return seen[f]

    h = width / 20.0
    offsets = [0] + [sign * j for j in range(1, WINDOWS + 1) for sign in (1, -1)]
    for j in offsets:
        grid = guess + 60 * h * j + h * np.arange(-30, 31)
        values = np.array([growth(float(f)) for f in grid])
        if np.all(np.isnan(values)):
            continue
        k = int(np.nanargmax(values))
        # Outside a tongue the growth is noise: a window holds the tongue where its
        # largest stands out of its median by SIGNIFICANT times.
        noise = float(np.nanmedian(np.abs(values)))
        if values[k] > max(SIGNIFICANT * noise, STRENGTH * expected):
            centre = float(grid[k])
            break
    else:
        raise ComputationError(
            f"no tongue found within {(2 * WINDOWS + 1) * 3 * width:.3g} rad/s of "
            f"{guess:.13g} rad/s"
        )
    best = minimize_scalar(
        lambda f: -growth(f),
        bounds=(centre - h, centre + h),
        method="bounded",
        options={"xatol": 1e-3 * h},
    )
    if -float(best.fun) > values[k]:
        centre = float(best.x)
    peak = growth(centre)
    level = INSIDE * peak

    def inside(f: float) -> float:
        return growth(f) - level

    edges = []
    for direction in (-1.0, 1.0):
        near = centre
        for _ in range(2000):
            far = near + direction * h
            if not inside(far) > 0.0:
                break
            near = far
        else:
            raise ComputationError(f"the tongue at {centre:.13g} rad/s has no edge")
        a, b = sorted((near, far))
        # Where the growth is NaN (no periodic motion) the edge is taken half-way.
        if math.isnan(inside(far)):
            edges.append(0.5 * (a + b))
        else:
            edges.append(brentq(inside, a, b, xtol=1e-3 * h, rtol=1e-15))
    return Tongue(0.0, float(edges[0]), float(edges[1]), centre, peak)
