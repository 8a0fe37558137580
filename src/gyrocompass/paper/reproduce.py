"""The paper's numerical example, recomputed row by row and set beside the exact solution.

Every row holds the number as printed, the number recomputed here by the paper's own
method from the paper's inputs (:mod:`gyrocompass.paper.example`), the number from the
exact numerical solution where one applies, and a verdict with a one-line explanation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from gyrocompass.analysis import approximation as ap
from gyrocompass.analysis.approximation import printed_numbers as pf
from gyrocompass.analysis.marine.signal import fit_sine
from gyrocompass.equations import base_kinematics
from gyrocompass.model import Rotor, Scenario
from gyrocompass.paper import example as ex
from gyrocompass.paper._generated import EQUATION_DIFFERENCES
from gyrocompass.paper.approximation_rows import characteristic_rows, constants_rows, drift_rows
from gyrocompass.paper.runs import DRIFT_RUN as DRIFT_RUN
from gyrocompass.paper.runs import NUTATION_RATE, ExactRuns, exact_runs
from gyrocompass.paper.runs import NUTATION_RUN as NUTATION_RUN
from gyrocompass.paper.runs import NUTATION_STEP as NUTATION_STEP
from gyrocompass.paper.table import Row
from gyrocompass.paper.terms import coefficient_rows_beta0, second_approximation_rows


@dataclass(frozen=True)
class Reproduction:
    """The reproduction table and what it was computed from."""

    rows: tuple[Row, ...]
    scenario: Scenario
    runs: ExactRuns
    sections: tuple[tuple[str, int], ...] = field(default=())

    def to_list(self) -> list[dict[str, Any]]:
        return [r.to_dict() for r in self.rows]

    def row(self, quantity: str) -> Row:
        for r in self.rows:
            if r.quantity == quantity:
                return r
        raise KeyError(quantity)


def _mass_rows(sc: Scenario) -> list[Row]:
    """The rotor's mass and weight."""
    g = sc.earth.gravity
    m = sc.instrument.mass
    m_steel = ex.STEEL_DENSITY * math.pi * ex.RADIUS**2 * ex.HEIGHT
    return [
        Row(
            "m, rotor mass",
            "example",
            "0.46",
            m_steel,
            None,
            "kg",
            f"ρπr²h with steel ρ = {ex.STEEL_DENSITY:g} kg/m³; the printed 0.46 kg implies "
            f"ρ = {m / (math.pi * ex.RADIUS**2 * ex.HEIGHT):.0f} kg/m³. The printed mass is "
            "used everywhere else",
        ),
        Row("mg, weight", "example", "4.5", m * g, None, "N", "m·g with g = 9.81 m/s²"),
    ]


def _rotor_rows(rotor: Rotor) -> list[Row]:
    """The rotor's moments of inertia, spin and kinetic moment."""
    return [
        Row(
            "J0, axial moment of inertia",
            "example",
            "2.07e-4",
            rotor.axial_inertia,
            None,
            "kg·m²",
            "J0 = m r²/2",
        ),
        Row(
            "Je, equatorial moment of inertia",
            "example",
            "1.19e-4",
            rotor.equatorial_inertia,
            None,
            "kg·m²",
            "Je = m (r² + h²/3)/4",
        ),
        Row("ωy, spin rate", "example", "2094", rotor.spin_rate, None, "rad/s", "20000 rpm"),
        Row(
            "H, kinetic moment",
            "example",
            "0.433",
            rotor.angular_momentum,
            None,
            "N·m·s",
            "H = J0 ωy; the printed value is 2.07e-4 × 2094 = 0.43346 cut to three digits",
        ),
    ]


def _rim_rows(sc: Scenario) -> list[Row]:
    """The rim's speed and overload."""
    rotor = sc.instrument.rotor
    g = sc.earth.gravity
    rim = rotor.rim_speed
    rim_acc = rotor.rim_acceleration
    assert rim is not None and rim_acc is not None  # a cylinder knows its radius
    return [
        Row(
            "rim speed",
            "text after (21)",
            "130",
            rim,
            None,
            "m/s",
            f"ωy r = {rim:.1f} m/s; the printed 130 m/s (470 km/h) is ωy·2r = {2 * rim:.0f} m/s,"
            " the diameter taken for the radius",
        ),
        Row(
            "rim overload",
            "text after (21)",
            "13400",
            rim_acc / g,
            None,
            "g",
            "ωy² r / g (consistent with the radius, unlike the printed rim speed)",
        ),
    ]


def _instrument_rows(sc: Scenario) -> list[Row]:
    """The example's instrument: mass, rotor, rim."""
    return _mass_rows(sc) + _rotor_rows(sc.instrument.rotor) + _rim_rows(sc)


def _shorthand_rows(sc: Scenario) -> list[Row]:
    """a, b, c, d, k of eqs. (10)-(11) at α0 = 0, from eq. (1)."""
    w = base_kinematics(sc).rates
    alpha0 = sc.initial.alpha
    v_r = sc.base.speed / sc.earth.radius
    K = sc.base.course
    wcos = sc.earth.rate * math.cos(sc.base.latitude)
    a = w[2]
    b = w[1]
    c = wcos * math.cos(alpha0) + v_r * math.sin(K + alpha0)
    d = wcos * math.sin(alpha0) - v_r * math.cos(K + alpha0)
    k = v_r * math.cos(K)
    return [
        Row("v, ship speed", "example", "27.8", sc.base.speed, None, "m/s", "100 km/h"),
        Row("a = ω0z", "(10)", "7e-5", a, None, "rad/s", "ω sin φ + (v/R) sin K tan φ"),
        Row("b = ω0y", "(10)", "4e-5", b, None, "rad/s", "ω cos φ + (v/R) sin K"),
        Row("c at α0 = 0", "(10)", "4e-5", c, None, "rad/s", "ω cos φ cos α + (v/R) sin(K+α)"),
        Row(
            "k = −ω0x",
            "(10)",
            "-4e-6",
            k,
            None,
            "rad/s",
            "(v/R) cos K is positive for K = 30°: the printed sign is wrong",
        ),
        Row(
            "d at α0 = 0",
            "(10)",
            "4e-6",
            d,
            None,
            "rad/s",
            "ω cos φ sin α − (v/R) cos(K+α) = −k at α = 0: the printed 'k = −d' holds, "
            "both signs are flipped",
        ),
    ]


def _nutation_rows(sc: Scenario, runs: ExactRuns) -> list[Row]:
    je, H = sc.instrument.equatorial_inertia, sc.instrument.angular_momentum
    tr = runs.nutation_alpha
    rest = runs.rest
    # The forced motion from rest is removed so that the fit sees the nutation alone.
    fit_rate = fit_sine(tr.t, tr.alpha_rate - rest.alpha_rate)
    fit_angle = fit_sine(tr.t, tr.alpha - rest.alpha)
    omega_exact = fit_rate.angular_frequency
    omega = H / je
    return [
        Row(
            "ω0, nutation angular frequency",
            "(17)",
            "3640",
            omega,
            omega_exact,
            "rad/s",
            "root of the spun-up (17) at β0 = 0: H/Je. The printed 3640 is the printed, "
            f"rounded H/Je = 0.433/1.19e-4 = {0.433 / 1.19e-4:.0f}; the printed (17)'s own "
            f"coefficients give {math.sqrt(1.88 / 14e-8):.0f}",
        ),
        Row(
            "nutation frequency",
            "(17)",
            "580",
            omega / (2 * math.pi),
            omega_exact / (2 * math.pi),
            "Hz",
            "ω0/2π",
        ),
        Row(
            "Je/H, amplitude of α1 per unit initial rate",
            "(21)",
            "2.75e-4",
            je / H,
            fit_angle.amplitude / NUTATION_RATE,
            "s",
            "the printed constant is the printed, rounded Je/H = 1.19e-4/0.433 = "
            f"{1.19e-4 / 0.433:.4g}",
        ),
    ]


def _coefficient_rows(sc: Scenario) -> list[Row]:
    """A1...B3 of (16) at the example's α0 = β0 = 0."""
    fa = ap.first_approximation(sc)
    derived = fa.coefficients
    formula = pf.printed_coefficients(sc)
    # The printed numerical expressions of the example at alpha0 = beta0 = 0.
    printed = {"A1": "0", "A2": "4.8e-9", "A3": "4.6e-5", "B1": "9.6e-9", "B2": "4.6e-5"}
    printed["B3"] = "9.07e-5"  # printed as (10.8 - 1.73)e-5
    why = {
        "A1": "derived A1 = H c cos β0 + O(J_e ω0²) + m·l(a0x sin α0 − a0y cos α0) sin β0: the "
        "printed formula lacks the Earth-rate stiffness H c cos β0",
        "A2": "derived A2 = B1 = J_e(2c cos²β0 + a sin 2β0); the printed formula has c for "
        "2c cos²β0, and the printed number is J_e·c with c rounded to 4e-5",
        "A3": "derived A3 = B2 = m·l(a0x cos α0 + a0y sin α0) cos β0 + H d sin β0 + …; "
        "at β0 = 0 only the pendulous term remains",
        "B1": "derived B1 = A2 (the gyroscopic matrix is skew-symmetric); the printed formula "
        "has −a sin 2β0 for +a sin 2β0, and the printed number is 2·J_e·c with c rounded "
        "to 4e-5",
        "B2": "derived B2 = A3 (the stiffness matrix is symmetric: a conservative system)",
        "B3": "derived B3 = H(a sin β0 + c cos β0) + m·l(g + a0z) cos β0 + …: the printed "
        "formula has −H(…), the sign slip of (11), and the printed number has 10.8e-5 "
        "where m·l·g = 45.1e-5",
    }
    rows = []
    for name in ("A1", "A2", "A3", "B1", "B2", "B3"):
        value = getattr(derived, name)
        rows.append(
            Row(
                name,
                "(16)",
                printed[name],
                value,
                None,
                "N·m·s" if name in ("A2", "B1") else "N·m",
                f"{why[name]}; the printed formula gives {getattr(formula, name):.3g}",
            )
        )
    return rows


def _equation_rows() -> list[Row]:
    """Every term in which the printed equations (6), (9)-(11) differ from the derived
    (found by :func:`gyrocompass.equations.paper.compare_with_paper`, generated ahead in
    :mod:`gyrocompass.paper._generated`)."""
    rows = []
    for equation, term, printed, derived, kind, size, relative in EQUATION_DIFFERENCES:
        rows.append(
            Row(
                f"{equation}: {term}",
                equation.split()[0],
                str(printed),
                derived,
                None,
                "coefficient",
                f"{kind}: derived − printed is {size:.2g} N·m at the "
                f"example, {relative:.1e} of the equation's largest term",
            )
        )
    return rows


def reproduce_paper(scenario: Scenario | None = None) -> Reproduction:
    """Recompute every number the paper prints for its example.

    Parameters
    ----------
    scenario
        The example (default :func:`gyrocompass.paper.example.paper_scenario`); another
        scenario recomputes the same quantities for another instrument or base, beside
        the same printed values.

    Returns
    -------
    Reproduction
        The rows, in the paper's order, and the exact runs behind the ``exact`` column.
    """
    sc = scenario or ex.paper_scenario()
    runs = exact_runs(sc)
    groups = [
        ("Instrument", _instrument_rows(sc)),
        ("Base motion, shorthand of (10)-(11)", _shorthand_rows(sc)),
        ("First approximation: nutation", _nutation_rows(sc, runs)),
        ("First approximation: coefficients of (16) at α0 = β0 = 0", _coefficient_rows(sc)),
        ("Characteristic equations (16), (17), (24)", characteristic_rows(sc)),
        ("Constants of (19)-(21), per unit initial rate", constants_rows(sc, runs)),
        ("Averaged drift of the frames (second approximation)", drift_rows(sc, runs)),
        ("Printed equations (6), (9)-(11) against the derived ones", _equation_rows()),
        ("Printed (22)-(23) against the derived ones, term by term", second_approximation_rows(sc)),
        ("Printed coefficients A1-B3 of the example at β0 ≠ 0", coefficient_rows_beta0(sc)),
    ]
    rows: list[Row] = []
    sections: list[tuple[str, int]] = []
    for title, group in groups:
        sections.append((title, len(rows)))
        rows.extend(group)
    return Reproduction(tuple(rows), sc, runs, tuple(sections))
