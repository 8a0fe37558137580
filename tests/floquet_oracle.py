"""An independent Floquet computation for the averaging tests.

The full nonlinear equations (the generated accelerations) with a harmonic base
acceleration are integrated with SciPy's DOP853; the periodic orbit is found by Newton
shooting from the equilibrium, and the monodromy matrix is integrated from the exact
Jacobian of :mod:`gyrocompass.analysis._linearise` along it.  Nothing here uses the
averaging module's derivatives, forced response or modal coupling.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import solve_ivp

from gyrocompass.analysis._linearise import Conditions, state_matrix
from gyrocompass.analysis.equilibrium import equilibrium
from gyrocompass.analysis.vibration import harmonic_excitation
from gyrocompass.model import Harmonic, Scenario


@dataclass(frozen=True)
class Floquet:
    multipliers: np.ndarray
    exponent: float  # largest real part of log(multiplier)/T, 1/s
    orbit_start: np.ndarray


def floquet(scenario: Scenario, axis: str, nu: float, amplitude: float) -> Floquet:
    quiet = replace(scenario, base=replace(scenario.base, harmonics=()))
    cond = Conditions.of(quiet)
    eq = equilibrium(quiet)
    unit = harmonic_excitation(quiet, Harmonic(axis, 1.0, 1.0))  # type: ignore[arg-type]
    direction = (1j * unit[6:9]).real  # -i e^{i0} dir -> dir
    period = 2.0 * math.pi / nu
    a_star = np.array(cond.acceleration)

    def frozen(t: float) -> Conditions:
        acc = a_star + amplitude * math.sin(nu * t) * direction
        return replace(cond, acceleration=tuple(float(x) for x in acc))

    def rhs(t: float, z: np.ndarray) -> np.ndarray:
        y, phi = z[:4], z[4:].reshape(4, 4)
        c = frozen(t)
        acc = c.accelerations(math, y)
        a = state_matrix(c, y)
        return np.concatenate([[y[2], y[3], acc[0], acc[1]], (a @ phi).ravel()])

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
