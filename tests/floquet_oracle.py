"""An independent Floquet computation for the averaging tests.

The full nonlinear equations (the generated accelerations) with a harmonic base
acceleration are integrated with SciPy's DOP853; the periodic orbit is found by Newton
shooting from the equilibrium, and the monodromy matrix is integrated along it with the
Jacobian taken by complex-step differentiation of those accelerations (exact to
rounding).  The direction of the excitation is written out here from the conventions
(course clockwise from north; surge along the track, sway to starboard, heave up).
Nothing here uses the averaging's modules: not its excitation vectors, its forced
response, its modal coupling, nor the dual numbers of ``analysis.steady.linearise`` that its
Jacobians come from; only the equations' frozen inputs (``Conditions``) and the
equilibrium the shooting starts from.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import solve_ivp

from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.analysis.steady.linearise import Conditions
from gyrocompass.model import Scenario

#: Imaginary step of the complex-step derivative: far below any rounding of the state.
_STEP = 1e-30


@dataclass(frozen=True)
class Floquet:
    multipliers: np.ndarray
    exponent: float  # largest real part of log(multiplier)/T, 1/s
    orbit_start: np.ndarray


def direction(course: float, axis: str) -> np.ndarray:
    """Unit vector (east, north, up) of a translational excitation on ``course``."""
    east, north = math.sin(course), math.cos(course)  # along the track
    return {
        "surge": np.array([east, north, 0.0]),
        "sway": np.array([north, -east, 0.0]),  # the track turned 90 deg clockwise
        "heave": np.array([0.0, 0.0, 1.0]),
    }[axis]


def jacobian(cond: Conditions, y: np.ndarray) -> np.ndarray:
    """d(alpha', beta', alpha'', beta'')/d(alpha, beta, alpha', beta') by complex steps."""
    a = np.zeros((4, 4))
    a[0, 2] = a[1, 3] = 1.0
    for j in range(4):
        yc = [complex(v) for v in y]
        yc[j] += 1j * _STEP
        acc = cond.accelerations(cmath, yc)
        a[2, j], a[3, j] = acc[0].imag / _STEP, acc[1].imag / _STEP
    return a


def floquet(scenario: Scenario, axis: str, nu: float, amplitude: float) -> Floquet:
    """The Floquet multipliers of the periodic motion under ``amplitude`` sin(nu t) of
    base acceleration along ``axis``."""
    quiet = replace(scenario, base=replace(scenario.base, harmonics=()))
    cond = Conditions.of(quiet)
    eq = equilibrium(quiet)
    along = direction(quiet.base.course, axis)
    period = 2.0 * math.pi / nu
    a_star = np.array(cond.acceleration)

    def frozen(t: float) -> Conditions:
        acc = a_star + amplitude * math.sin(nu * t) * along
        return replace(cond, acceleration=tuple(float(x) for x in acc))

    def rhs(t: float, z: np.ndarray) -> np.ndarray:
        y, phi = z[:4], z[4:].reshape(4, 4)
        c = frozen(t)
        acc = c.accelerations(math, y)
        return np.concatenate([[y[2], y[3], acc[0], acc[1]], (jacobian(c, y) @ phi).ravel()])

    def shoot(y0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        z0 = np.concatenate([y0, np.eye(4).ravel()])
        sol = solve_ivp(rhs, (0.0, period), z0, method="DOP853", rtol=1e-13, atol=1e-16)
        return sol.y[:4, -1], sol.y[4:, -1].reshape(4, 4)

    y0 = np.array([eq.alpha, eq.beta, 0.0, 0.0])
    for _ in range(6):
        y1, phi = shoot(y0)
        step = np.linalg.solve(phi - np.eye(4), y1 - y0)
        y0 = y0 - step
        if np.max(np.abs(step)) < 1e-15:
            break
    _, phi = shoot(y0)
    mult = np.linalg.eigvals(phi)
    return Floquet(mult, float(np.max(np.log(np.abs(mult)))) / period, y0)
