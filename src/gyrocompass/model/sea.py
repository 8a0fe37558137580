"""A sea state and the ship's response to it, as harmonics of the deck motion.

Unit-free numeric core (SI units, radians; frequencies in rad/s).

**Spectra** (:class:`Spectrum`, one-sided, m² s/rad): JONSWAP with significant height
:math:`H_s`, peak period :math:`T_p` and peak enhancement :math:`\\gamma`
(:math:`\\sigma = 0.07` below the peak, 0.09 above, scaled numerically so that
:math:`H_s = 4\\sqrt{m_0}` exactly); Pierson-Moskowitz, the fully developed sea of
:math:`H_s` alone (:math:`\\omega_p = (16\\alpha/5)^{1/4}\\sqrt{g/H_s}`,
:math:`\\alpha = 0.0081`); the ITTC two-parameter spectrum
:math:`S = 173 H_s^2 T_1^{-4}\\omega^{-5}\\exp(-691 T_1^{-4}\\omega^{-4})` of
:math:`H_s` and the mean period :math:`T_1` (its :math:`m_0 = 0.0626 H_s^2`, as
published); and a regular wave (one component of height :math:`H_s` and period
:math:`T_p`).

**Directions**: the wave heading :math:`\\beta` is the direction the waves travel,
relative to the ship's bow, as hydrodynamics codes (capytaine, WAMIT) take it: 0
following seas, 180° head seas, 90° waves travelling from starboard to port.
Directional spreading :math:`D(\\theta) \\propto \\cos^{2s}((\\theta - \\beta)/2)`
gives each component its own direction (drawn from :math:`D` with the seed; the single
summation method: one direction per frequency, so no two components share a frequency
and the sea stays Gaussian without phase locking).  The sea's heading relative to the
ship is held through the voyage.

**Encounter**: at the ship's speed :math:`U` a wave of frequency :math:`\\omega` is met
at :math:`\\omega_e = \\omega - \\omega^2 U\\cos\\beta/g` (deep water); in following
seas :math:`\\omega_e` may turn negative, the motion then runs backwards in the wave's
phase (its conjugate at :math:`|\\omega_e|`).

**Response** (:class:`Response`): per degree of freedom a response amplitude operator,
from a table (complex, at the encounter frequency and the wave heading) or parametric:
a second-order response :math:`H(\\omega_e) = 1/(1 - r^2 + 2i\\zeta r)`,
:math:`r = |\\omega_e|/\\omega_n`, to the wave's excitation: its slope
:math:`k = \\omega^2/g` per metre of amplitude times :math:`\\sin\\beta` (roll),
:math:`\\cos\\beta` (pitch), :math:`\\sin\\beta\\cos\\beta` (yaw), or its elevation
times 1 (heave), :math:`\\cos\\beta` (surge), :math:`\\sin\\beta` (sway), each times a
gain.  Long waves (:math:`r \\to 0`) give the quasi-static limit: the deck follows the
wave's slope, the ship its elevation.

**Synthesis** (:func:`sea_components`): random phases over ``components`` bins of
equal motion energy (:func:`bin_edges`), each component at a frequency drawn uniformly
in its bin, of amplitude :math:`\\sqrt{2 S(\\omega_i)\\Delta\\omega_i}`.  An equally
spaced grid of :math:`\\Delta\\omega` repeats after :math:`2\\pi/\\Delta\\omega`: not
to repeat within a run of :math:`T` it needs :math:`\\Delta\\omega \\le 2\\pi/T`
(:math:`2.9\\times10^{-4}` rad/s for 6 h, some 5000 components over a ship's band),
more than the deck-motion path carries (docs/seaway.md measures it).  The drawn
frequencies are incommensurate instead: the record never repeats exactly, and how
nearly it does is the largest autocorrelation at lags over the run, which
docs/seaway.md gives for the example.
The components enter the equations as :class:`~gyrocompass.model.Oscillation` (roll,
pitch, yaw) and :class:`~gyrocompass.model.Harmonic` accelerations
(:math:`-\\omega_e^2` times the displacement of surge, sway, heave): the same path as
``[[base.oscillations]]``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.model._checks import InputError, finite, non_negative, positive

#: Degrees of freedom of the ship's response, in the order of the tables.
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
ANGULAR_DOFS = ("roll", "pitch", "yaw")
SPECTRA = ("jonswap", "pierson-moskowitz", "ittc", "regular")
#: Phillips' constant of the Pierson-Moskowitz spectrum.
PM_ALPHA = 0.0081
#: Standard gravity for the dispersion relation of deep-water waves, m/s².
GRAVITY = 9.80665
#: The energy left out of the synthesis band, each side.
TAIL = 1e-3
#: Default number of components: 50 frequencies (each one oscillation per angular
#: degree of freedom and one harmonic per translational one).
COMPONENTS = 50
MAX_COMPONENTS = 400


def _pm_shape(w: NDArray[np.float64], wp: float) -> NDArray[np.float64]:
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        s = w**-5.0 * np.exp(-1.25 * (wp / w) ** 4)
    return np.where(w > 0.0, s, 0.0)


@dataclass(frozen=True)
class Spectrum:
    """A wave spectrum.

    Parameters
    ----------
    kind
        ``"jonswap"``, ``"pierson-moskowitz"``, ``"ittc"`` or ``"regular"``.
    hs
        Significant wave height :math:`H_s = 4\\sqrt{m_0}`, m (a regular wave: its
        height, crest to trough).
    tp
        Peak period, s (JONSWAP, regular; ITTC: instead of ``t1``, with
        :math:`T_p = 1.296\\,T_1`; Pierson-Moskowitz: none, it follows from ``hs``).
    gamma
        JONSWAP's peak enhancement factor (1 is Pierson-Moskowitz's shape).
    t1
        ITTC's mean period :math:`T_1 = 2\\pi m_0/m_1`, s.
    """

    kind: Literal["jonswap", "pierson-moskowitz", "ittc", "regular"]
    hs: float
    tp: float | None = None
    gamma: float = 3.3
    t1: float | None = None

    def __post_init__(self) -> None:
        if self.kind not in SPECTRA:
            raise InputError(f"sea.spectrum must be one of {', '.join(SPECTRA)}; got {self.kind!r}")
        object.__setattr__(self, "hs", positive("sea.hs", self.hs, "m"))
        object.__setattr__(self, "gamma", positive("sea.gamma", self.gamma))
        if self.kind == "pierson-moskowitz":
            for name in ("tp", "t1"):
                if getattr(self, name) is not None:
                    raise InputError(
                        f"sea.{name} is not used by the Pierson-Moskowitz spectrum (its peak "
                        f"follows from sea.hs); got {getattr(self, name):g} s"
                    )
        elif self.kind == "ittc":
            if (self.tp is None) == (self.t1 is None):
                raise InputError(
                    "sea.t1 (or sea.tp): the ITTC spectrum needs exactly one of t1 and tp; "
                    f"got {'both' if self.tp is not None else 'neither'}"
                )
        elif self.tp is None:
            raise InputError(f"sea.tp is required by the {self.kind} spectrum; got none")
        if self.tp is not None:
            object.__setattr__(self, "tp", positive("sea.tp", self.tp, "s"))
        if self.t1 is not None:
            if self.kind != "ittc":
                raise InputError(f"sea.t1 is used by the ITTC spectrum only; got {self.t1:g} s")
            object.__setattr__(self, "t1", positive("sea.t1", self.t1, "s"))
        if self.kind != "jonswap" and self.gamma != 3.3:
            raise InputError(f"sea.gamma is used by the JONSWAP spectrum only; got {self.gamma:g}")

    @property
    def peak_frequency(self) -> float:
        """:math:`\\omega_p`, rad/s."""
        if self.kind == "pierson-moskowitz":
            return float((16.0 * PM_ALPHA / 5.0) ** 0.25 * math.sqrt(GRAVITY / self.hs))
        if self.kind == "ittc" and self.t1 is not None:
            return (4.0 * 691.0 / 5.0) ** 0.25 / self.t1
        assert self.tp is not None
        return 2.0 * math.pi / self.tp

    def density(self, w: ArrayLike) -> NDArray[np.float64]:
        """:math:`S(\\omega)`, m² s/rad, at the frequencies ``w`` (rad/s); a regular
        wave has no density (see :meth:`band`)."""
        ww = np.asarray(w, dtype=float)
        wp = self.peak_frequency
        if self.kind == "regular":
            raise InputError("a regular wave has no spectral density")
        if self.kind == "ittc":
            t1 = (4.0 * 691.0 / 5.0) ** 0.25 / wp
            return np.asarray(
                173.0 * self.hs**2 / t1**4 * _pm_shape(ww, (691.0 / 1.25) ** 0.25 / t1)
            )
        shape = _pm_shape(ww, wp)
        if self.kind == "jonswap":
            sigma = np.where(ww <= wp, 0.07, 0.09)
            shape = shape * self.gamma ** np.exp(-((ww - wp) ** 2) / (2.0 * sigma**2 * wp**2))
        # Scaled on a fine quadrature so that hs = 4 sqrt(m0) holds exactly.
        grid = np.linspace(0.05 * wp, 20.0 * wp, 40001)
        ref = _pm_shape(grid, wp)
        if self.kind == "jonswap":
            sg = np.where(grid <= wp, 0.07, 0.09)
            ref = ref * self.gamma ** np.exp(-((grid - wp) ** 2) / (2.0 * sg**2 * wp**2))
        # The tail beyond 20 wp, ~ w^-5 / 4 of the integrand there, in closed form.
        m0 = float(np.trapezoid(ref, grid)) + 0.25 * grid[-1] ** -4
        return np.asarray(shape * (self.hs**2 / 16.0) / m0)

    def moment(self, n: int, w_max_factor: float = 20.0) -> float:
        """The spectral moment :math:`m_n = \\int \\omega^n S\\,d\\omega` (over
        :math:`0.05\\omega_p`-:math:`20\\omega_p`; the :math:`\\omega^{-5}` tail makes
        :math:`m_4` diverge), m² (rad/s)^n."""
        if self.kind == "regular":
            return self.hs**2 / 8.0 * self.peak_frequency**n
        wp = self.peak_frequency
        grid = np.linspace(0.05 * wp, w_max_factor * wp, 80001)
        return float(np.trapezoid(grid**n * self.density(grid), grid))

    def band(self) -> tuple[float, float]:
        """The frequencies (rad/s) between which all but :data:`TAIL` of the energy
        lies on each side."""
        wp = self.peak_frequency
        if self.kind == "regular":
            return wp, wp
        grid = np.linspace(0.05 * wp, 20.0 * wp, 80001)
        s = self.density(grid)
        cum = np.concatenate(([0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(grid))))
        cum /= cum[-1]
        lo, hi = np.interp([TAIL, 1.0 - TAIL], cum, grid)
        return float(lo), float(hi)


@dataclass(frozen=True)
class ParametricRao:
    """A degree of freedom's response as a damped oscillator driven by the wave.

    Parameters
    ----------
    period
        Natural period :math:`2\\pi/\\omega_n`, s.
    damping
        Damping ratio :math:`\\zeta`.
    gain
        Multiplies the wave's excitation (its slope, rad/m, for roll, pitch and yaw;
        its elevation, m/m, for heave, surge and sway).
    """

    period: float
    damping: float
    gain: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "period", positive("rao.period", self.period, "s"))
        object.__setattr__(self, "damping", positive("rao.damping", self.damping))
        object.__setattr__(self, "gain", finite("rao.gain", self.gain))


_DIRECTION = {
    "roll": lambda b: np.sin(b),
    "pitch": lambda b: np.cos(b),
    "yaw": lambda b: np.sin(b) * np.cos(b),
    "heave": lambda b: np.ones_like(b),
    "surge": lambda b: np.cos(b),
    "sway": lambda b: np.sin(b),
}


@dataclass(frozen=True)
class RaoTable:
    """A tabulated response amplitude operator of the degrees of freedom it names.

    Parameters
    ----------
    frequency
        Encounter frequencies, rad/s, increasing.
    headings
        Wave headings of the table's blocks, rad (one value: the table holds at every
        heading).
    values
        ``dof -> complex array (len(headings), len(frequency))``: amplitude per metre of
        wave amplitude (rad/m or m/m) with its phase, in this package's axes (roll
        starboard down, pitch bow up, yaw bow to starboard, sway to starboard).
    source
        Where the table came from (a file name), for messages and the scenario writer.

    Notes
    -----
    Linear in frequency and heading between the rows; zero outside the frequencies.
    """

    frequency: tuple[float, ...]
    headings: tuple[float, ...]
    values: dict[str, tuple[tuple[complex, ...], ...]] = field(hash=False)
    source: str = ""

    def __call__(self, dof: str, we: NDArray[np.float64], beta: NDArray[np.float64]) -> NDArray:
        if dof not in self.values:
            return np.zeros(len(we), dtype=complex)
        f = np.asarray(self.frequency)
        table = np.asarray(self.values[dof], dtype=complex)
        per_heading = np.array(
            [
                np.interp(we, f, row.real, 0.0, 0.0) + 1j * np.interp(we, f, row.imag, 0.0, 0.0)
                for row in table
            ]
        )
        if len(self.headings) == 1:
            return np.asarray(per_heading[0])
        h = np.asarray(self.headings)
        b = np.mod(beta, 2.0 * math.pi)
        out = np.empty(len(we), dtype=complex)
        for i in range(len(we)):
            out[i] = np.interp(b[i], h, per_heading[:, i].real) + 1j * np.interp(
                b[i], h, per_heading[:, i].imag
            )
        return out


Rao = ParametricRao | RaoTable


@dataclass(frozen=True)
class Response:
    """The ship's response: an RAO per degree of freedom (those not given stay still).

    Parameters
    ----------
    raos
        ``(dof, rao)`` pairs, ``dof`` one of :data:`DOFS`.
    """

    raos: tuple[tuple[str, Rao], ...] = ()

    def __post_init__(self) -> None:
        seen = set()
        for dof, _ in self.raos:
            if dof not in DOFS:
                raise InputError(
                    f"sea.rao: a degree of freedom must be one of {', '.join(DOFS)}; got {dof!r}"
                )
            if dof in seen:
                raise InputError(f"sea.rao.{dof} is given twice")
            seen.add(dof)

    @property
    def dofs(self) -> tuple[str, ...]:
        return tuple(d for d in DOFS if d in dict(self.raos))

    def transfer(
        self, dof: str, w: NDArray[np.float64], we: NDArray[np.float64], beta: NDArray[np.float64]
    ) -> NDArray[np.complex128]:
        """The complex RAO of ``dof`` at wave frequencies ``w``, encounter frequencies
        ``we`` and headings ``beta`` (per metre of wave amplitude)."""
        rao = dict(self.raos).get(dof)
        if rao is None:
            return np.zeros(len(w), dtype=complex)
        if isinstance(rao, RaoTable):
            return np.asarray(rao(dof, np.abs(we), beta), dtype=complex)
        r = np.abs(we) * rao.period / (2.0 * math.pi)
        h = 1.0 / (1.0 - r**2 + 2j * rao.damping * r)
        excitation = w**2 / GRAVITY if dof in ANGULAR_DOFS else np.ones_like(w)
        return np.asarray(rao.gain * excitation * _DIRECTION[dof](beta) * h, dtype=complex)


@dataclass(frozen=True)
class SeaState:
    """A sea state met by the ship.

    Parameters
    ----------
    spectrum
        The waves.
    heading
        :math:`\\beta`, the direction the waves travel relative to the bow, rad (0
        following, :math:`\\pi` head seas).
    response
        The ship's RAOs.
    spreading
        :math:`s` of the :math:`\\cos^{2s}` spreading (0: long-crested).
    seed
        The random phases', frequencies' and directions' seed.
    components
        Number of frequency components.
    """

    spectrum: Spectrum
    heading: float
    response: Response
    spreading: float = 0.0
    seed: int = 0
    components: int = COMPONENTS

    def __post_init__(self) -> None:
        object.__setattr__(self, "heading", finite("sea.heading", self.heading))
        object.__setattr__(self, "spreading", non_negative("sea.spreading", self.spreading))
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise InputError(f"sea.seed must be a non-negative integer; got {self.seed!r}")
        c = self.components
        if isinstance(c, bool) or not isinstance(c, int) or not 1 <= c <= MAX_COMPONENTS:
            raise InputError(
                f"sea.components must be an integer from 1 to {MAX_COMPONENTS}; got {c!r}"
            )
        if self.spectrum.kind == "regular" and (c != 1 or self.spreading != 0.0):
            raise InputError(
                "sea.components: a regular wave is one long-crested component "
                f"(components = 1, spreading = 0); got {c} and {self.spreading:g}"
            )
        if not self.response.raos:
            raise InputError("sea.rao: the ship needs a response of at least one degree of freedom")


@dataclass(frozen=True)
class SeaComponents:
    """The sea's components and the ship's response to them.

    Attributes
    ----------
    frequency, bin_width, amplitude, phase, direction
        Per component: wave frequency :math:`\\omega_i` (rad/s), its bin
        :math:`\\Delta\\omega` (rad/s), wave amplitude :math:`a_i` (m), random phase
        (rad) and direction of travel relative to the bow (rad).
    encounter
        :math:`\\omega_{e,i}`, rad/s (may be negative in following seas).
    response
        ``dof -> complex amplitude`` of the motion (rad or m):
        :math:`x(t) = \\sum_i \\operatorname{Re}(c_i e^{i\\omega_{e,i}t})`.
    """

    frequency: NDArray[np.float64]
    bin_width: NDArray[np.float64]
    amplitude: NDArray[np.float64]
    phase: NDArray[np.float64]
    direction: NDArray[np.float64]
    encounter: NDArray[np.float64]
    response: dict[str, NDArray[np.complex128]]

    def series(self, dof: str, t: ArrayLike) -> NDArray[np.float64]:
        """The motion of ``dof`` at the times ``t`` (rad or m)."""
        tt = np.asarray(t, dtype=float)
        c = self.response[dof]
        out = np.zeros_like(tt)
        for ci, wi in zip(c, self.encounter, strict=True):
            out += (ci * np.exp(1j * wi * tt)).real
        return out

    def elevation(self, t: ArrayLike) -> NDArray[np.float64]:
        """The wave elevation at the roll centre, m (a ship at rest: wave frequencies)."""
        tt = np.asarray(t, dtype=float)
        out = np.zeros_like(tt)
        for a, w, p in zip(self.amplitude, self.frequency, self.phase, strict=True):
            out += a * np.cos(w * tt + p)
        return out

    def variance(self, dof: str) -> float:
        """The motion's variance, :math:`\\sum |c_i|^2/2`."""
        return float(0.5 * np.sum(np.abs(self.response[dof]) ** 2))


def _spread_cdf(s: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The cumulative distribution of :math:`\\cos^{2s}(\\theta/2)` on :math:`(-\\pi, \\pi)`:
    its grid of offsets and its values there, from 0 to 1."""
    grid = np.linspace(-math.pi, math.pi, 4001)
    d = np.cos(grid / 2.0) ** (2.0 * s)
    cdf = np.concatenate(([0.0], np.cumsum(0.5 * (d[1:] + d[:-1]) * np.diff(grid))))
    return grid, cdf / cdf[-1]


def _spread(rng: np.random.Generator, s: float, n: int) -> NDArray[np.float64]:
    """``n`` offsets drawn from :math:`\\cos^{2s}(\\theta/2)` on :math:`(-\\pi, \\pi)`."""
    if s == 0.0:
        return np.zeros(n)
    grid, cdf = _spread_cdf(s)
    return np.asarray(np.interp(rng.random(n), cdf, grid))


#: Directions over which the bins' weighting averages a spread sea: the midpoints of
#: this many intervals of equal probability of the spreading.
BIN_DIRECTIONS = 64


def _directions(s: float) -> NDArray[np.float64]:
    """Offsets from the mean heading standing for the spreading, each with the same
    weight (one, the mean heading itself, for a long-crested sea)."""
    if s == 0.0:
        return np.zeros(1)
    grid, cdf = _spread_cdf(s)
    levels = (np.arange(BIN_DIRECTIONS) + 0.5) / BIN_DIRECTIONS
    return np.asarray(np.interp(levels, cdf, grid))


def bin_edges(sea: SeaState, speed: float) -> NDArray[np.float64]:
    """The ``components + 1`` edges (wave frequencies, rad/s) of bins of equal energy of
    the degrees of freedom's motion, each normalised by its variance and summed,
    between the frequencies that leave :data:`TAIL` of it out on each side: the
    components go where the ship moves, every degree of freedom getting its share, so
    that a lightly damped roll resonance is resolved as finely as the wave's peak.

    In a spread sea the motion is averaged over the spreading (:func:`_directions`):
    waves from other directions are met at other encounter frequencies and move the
    ship by other amounts, and a band chosen at the mean heading alone would leave
    their share out (a third of the roll of ``examples/seaway.toml``)."""
    return _bin_edges(replace(sea, seed=0), speed)  # the bins do not depend on the seed


@functools.lru_cache(maxsize=64)
def _bin_edges(sea: SeaState, speed: float) -> NDArray[np.float64]:
    spec = sea.spectrum
    wp = spec.peak_frequency
    grid = np.linspace(0.05 * wp, 20.0 * wp, 20001)
    s = spec.density(grid)
    motion = {dof: np.zeros_like(grid) for dof in sea.response.dofs}
    for offset in _directions(sea.spreading):
        beta = np.full_like(grid, sea.heading + offset)
        we = grid - grid**2 * speed * np.cos(beta) / GRAVITY
        for dof in motion:
            motion[dof] += s * np.abs(sea.response.transfer(dof, grid, we, beta)) ** 2
    total = np.zeros_like(grid)
    for r in motion.values():
        if np.any(r > 0.0):
            total += r / float(np.trapezoid(r, grid))
    if not np.any(total > 0.0):
        total = s
    cum = np.concatenate(([0.0], np.cumsum(0.5 * (total[1:] + total[:-1]) * np.diff(grid))))
    cum /= cum[-1]
    levels = np.linspace(TAIL, 1.0 - TAIL, sea.components + 1)
    edges = np.asarray(np.interp(levels, cum, grid))
    edges.setflags(write=False)  # shared by every caller of the cache
    return edges


def sea_components(sea: SeaState, speed: float) -> SeaComponents:
    """The components of ``sea`` met at ``speed`` (m/s), seeded (see the module notes)."""
    rng = np.random.default_rng(sea.seed)
    spec = sea.spectrum
    n = sea.components
    if spec.kind == "regular":
        w = np.array([spec.peak_frequency])
        dw = np.array([0.0])
        a = np.array([spec.hs / 2.0])
        phase = np.array([0.0])
    else:
        edges = bin_edges(sea, speed)
        dw = np.diff(edges)
        w = edges[:-1] + dw * rng.random(n)
        a = np.sqrt(2.0 * spec.density(w) * dw)
        phase = rng.uniform(0.0, 2.0 * math.pi, n)
    direction = sea.heading + _spread(rng, sea.spreading, len(w))
    we = w - w**2 * speed * np.cos(direction) / GRAVITY
    response = {}
    for dof in sea.response.dofs:
        h = sea.response.transfer(dof, w, we, direction)
        response[dof] = np.asarray(h * a * np.exp(1j * phase), dtype=complex)
    return SeaComponents(w, dw, a, phase, direction, we, response)


@dataclass(frozen=True)
class Line:
    """One harmonic of a degree of freedom's motion, :math:`A\\sin(\\nu t + \\psi)`
    (rad or m; an acceleration, m/s², for surge, sway and heave once
    :func:`deck_lines` has made it one)."""

    dof: str
    amplitude: float
    angular_frequency: float
    phase: float


#: Components met at below this encounter frequency (rad/s, a period over a day) are
#: left out: they would be a constant tilt or offset, not a motion.
MIN_ENCOUNTER = 2.0 * math.pi / 86400.0


def deck_lines(
    frequencies: NDArray[np.float64], response: dict[str, NDArray[np.complex128]]
) -> tuple[Line, ...]:
    """The motion :math:`\\sum_i\\operatorname{Re}(c_i e^{i\\omega_i t})` of each degree of
    freedom as sine lines, translations turned into accelerations
    (:math:`-\\omega_i^2 c_i`); lines of zero amplitude and near-zero frequency left out."""
    out: list[Line] = []
    for dof in DOFS:
        if dof not in response:
            continue
        for c, w in zip(response[dof], frequencies, strict=True):
            if abs(w) < MIN_ENCOUNTER:
                continue
            # Re(c e^{iwt}) = Re(conj(c) e^{i|w|t}) for w < 0.
            cc = complex(c) if w > 0 else complex(c).conjugate()
            if dof not in ANGULAR_DOFS:
                cc = -(w * w) * cc
            amp = abs(cc)
            if amp == 0.0:
                continue
            # |c| cos(x + arg c) = |c| sin(x + arg c + pi/2)
            phase = math.remainder(math.atan2(cc.imag, cc.real) + math.pi / 2.0, 2.0 * math.pi)
            out.append(Line(dof, amp, abs(float(w)), phase))
    return tuple(out)


@dataclass(frozen=True)
class RecordedMotion:
    """A motion log's harmonic content: the lines of its trigonometric interpolant.

    Parameters
    ----------
    lines
        The kept lines (angles rad; surge, sway, heave as accelerations m/s²).
    duration
        The log's length, s; the runs it drives must not be longer (beyond it the
        interpolant repeats the log).
    kept
        Per degree of freedom, the fraction of the log's variance (about its mean) that
        the lines hold.
    source
        The file the log came from.
    components
        The most lines kept per degree of freedom.
    """

    lines: tuple[Line, ...]
    duration: float
    kept: tuple[tuple[str, float], ...]
    source: str = ""
    components: int = COMPONENTS


#: Relative amplitude below which a log's Fourier line is left out.
RECORD_FLOOR = 1e-6


def record_lines(
    t: NDArray[np.float64],
    channels: dict[str, NDArray[np.float64]],
    components: int,
    acceleration: Sequence[str] = (),
) -> tuple[tuple[Line, ...], tuple[tuple[str, float], ...]]:
    """The strongest ``components`` Fourier lines of each channel of a uniformly sampled
    log (its mean removed: a constant list or trim is not a motion; lines below
    :data:`RECORD_FLOOR` of the largest left out), as sine lines of
    the channel's quantity (``acceleration`` names the translational channels that
    are accelerations already; others are displacements, turned into accelerations).

    Returns the lines and the fraction of each channel's variance they keep."""
    n = len(t)
    step = float(t[1] - t[0])
    freqs = 2.0 * math.pi * np.fft.rfftfreq(n, step)
    lines: list[Line] = []
    kept: list[tuple[str, float]] = []
    for dof in DOFS:
        if dof not in channels:
            continue
        x = channels[dof] - float(np.mean(channels[dof]))
        spec = np.fft.rfft(x)
        # Complex amplitude of each line: x = sum Re(c_k e^{i w_k t}).
        c = 2.0 * spec / n
        if n % 2 == 0:
            c[-1] /= 2.0
        c[0] = 0.0
        power = np.abs(c) ** 2
        total = float(np.sum(power))
        order = np.argsort(power)[::-1][:components]
        # Lines below a millionth of the largest line's amplitude are the sampling's
        # rounding, not a motion.
        order = order[power[order] > RECORD_FLOOR**2 * float(np.max(power))]
        kept.append((dof, float(np.sum(power[order]) / total) if total > 0.0 else 1.0))
        # The run's time 0 is the log's first sample.
        cs = c[order]
        response = {dof: cs}
        if dof in acceleration:
            # An acceleration already: undo deck_lines' -w^2.
            response = {dof: -cs / freqs[order] ** 2}
        lines += deck_lines(np.asarray(freqs[order], dtype=np.float64), response)
    return tuple(lines), tuple(kept)
