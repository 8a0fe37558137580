"""Speed error tables: the exact steady deviation beside the formulas correctors use.

For each latitude, speed and course, the steady deviation :math:`\\alpha^*` of the
instrument (:func:`~gyrocompass.analysis.steady.equilibrium`, full nonlinear equations with the
instrument's damping) beside the classical steady deviation: the speed error
:math:`\\tan\\delta = v\\cos K/(R\\omega\\cos\\varphi + v\\sin K)` plus, for a damped
instrument, the classical latitude (damping) error
(:func:`~gyrocompass.analysis.marine.settling.classical_latitude_error`), and their difference;
and the speed error in the form of manufacturers' tables,
:math:`\\sin\\delta = v\\cos K/(R\\omega\\cos\\varphi)`, with the course read as the
compass heading the tables are indexed by
(:func:`~gyrocompass.analysis.marine.settling.speed_correction`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from gyrocompass.analysis.marine.settling import classical_latitude_error, speed_correction
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.model import InputError, Scenario


@dataclass(frozen=True, eq=False)
class SpeedErrorTable:
    """Steady deviation over latitude × speed × course.

    Attributes
    ----------
    latitudes, speeds, courses
        The grid: rad, m/s, rad.
    exact, classical, difference
        :math:`\\alpha^*`, :math:`\\delta + \\alpha^*_d` and their difference, rad, shaped
        ``(latitudes, speeds, courses)``; :math:`\\delta` is the tangent form and
        :math:`\\alpha^*_d` the classical latitude error of the instrument's damping (0
        undamped).
    tangent, sine, latitude_error
        The speed error of the tangent form, that of manufacturers' sine form with the
        course as the compass heading, and :math:`\\alpha^*_d`, rad, same shape.
    """

    latitudes: NDArray[np.float64]
    speeds: NDArray[np.float64]
    courses: NDArray[np.float64]
    exact: NDArray[np.float64]
    classical: NDArray[np.float64]
    difference: NDArray[np.float64]
    tangent: NDArray[np.float64]
    sine: NDArray[np.float64]
    latitude_error: NDArray[np.float64]

    def rows(self) -> list[dict[str, float]]:
        """One row per grid point, in degrees and knots."""
        out = []
        for i, phi in enumerate(self.latitudes):
            for j, v in enumerate(self.speeds):
                for k, course in enumerate(self.courses):
                    out.append(
                        {
                            "latitude_deg": math.degrees(phi),
                            "speed_kn": v * 3600.0 / 1852.0,
                            "course_deg": math.degrees(course),
                            "exact_deg": math.degrees(self.exact[i, j, k]),
                            "classical_deg": math.degrees(self.classical[i, j, k]),
                            "difference_deg": math.degrees(self.difference[i, j, k]),
                            "speed_error_tangent_deg": math.degrees(self.tangent[i, j, k]),
                            "speed_error_sine_deg": math.degrees(self.sine[i, j, k]),
                            "latitude_error_deg": math.degrees(self.latitude_error[i, j, k]),
                        }
                    )
        return out

    def to_dict(self) -> dict[str, Any]:
        return {"rows": self.rows()}


def speed_error_table(
    scenario: Scenario, latitudes: ArrayLike, speeds: ArrayLike, courses: ArrayLike
) -> SpeedErrorTable:
    """The steady deviation of ``scenario``'s instrument on the grid (rad, m/s, rad).

    The base is steady at each point (no legs, harmonics or given acceleration), with the
    scenario's Coriolis setting; the deviation includes what the instrument's damping
    adds (for damping in tilt, its latitude error).

    Raises
    ------
    InputError
        An empty grid, or a point without an equilibrium.
    """
    lat, spd, crs = (
        np.atleast_1d(np.asarray(x, dtype=float)) for x in (latitudes, speeds, courses)
    )
    if not (lat.size and spd.size and crs.size):
        raise InputError("speed_error_table needs at least one latitude, speed and course")
    shape = (lat.size, spd.size, crs.size)
    exact, tangent, latitude = np.empty(shape), np.empty(shape), np.empty(shape)
    quiet = replace(
        scenario.base, legs=(), harmonics=(), acceleration=(0.0, 0.0, 0.0), follow_latitude=False
    )
    dmp = scenario.instrument.damping
    damped = dmp.tilt != 0.0 or dmp.ballistic_offset * dmp.ballistic != 0.0
    for i, phi in enumerate(lat):
        for j, v in enumerate(spd):
            for k, course in enumerate(crs):
                base = replace(quiet, latitude=float(phi), speed=float(v), course=float(course))
                point = replace(scenario, base=base)
                eq = equilibrium(point)
                exact[i, j, k] = eq.alpha
                # To first order the damping's latitude error adds to the speed error.
                latitude[i, j, k] = classical_latitude_error(point) if damped else 0.0
                tangent[i, j, k] = eq.classical_speed_error
    classical = tangent + latitude
    sine = speed_correction(
        spd[None, :, None], crs[None, None, :], lat[:, None, None], scenario.earth, "manufacturer"
    )
    sine = np.broadcast_to(sine, shape).copy()
    return SpeedErrorTable(
        lat, spd, crs, exact, classical, exact - classical, tangent, sine, latitude
    )
