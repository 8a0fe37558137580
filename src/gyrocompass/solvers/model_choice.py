"""Which model a run uses: the full equations or the nutation-averaged model, and why.

``auto`` takes the averaged model where it is valid and saves time: the base's rates are
slow beside the nutation (:data:`MAX_RATE_RATIO`) and the nutation does not grow over the
run (:data:`MAX_NUTATION_GROWTH`, :func:`start_nutation_growth`); see docs/voyages.md.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from gyrocompass.equations import System
from gyrocompass.model import InputError, Scenario
from gyrocompass.solvers.averaged_system import Fields, averaged_state, voyage_system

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
    system = voyage_system(scenario)
    pars = system.parameters(scenario)
    fields = Fields(system, len(pars))
    y0 = system.initial_state(scenario)
    u, b = fields(averaged_state(y0), pars, 0.0)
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
    system = voyage_system(scenario)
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
