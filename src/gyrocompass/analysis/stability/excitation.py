r"""One harmonic of a periodically moving base, and the scenario it shakes.

An :class:`Excitation` is an acceleration of the roll centre (surge, sway, heave) or an
angular oscillation of the deck (roll, pitch, yaw) at the angular frequency
:math:`\nu`, added to a ship on a steady course and speed (:func:`excited`).  This
module also finds the common period of a base of several excitations
(:func:`base_period`) and the rest point of the quiet base (:func:`rest_point`), where
the search for the periodic motion starts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from fractions import Fraction
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.steady.equilibrium import equilibrium, tilt_balance
from gyrocompass.analysis.steady.linearise import Conditions
from gyrocompass.model import BaseMotion, Harmonic, InputError, Oscillation, Scenario

ExcitationAxis = Literal["surge", "sway", "heave", "roll", "pitch", "yaw"]
EXCITATION_AXES: tuple[str, ...] = ("surge", "sway", "heave", "roll", "pitch", "yaw")
LINEAR_AXES = ("surge", "sway", "heave")

# A base of several excitations repeats after a whole number of its longest period: at
# most this many (the cost of one Floquet analysis grows with the period).
MAX_MULTIPLE = 100


@dataclass(frozen=True)
class Excitation:
    r"""One harmonic of the base motion, :math:`A\sin(\nu t + \psi)`.

    Parameters
    ----------
    axis
        ``"surge"``, ``"sway"``, ``"heave"`` (an acceleration, amplitude in m/s²) or
        ``"roll"``, ``"pitch"``, ``"yaw"`` (an angle, amplitude in rad).
    amplitude
        :math:`A`.
    angular_frequency
        :math:`\nu`, rad/s.
    phase
        :math:`\psi`, rad.
    """

    axis: ExcitationAxis
    amplitude: float
    angular_frequency: float
    phase: float = 0.0

    def __post_init__(self) -> None:
        if self.axis not in EXCITATION_AXES:
            raise InputError(
                f"excitation.axis must be one of {', '.join(EXCITATION_AXES)}; got {self.axis!r}"
            )
        nu = float(self.angular_frequency)
        if not (math.isfinite(nu) and nu > 0.0):
            raise InputError(f"excitation.angular_frequency must be positive; got {nu:g} rad/s")
        self.base_term()  # validates the amplitude and phase with the model's rules

    @property
    def period(self) -> float:
        return 2.0 * math.pi / self.angular_frequency

    @property
    def angular(self) -> bool:
        """True for a deck oscillation (the amplitude is an angle)."""
        return self.axis not in LINEAR_AXES

    def base_term(self) -> Harmonic | Oscillation:
        """The model's harmonic or oscillation for this excitation."""
        if self.axis in LINEAR_AXES:
            return Harmonic(self.axis, self.amplitude, self.period, self.phase)  # type: ignore[arg-type]
        return Oscillation(self.axis, self.amplitude, self.period, self.phase)  # type: ignore[arg-type]


def excited(scenario: Scenario, excitation: Excitation) -> Scenario:
    """``scenario`` with its own harmonics and oscillations replaced by ``excitation``.

    Raises
    ------
    InputError
        If the ship does not keep a steady course and speed (legs, or a latitude that
        follows the voyage): the base motion is then not periodic.
    """
    base = scenario.base
    _check_steady_ship(base)
    term = excitation.base_term()
    harmonics = (term,) if isinstance(term, Harmonic) else ()
    oscillations = (term,) if isinstance(term, Oscillation) else ()
    return replace(scenario, base=replace(base, harmonics=harmonics, oscillations=oscillations))


def _check_steady_ship(base: BaseMotion) -> None:
    if base.legs or base.follow_latitude:
        raise InputError(
            "stability needs a periodic base: a ship on a steady course and speed "
            f"(no legs, follow_latitude = false); got {len(base.legs)} legs, "
            f"follow_latitude = {str(base.follow_latitude).lower()}"
        )


def base_period(base: BaseMotion, max_multiple: int = MAX_MULTIPLE) -> float:
    r"""The common period of the base's harmonics and deck oscillations, s.

    With the periods :math:`T_i` and the longest :math:`T_1`, each ratio
    :math:`T_i/T_1` is read as a fraction :math:`a_i/b_i` in lowest terms (to
    :math:`10^{-12}` relative: periods given in a scenario file as decimals are exact
    fractions up to rounding), and the base motion repeats after
    :math:`T = T_1\operatorname{lcm}(a_i)`, the shortest time holding a whole number of
    every period; :math:`T \le` ``max_multiple`` :math:`T_1` is required.

    Raises
    ------
    InputError
        ``"no periodic excitation"`` when the base has neither harmonics nor oscillations;
        or when the periods have no common period of at most ``max_multiple`` times the
        longest (a quasi-periodic base, which has no Floquet multipliers).
    """
    periods = [h.period for h in base.harmonics] + [o.period for o in base.oscillations]
    if not periods:
        raise InputError(
            "no periodic excitation: the Floquet exponent needs base.harmonics or "
            "base.oscillations; got neither"
        )
    longest = max(periods)
    multiple = 1
    for t in periods:
        # a/b with a <= max_multiple, so b is below max_multiple * longest / t.
        ratio = Fraction(t / longest).limit_denominator(math.ceil(max_multiple * longest / t))
        multiple = math.lcm(multiple, ratio.numerator)
        if abs(float(ratio) * longest - t) > 1e-12 * t or multiple > max_multiple:
            shown = ", ".join(f"{x:.9g} s" for x in periods)
            raise InputError(
                f"the base excitation periods ({shown}) have no common period of at most "
                f"{max_multiple} times the longest: the base motion is not periodic"
            )
    return longest * multiple


def quiet(scenario: Scenario) -> Scenario:
    """``scenario`` without harmonics or oscillations (its lever arm kept)."""
    return replace(scenario, base=replace(scenario.base, harmonics=(), oscillations=()))


def rest_point(scenario: Scenario) -> NDArray[np.float64]:
    r"""The steady state :math:`(\alpha^*, \beta^*, 0, 0)` of the quiet base.

    With a horizontal base rate it is :func:`~gyrocompass.analysis.steady.equilibrium`; on a
    laboratory base (no rate to point north) the azimuth is free, and the rest point is
    the initial azimuth with the tilt that balances the acceleration there.
    """
    cond = Conditions.of(quiet(scenario))
    if math.hypot(cond.rates[0], cond.rates[1]) > 0.0:
        eq = equilibrium(quiet(scenario))
        return np.array([eq.alpha, eq.beta, 0.0, 0.0])
    alpha = scenario.initial.alpha
    return np.array([alpha, tilt_balance(cond, alpha, cond.h), 0.0, 0.0])
