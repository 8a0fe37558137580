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
from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.analysis.approximation import printed_numbers as pf
from gyrocompass.analysis.approximation.drift import DriftMeasurement, exact_drift
from gyrocompass.analysis.marine.signal import fit_sine
from gyrocompass.equations import base_kinematics
from gyrocompass.model import InitialState, Scenario
from gyrocompass.paper import example as ex
from gyrocompass.paper._generated import EQUATION_DIFFERENCES
from gyrocompass.paper.table import Row
from gyrocompass.paper.terms import coefficient_rows_beta0, second_approximation_rows
from gyrocompass.solvers import Trajectory, simulate

#: Initial rate used to excite the nutation in the exact runs, rad/s.
NUTATION_RATE = 0.01
#: Length and output step of the exact runs that measure the nutation.
NUTATION_RUN = 0.05
NUTATION_STEP = 2e-5
#: Length of the exact runs that measure the mean drift, s (290 nutation periods).
DRIFT_RUN = 0.5


@dataclass(frozen=True)
class ExactRuns:
    """Exact solutions of the paper's example used by the table and the report.

    Attributes
    ----------
    rest
        α0 = β0 = 0 with zero initial rates: the forced motion alone.
    nutation_alpha
        The same with α̇0 = ``NUTATION_RATE``.
    nutation_beta
        The same with β̇0 = ``NUTATION_RATE``.
    drift_alpha, drift_beta
        Drift rates measured on runs of ``DRIFT_RUN`` from each of these initial rates
        (with the zero-rate and reversed-rate runs that isolate the nutation's part).
    drift_alpha_half, drift_beta_half
        The same over half the window: with the full window they extrapolate a drift
        rate that changes within the window to its value at t = 0.
    """

    rest: Trajectory
    nutation_alpha: Trajectory
    nutation_beta: Trajectory
    drift_alpha: DriftMeasurement
    drift_beta: DriftMeasurement
    drift_alpha_half: DriftMeasurement
    drift_beta_half: DriftMeasurement


def exact_runs(scenario: Scenario | None = None) -> ExactRuns:
    """Integrate the paper's example from rest and with each initial rate."""
    base = scenario or ex.paper_scenario()

    def run(initial: InitialState) -> Trajectory:
        return simulate(
            _with_state(base, initial),
            duration=NUTATION_RUN,
            output_step=NUTATION_STEP,
            tolerance=1e-15,
        )

    def drift(alpha_rate: float, beta_rate: float, window: float = DRIFT_RUN) -> DriftMeasurement:
        init = InitialState(base.initial.alpha, base.initial.beta, alpha_rate, beta_rate)
        return exact_drift(_with_state(base, init), duration=window)

    return ExactRuns(
        rest=run(InitialState()),
        nutation_alpha=run(InitialState(alpha_rate=NUTATION_RATE)),
        nutation_beta=run(InitialState(beta_rate=NUTATION_RATE)),
        drift_alpha=drift(NUTATION_RATE, 0.0),
        drift_beta=drift(0.0, NUTATION_RATE),
        drift_alpha_half=drift(NUTATION_RATE, 0.0, DRIFT_RUN / 2),
        drift_beta_half=drift(0.0, NUTATION_RATE, DRIFT_RUN / 2),
    )


def _with_state(sc: Scenario, initial: InitialState) -> Scenario:
    return Scenario(sc.instrument, sc.base, sc.earth, initial, sc.simulation, sc.name)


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


def _instrument_rows(sc: Scenario) -> list[Row]:
    rotor = sc.instrument.rotor
    g = sc.earth.gravity
    m = sc.instrument.mass
    m_steel = ex.STEEL_DENSITY * math.pi * ex.RADIUS**2 * ex.HEIGHT
    rim = rotor.rim_speed
    rim_acc = rotor.rim_acceleration
    assert rim is not None and rim_acc is not None  # a cylinder knows its radius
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


def _with_rates(sc: Scenario, alpha_rate: float, beta_rate: float) -> Scenario:
    return _with_state(sc, InitialState(sc.initial.alpha, sc.initial.beta, alpha_rate, beta_rate))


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


def _characteristic_rows(sc: Scenario) -> list[Row]:
    """The characteristic equations (16) and (24): coefficients and roots."""
    c16 = ap.first_approximation(sc).characteristic
    c24 = av.second_approximation(sc).characteristic
    printed = pf.printed_characteristics(sc)
    return [*_rows_16(sc, c16, printed), *_rows_24(c24)]


def _rows_16(sc: Scenario, c16: ap.Characteristic, printed: pf.PrintedCharacteristics) -> list[Row]:
    """The first approximation's quartic (16) against the printed one."""
    c4, _, c2, _, c0 = c16.coefficients
    slow = min(abs(z.imag) for z in c16.roots if abs(z) < 0.5 * c16.nutation_frequency)
    je, H = sc.instrument.equatorial_inertia, sc.instrument.angular_momentum
    return [
        Row(
            "(16) coefficient of λ⁴",
            "(16)-(17)",
            "14e-8",
            c4,
            None,
            "kg²·m⁴",
            f"J_e² cos²β0 = {je**2:.4g}: the printed value is ten times too large",
        ),
        Row(
            "(16) coefficient of λ²",
            "(16)-(17)",
            "1.88",
            c2,
            None,
            "N²·m²·s²",
            f"H² + … = {H**2:.4g}: ten times too large, like λ⁴'s, so ω0 is unaffected",
        ),
        Row(
            "(16) coefficient of λ⁰",
            "(16)-(17)",
            "0",
            c0,
            None,
            "N²·m²",
            "A1·B3 − A3·B2 with the derived coefficients; the printed equation drops it",
        ),
        Row(
            "slow roots λ1,2 of (16), |Im|",
            "(16)-(17)",
            "0",
            slow,
            None,
            "rad/s",
            f"the printed zero double root is a pair ±{slow:.4g}i: the north-seeking "
            f"oscillation (period {2 * math.pi / slow / 3600:.2f} h about the initial state); "
            f"the printed coefficient formulas make it real (±{_real_slow(printed.first):.3g})",
        ),
    ]


def _rows_24(c24: ap.Characteristic) -> list[Row]:
    """The second approximation's quartic (24) against the printed one."""
    slow24 = min(abs(z) for z in c24.roots)
    roots_24_printed = sorted(
        pf.printed_roots((14e-8, 0.0, 1.88, -2e-4, 2e-8)).roots, key=lambda z: -abs(z)
    )
    shown = ", ".join(f"{z.real:.2g}{z.imag:+.5g}i" for z in roots_24_printed[::2])
    return [
        Row(
            "(24) coefficient of λ¹",
            "(24)",
            "-2e-4",
            c24.coefficients[3],
            None,
            "N²·m²·s",
            "the derived (24) is the operator of (22)-(23), the same as (16): no λ term. "
            "A real quartic with a λ term cannot have the printed imaginary roots",
        ),
        Row(
            "(24) coefficient of λ⁰",
            "(24)",
            "2e-8",
            c24.coefficients[4],
            None,
            "N²·m²",
            "the derived (24) equals (16), whose constant term is A1·B3 − A3·B2",
        ),
        Row(
            "(24) slow root |λ1,2|",
            "(24)",
            "677",
            slow24,
            None,
            "rad/s",
            f"derived (24) has the roots of (16); the printed polynomial's own roots are {shown}",
        ),
        Row(
            "(24) nutation root |λ3,4|",
            "(24)",
            "3600",
            c24.nutation_frequency,
            None,
            "rad/s",
            "ω0 again: the second approximation adds no new natural frequency, only forcing "
            "at 0, ω0, 2ω0 and combinations with the slow pair",
        ),
    ]


def _real_slow(ch: ap.Characteristic) -> float:
    return max(abs(z.real) for z in ch.roots)


def _constants_rows(sc: Scenario, runs: ExactRuns) -> list[Row]:
    """The constants of (19)-(21), per unit initial rate."""
    cf = ap.closed_form(_with_rates(sc, 1.0, 0.0))
    cfb = ap.closed_form(_with_rates(sc, 0.0, 1.0))
    fa = ap.first_approximation(sc, corrected=True)
    rest = runs.rest
    centre_beta = fit_sine(runs.nutation_alpha.t, runs.nutation_alpha.beta - rest.beta).offset
    centre_alpha = fit_sine(runs.nutation_beta.t, runs.nutation_beta.alpha - rest.alpha).offset
    # The zero-rate run's mean slope, fitted with its nutation (0.5 s, whole periods).
    slope_rest = runs.drift_alpha.alpha_zero.slope
    return [
        Row(
            "C_α0 / β̇0",
            "(21)",
            "-2.75e-4",
            cfb.C_alpha0,
            centre_alpha / NUTATION_RATE,
            "s",
            "−J_e/h with h = H cos β0 − B1; the printed 2.75e-4 is the rounded 1.19e-4/0.433",
        ),
        Row(
            "C_β0 / α̇0",
            "(21)",
            "2.75e-4",
            cf.C_beta0,
            centre_beta / NUTATION_RATE,
            "s",
            "J_e cos²β0/h; the printed 2.75e-4 is the rounded 1.19e-4/0.433",
        ),
        Row(
            "C_α1, drift of the first approximation",
            "(21)",
            "0",
            cf.C_alpha1,
            slope_rest,
            "rad/s",
            "0 for the homogeneous (15); the exact solution precesses at the rate set by the "
            "zeroth-order torque that (15) leaves out (next row)",
        ),
        Row(
            "precession from the zeroth-order torque",
            "(15), corrected",
            None,
            fa.precession_rates[0],
            slope_rest,
            "rad/s",
            "the constant torque at the initial state, H·a − m·l·a0y in the β equation, over H",
        ),
    ]


def _drift_rows(sc: Scenario, runs: ExactRuns) -> list[Row]:
    """Averaged drift rates per unit initial rate squared, at α0 = β0 = 0."""
    rows = []
    cases = (
        ("α̇0", (NUTATION_RATE, 0.0), runs.drift_alpha, runs.drift_alpha_half),
        ("β̇0", (0.0, NUTATION_RATE), runs.drift_beta, runs.drift_beta_half),
    )
    for label, rates, exact, half in cases:
        sc_r = _with_rates(sc, *rates)
        scale = NUTATION_RATE**2
        pred = av.averaged_drift(sc_r)
        printed = pf.printed_drift(sc_r)
        for axis in ("alpha", "beta"):
            sym = "⟨α̇2⟩" if axis == "alpha" else "⟨β̇2⟩"
            fit = getattr(exact, f"{axis}_even")
            even, sigma = fit.slope / scale, fit.uncertainty / scale
            # The least-squares slope of r0*t + c*t^2 over [0, T] is r0 + c*T: two
            # windows give the rate at t = 0.
            fit_half = getattr(half, f"{axis}_even")
            start = (2 * fit_half.slope - fit.slope) / scale
            start_sigma = math.hypot(2 * fit_half.uncertainty, fit.uncertainty) / scale
            rule = getattr(pred, f"{axis}_rate_paper_rule") / scale
            full = getattr(pred, f"{axis}_rate") / scale
            printed_value = getattr(printed, f"{axis}_rate_numeric") / scale
            rows.append(
                Row(
                    f"{sym} / {label}², paper's rule",
                    "averaging",
                    f"{printed_value:.2g}",
                    rule,
                    even,
                    "rad/s per (rad/s)²",
                    "printed: the printed numerical formula at these conditions, "
                    f"{printed_value / even:.3g} × the exact drift; recomputed: the constant "
                    "part of (22)-(23) over the gyroscopic coefficient (the paper's rule), "
                    f"{rule / even:.3g} × the exact drift; exact: the drift even in the "
                    f"rates at {NUTATION_RATE} rad/s, least squares over {DRIFT_RUN} s",
                )
            )
            rows.append(
                Row(
                    f"{sym} / {label}², complete second order",
                    "averaging, corrected",
                    None,
                    full,
                    even,
                    "rad/s per (rad/s)²",
                    "with the stiffness acting on the second-order shift of the nutation "
                    f"centre, which the paper's rule leaves out: {full / even - 1:+.2%} from "
                    "the exact drift"
                    f" (measured to ±{sigma / abs(even):.2%}); the exact drift at t = 0, "
                    f"extrapolated from windows of {DRIFT_RUN / 2:g} s and {DRIFT_RUN:g} s, is "
                    f"{start:.4g} ± {start_sigma:.1g}: {full / start - 1:+.2%} from it",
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
        ("Characteristic equations (16), (17), (24)", _characteristic_rows(sc)),
        ("Constants of (19)-(21), per unit initial rate", _constants_rows(sc, runs)),
        ("Averaged drift of the frames (second approximation)", _drift_rows(sc, runs)),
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
