"""The liquid ballistic with its fluid lag (gyrocompass.Damping.ballistic*), against
independent routes: the hydrostatics of its two columns, the instantaneous laws it tends
to as the lag vanishes, the classical third-order characteristic equation of the lagged
precession equations (roots, best lag), the classical latitude error, the exact model
against the averaged one on a voyage, and the energy the duct dissipates.

The instrument is the small Schuler-tuned one of the certification tests (nutation at
10 rad/s, 500 times the north-seeking frequency), with k_b = 0.2 m l g: net pendulosity
0.8 m l, slow period 95 min with the liquid settled, 84 min with it frozen.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
import pytest
from scipy.optimize import curve_fit, minimize_scalar

from gyrocompass.analysis import modes
from gyrocompass.analysis.marine.averaged_accuracy import compare_averaged
from gyrocompass.analysis.marine.settling import classical_latitude_error, settle_point
from gyrocompass.analysis.steady.linearise import Dual, DualMath
from gyrocompass.equations import System
from gyrocompass.equations import _generated as gen
from gyrocompass.model import Damping, Gyrocompass, InitialState, InputError, Leg, Scenario
from gyrocompass.solvers import simulate
from small_instruments import EARTH, LATITUDE, at_rest, tuned

INSTRUMENT = tuned()
MLG = INSTRUMENT.pendulosity * EARTH.gravity
H = INSTRUMENT.angular_momentum
K_B = 0.2 * MLG
OFFSET = 0.05
START = InitialState(alpha=math.radians(1.0))


def _w_h(latitude: float = LATITUDE) -> float:
    return EARTH.rate * math.cos(latitude)


def _control(latitude: float = LATITUDE) -> float:
    """M = m l g + H w_h: the precession equations' stiffness in tilt."""
    return MLG + H * _w_h(latitude)


def ballistic(lag: float, offset: float = OFFSET, k_b: float = K_B) -> Gyrocompass:
    return replace(
        INSTRUMENT, damping=Damping(ballistic=k_b, ballistic_lag=lag, ballistic_offset=offset)
    )


def instantaneous(offset: float = OFFSET) -> Gyrocompass:
    """The tau -> 0 limit: pendulosity m l - k_b/g, damping in tilt c_t = epsilon k_b."""
    return replace(
        INSTRUMENT,
        offset=INSTRUMENT.offset * (1.0 - K_B / MLG),
        damping=Damping(tilt=offset * K_B),
    )


def cubic(lag: float, offset: float = OFFSET, latitude: float = LATITUDE) -> np.ndarray:
    """Roots of H tau s^3 + H s^2 + (w_h M tau + eps k_b) s + w_h (M - k_b): the
    precession equations H beta' = -H w_h alpha - eps k_b x, H alpha' = M beta - k_b x,
    tau x' + x = beta (Damping's notes)."""
    w_h, m = _w_h(latitude), _control(latitude)
    return np.roots([H * lag, H, w_h * m * lag + offset * K_B, w_h * (m - K_B)])


def _slow(roots: Any) -> complex:
    """The slow root with the positive imaginary part."""
    return complex(max(roots, key=lambda z: complex(z).imag))


def _frequencies() -> tuple[float, float]:
    """Omega_0 (liquid settled) and Omega_1 (liquid frozen) of the undamped cubic."""
    w_h, m = _w_h(), _control()
    return math.sqrt(w_h * (m - K_B) / H), math.sqrt(w_h * m / H)


# Pots at -/+ D along y1 holding columns of rest height H0 along z1, rho*A = RHO_A.
RHO_A, D, H0 = 0.7, 0.05, 0.02


def _pot_axes(alpha: float, beta: float) -> tuple[np.ndarray, np.ndarray]:
    """y1 and z1 in geographic components."""
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    return np.array([-sa * cb, ca * cb, sb]), np.array([sa * sb, -ca * sb, cb])


def _columns_potential(field: np.ndarray, alpha: float, beta: float, x: float) -> float:
    """Potential of the two columns in the field G: each column's weight times the
    height of its centroid, the south one D*x higher than at rest, the north one lower."""
    y1, z1 = _pot_axes(alpha, beta)
    total = 0.0
    for side, height in ((-1.0, H0 + D * x), (1.0, H0 - D * x)):
        centroid = side * D * y1 + 0.5 * height * z1
        total += RHO_A * height * float(field @ centroid)
    return total


def _torques(field: np.ndarray, alpha: float, beta: float, x: float) -> tuple[float, float]:
    """-dV/dalpha, -dV/dbeta by central differences (step 1e-6: ~1e-11 relative)."""
    step = 1e-6

    def v(al: float, be: float) -> float:
        return _columns_potential(field, al, be, x)

    return (
        -(v(alpha + step, beta) - v(alpha - step, beta)) / (2 * step),
        -(v(alpha, beta + step) - v(alpha, beta - step)) / (2 * step),
    )


def test_liquid_torques_are_the_hydrostatics_of_two_columns() -> None:
    # An independent route to the generated law: the two columns' potential in the
    # apparent gravity G = g e_z + a, built from the pots' geometry and differentiated
    # numerically, gives the torques (less those of the resting liquid, x = 0, which
    # belong to the pendulosity m l); the flow's zero is where the two free surfaces lie
    # on one level surface of G.
    rng = np.random.default_rng(3)
    g = 9.81
    ml_b = 2.0 * RHO_A * D * D  # k_b/g
    for _ in range(5):
        alpha, beta = rng.uniform(-1.0, 1.0, 2)
        a = rng.uniform(-2.0, 2.0, 3)
        x = rng.uniform(-0.3, 0.3)
        field = np.array([a[0], a[1], a[2] + g])
        moved, rest = _torques(field, alpha, beta, x), _torques(field, alpha, beta, 0.0)
        out = gen.ballistic(math, alpha, beta, *a, g, x, ml_b, 0.0, 1.0)
        assert out[0] == pytest.approx(moved[0] - rest[0], rel=1e-8, abs=1e-12)
        assert out[1] == pytest.approx(moved[1] - rest[1], rel=1e-8, abs=1e-12)
        level, full = (
            gen.ballistic(math, alpha, beta, *a, g, xx, ml_b, 0.0, 1.0)[2] for xx in (0.0, 1.0)
        )
        settled = level / (level - full)
        y1, z1 = _pot_axes(alpha, beta)
        south = -D * y1 + (H0 + D * settled) * z1
        north = D * y1 + (H0 - D * settled) * z1
        assert float(field @ south) == pytest.approx(float(field @ north), rel=1e-12)


def test_off_by_default_and_inert_without_the_ballistic() -> None:
    plain = at_rest(INSTRUMENT)
    assert System.of(plain).states == ("alpha", "beta", "alpha_rate", "beta_rate")
    assert simulate(plain, duration=1.0).liquid is None
    # An offset or a lag without a ballistic is no ballistic: the paper's instrument.
    idle = replace(INSTRUMENT, damping=Damping(ballistic_offset=0.1, ballistic_lag=60.0))
    assert not idle.damping.active and not idle.damping.has_ballistic
    fitted = at_rest(ballistic(600.0))
    assert System.of(fitted).states[-1] == "liquid"


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"ballistic": -1.0, "ballistic_lag": 1.0}, "damping.ballistic must not be negative"),
        ({"ballistic": 1e-5}, "damping.ballistic_lag must be positive when damping.ballistic"),
        ({"ballistic_lag": -5.0}, "damping.ballistic_lag must not be negative; got -5 s"),
        ({"ballistic_offset": math.inf}, "damping.ballistic_offset must be a finite number"),
    ],
)
def test_bad_ballistic_is_one_clear_error(kwargs: dict[str, float], message: str) -> None:
    with pytest.raises(InputError) as err:
        Damping(**kwargs)
    assert str(err.value).startswith(message)
    assert "\n" not in str(err.value)


def test_vanishing_lag_gives_the_instantaneous_laws() -> None:
    # As tau -> 0 the liquid follows the tilt and the ballistic is damping in tilt
    # c_t = eps k_b on an instrument of pendulosity m l - k_b/g.  The slow eigenvalue of
    # the exact linearisation moves by O(tau): it halves with tau (to 3 %, the second
    # order in tau being 2 % at 20 s), and its first-order slope (Richardson's
    # extrapolation of the two) is the cubic's -(dP/dtau)/(dP/ds) at tau = 0, within 1 %
    # (the cubic leaves out J_e, a relative 1e-4 on the roots, more on this difference).
    limit = modes(at_rest(instantaneous())).eigenvalues[2]
    s0 = _slow(cubic(0.0))
    slope = -(H * s0**3 + _w_h() * _control() * s0) / (2 * H * s0 + OFFSET * K_B)
    shift = {lag: modes(at_rest(ballistic(lag))).eigenvalues[2] - limit for lag in (20.0, 10.0)}
    assert abs(shift[20.0] / shift[10.0] - 2.0) < 3e-2
    extrapolated = (4.0 * shift[10.0] - shift[20.0]) / 20.0
    assert abs(extrapolated - slope) < 1e-2 * abs(slope)
    assert abs(shift[10.0]) < 0.25 * 10.0 * abs(s0) ** 2  # O(tau w_s) of w_s


def test_vanishing_lag_reproduces_the_instantaneous_motion() -> None:
    # The exact solutions over one slow period from a 1 deg heading error: the distance
    # to the instantaneous instrument's is first order in tau (halves with tau, within
    # 5 %) and stays below twice the eigenvalue's shift accumulated over the period,
    # |d lambda| T alpha0 (the liquid's own fast mode adds its transient).
    limit_mode = modes(at_rest(instantaneous()))
    period = limit_mode.slow_period
    run = {"duration": period, "output_step": period / 100}
    limit = simulate(replace(at_rest(instantaneous()), initial=START), **run)
    distance = {}
    for lag in (20.0, 10.0):
        tr = simulate(replace(at_rest(ballistic(lag)), initial=START), **run)
        assert tr.liquid is not None and tr.liquid[0] == 0.0  # level at a level start
        distance[lag] = float(np.max(np.abs(tr.alpha - limit.alpha)))
        shift = abs(modes(at_rest(ballistic(lag))).eigenvalues[2] - limit_mode.eigenvalues[2])
        assert distance[lag] < 2.0 * shift * period * START.alpha
    assert distance[20.0] / distance[10.0] == pytest.approx(2.0, rel=5e-2)


@pytest.mark.parametrize("offset", [0.0, OFFSET], ids=["lag-only", "with-offset"])
def test_the_lagged_precession_equations_give_the_slow_roots(offset: float) -> None:
    # The exact 5x5 linearisation (nutation, the slow pair, the liquid's real root)
    # against the classical cubic.  The cubic leaves out J_e: a relative error of order
    # w_s/w_n = 1e-4 on each root, 4e-3 on the slow pair's decay, whose real part is
    # small (the nutation takes a share of the liquid's dissipation).
    w_s = 1.0 / _frequencies()[0]
    for lag in (0.3 * w_s, w_s, 3.0 * w_s):
        lam = modes(at_rest(ballistic(lag, offset))).eigenvalues
        assert len(lam) == 5
        roots = cubic(lag, offset)
        slow, liquid = _slow(roots), float(min(roots, key=lambda z: abs(z.imag)).real)
        assert lam[2].imag == pytest.approx(slow.imag, rel=3e-3)
        assert lam[2].real == pytest.approx(slow.real, rel=1e-2)
        assert lam[4].real == pytest.approx(liquid, rel=3e-3)
        assert lam[2].real < 0.0  # the lag alone damps (damping in azimuth)


def test_best_lag_is_the_classical_condition() -> None:
    # The cubic without offset, s^3 + s^2/tau + W1^2 s + W0^2/tau, damps most when its
    # real root equals -W0: tau* = 2 W0/(W0^2 + W1^2) (~ 1/w_s, a lag of 45 deg at the
    # slow frequency), with sigma* = (W1^2 - W0^2)/(4 W0) = w_h k_b/(4 H W0).  Found here
    # by maximising the exact linearisation's decay over tau: within 2 % in tau (the
    # maximum is flat, and the nutation's share of the decay moves it) and 1 % in sigma.
    w0, w1 = _frequencies()

    def decay(lag: float) -> float:
        return -modes(at_rest(ballistic(lag, 0.0))).eigenvalues[2].real

    best = minimize_scalar(
        lambda lag: -decay(lag),
        bounds=(0.2 / w0, 5.0 / w0),
        method="bounded",
        options={"xatol": 1.0},
    )
    assert best.x == pytest.approx(2.0 * w0 / (w0**2 + w1**2), rel=2e-2)
    assert decay(best.x) == pytest.approx((w1**2 - w0**2) / (4.0 * w0), rel=1e-2)
    assert decay(best.x) > max(decay(0.5 * best.x), decay(2.0 * best.x))


def test_simulated_motion_decays_at_the_predicted_rate() -> None:
    # The averaged model over 8 slow periods (fast; test_exact_and_averaged_... ties it
    # to the exact one), from a 1 deg heading error, lag 1/W0, no offset.  A damped
    # sinusoid fitted to alpha after 2 h (the liquid's own mode, rate ~1e-3 1/s, gone)
    # gives the decay, the period and the settle point: against the exact linearisation
    # within 1e-3 (the fit's and the integration's error), against the cubic within its
    # J_e error (above).
    lag = 1.0 / _frequencies()[0]
    sc = replace(at_rest(ballistic(lag, 0.0)), initial=START)
    mo = modes(sc)
    tr = simulate(sc, duration=8 * mo.slow_period, output_step=60.0, model="averaged")
    assert tr.model == "averaged" and tr.liquid is not None
    keep = tr.t >= 7200.0

    def damped(t: np.ndarray, c: float, a: float, b: float, s: float, w: float) -> np.ndarray:
        return c + np.exp(-s * t) * (a * np.cos(w * t) + b * np.sin(w * t))

    guess = (0.0, START.alpha, 0.0, 0.0, _frequencies()[1])
    (centre, _, _, sigma, omega), _ = curve_fit(damped, tr.t[keep], tr.alpha[keep], p0=guess)
    assert sigma == pytest.approx(-mo.eigenvalues[2].real, rel=1e-3)
    assert omega == pytest.approx(mo.eigenvalues[2].imag, rel=1e-3)
    assert sigma == pytest.approx(-_slow(cubic(lag, 0.0)).real, rel=1e-2)
    assert abs(centre - mo.equilibrium.alpha) < 1e-3 * START.alpha
    # The liquid settles to the tilt: x* = tan(beta*) on a base at rest.
    assert tr.liquid[-1] == pytest.approx(math.tan(mo.equilibrium.beta), rel=2e-2)


@pytest.mark.parametrize("latitude", [20.0, 45.0, 70.0])
def test_latitude_error_of_the_offset_link(latitude: float) -> None:
    # Classically alpha* = -(eps k_b / (m l g - k_b)) tan(phi).  The exact linear balance
    # has m l g - k_b + H w_h in the denominator of beta* (as for damping in tilt) and
    # the arcsine; the liquid's x^2 terms and cos(beta*) factors are O(beta*^2), below
    # 1e-4 relative up to 70 deg.
    phi = math.radians(latitude)
    sc = at_rest(ballistic(600.0), phi)
    sp = settle_point(sc)
    control = MLG - K_B
    classical = -OFFSET * K_B / control * math.tan(phi)
    assert classical_latitude_error(sc) == pytest.approx(classical, rel=1e-12)
    expected = math.asin(classical * control / (control + H * _w_h(phi)))
    assert sp.latitude_error == pytest.approx(expected, rel=1e-4)
    assert sp.decay_rate > 0.0


def test_exact_and_averaged_models_agree_on_a_damped_voyage() -> None:
    # A speed change and a turn at 45 deg with the lagging ballistic and its offset: the
    # averaged model's guiding centre against the exact solution's nutation mean.  On
    # this small instrument the averaged model's own error (its O(eps^2) terms and the
    # second order of the start's nutation) grows to ~2e-7 rad in 600 s with or without
    # the liquid; measured on the same voyage with the instantaneous laws, the liquid
    # may not double it.  The liquid's effect on the motion is a hundred times larger.
    legs = (
        Leg.steady(200.0),
        Leg.speed_change(10.0, 0.1),
        Leg.turn(math.radians(60.0), math.radians(1.0)),
    )

    def voyage(inst: Gyrocompass) -> Scenario:
        sc = at_rest(inst, speed=5.0, course=0.0, legs=legs)
        return replace(sc, initial=START)

    lagged = compare_averaged(voyage(ballistic(300.0)), 600.0, windows=12)
    limit = compare_averaged(voyage(instantaneous()), 600.0, windows=12)
    error = max(lagged.max_abs_dalpha, lagged.max_abs_dbeta)
    assert error < 2.0 * max(limit.max_abs_dalpha, limit.max_abs_dbeta)
    effect = float(np.max(np.abs(lagged.exact_alpha - limit.exact_alpha)))
    assert effect > 100.0 * error
    exact, averaged = lagged.exact.liquid, lagged.averaged.liquid
    assert exact is not None and averaged is not None
    # The imbalance is the tilt through a first-order lag of unit gain: its error is
    # at most the tilt's.
    assert np.max(np.abs(exact - averaged)) <= lagged.max_abs_dbeta


def test_the_duct_dissipates_what_the_motion_loses() -> None:
    # On a base at rest (constant w0, a = 0) the Jacobi integral h plus the liquid's
    # potential V_b changes only by the link's power and the duct's loss:
    # dE/dt = Q_link alpha' - k_b tau x'^2.  dE/dt = grad E . f from automatic
    # differentiation of the generated h and V_b, at random states: equal to rounding.
    lag = 500.0
    sc: Scenario = at_rest(ballistic(lag))
    system = System.of(sc)
    pars = system.parameters(sc)
    kin_rates, acceleration = pars[4:7], pars[7:10]
    assert acceleration == [0.0, 0.0, 0.0]  # G = g e_z in V_b below
    inst, g = sc.instrument, EARTH.gravity
    rng = np.random.default_rng(7)
    for _ in range(5):
        y = [*rng.uniform(-0.2, 0.2, 2), *rng.uniform(-1e-3, 1e-3, 2), rng.uniform(-0.2, 0.2)]
        f = system.rhs(math, 0.0, y, pars)
        yd = [Dual(v, np.eye(5)[i]) for i, v in enumerate(y)]
        h = gen.jacobi_integral(
            DualMath,
            *yd[:4],
            *kin_rates,
            *acceleration,
            inst.equatorial_inertia,
            inst.angular_momentum,
            inst.pendulosity,
            g,
        )[0]
        be, x = yd[1], yd[4]
        v_b = K_B * (0.5 * x * x * DualMath.cos(be) - x * DualMath.sin(be))
        rate = float(np.dot((h + v_b).grad, f))
        q_beta = K_B * (y[4] * math.cos(y[1]) + 0.5 * y[4] ** 2 * math.sin(y[1]))
        power = -OFFSET * q_beta * y[2] - K_B * lag * f[4] ** 2
        scale = abs(K_B * lag * f[4] ** 2) + abs(OFFSET * q_beta * y[2]) + abs(H * y[2] * y[3])
        assert rate == pytest.approx(power, abs=1e-9 * scale)
        assert K_B * lag * f[4] ** 2 > 1e-3 * scale  # the duct's loss is in the balance


def test_analyses_without_the_liquid_state_refuse_it() -> None:
    # The paper's first approximation and the Floquet analysis carry four states: for an
    # instrument with a ballistic they say so in one line instead of dropping its torques.
    from gyrocompass.analysis.approximation.first_order import first_approximation
    from gyrocompass.analysis.stability.floquet import floquet
    from gyrocompass.analysis.stability.periodic import Excitation

    sc = at_rest(ballistic(600.0))
    with pytest.raises(InputError, match=r"first approximation does not model the liquid"):
        first_approximation(sc)
    with pytest.raises(InputError, match=r"Floquet analysis does not model the liquid"):
        floquet(sc, Excitation("heave", 0.1, 1.0))


def test_modes_report_shows_the_liquid_root() -> None:
    from gyrocompass.cli.steady import modes_text

    mo = modes(at_rest(ballistic(600.0)))
    text = modes_text("small", mo)
    assert "det(lambda I - A) = lambda^5 " in text
    assert f"nutation {mo.nutation_growth:.3g} 1/s, slow {mo.slow_growth:.3g} 1/s" in text
    assert mo.slow_growth < mo.nutation_growth < 0.0  # the liquid damps both, slow most


@pytest.mark.parametrize(
    ("offset_factor", "k_b_factor", "stable"),
    [(0.8, 0.0, True), (1.2, 0.0, False), (0.0, 0.9, True), (0.0, 1.1, False)],
)
def test_routh_hurwitz_bounds_of_the_cubic(
    offset_factor: float, k_b_factor: float, stable: bool
) -> None:
    # For H > 0 the cubic is stable iff 0 < k_b < M and eps > -tau w_h.  The exact
    # linearisation agrees on either side of each bound (20 % and 10 % away from it):
    # an offset pulling the wrong way beyond tau w_h, or a liquid outweighing the
    # pendulum's control, makes the position unstable.
    lag = 900.0
    offset = offset_factor * (-lag * _w_h())
    k_b = k_b_factor * _control() if k_b_factor else K_B
    mo = modes(at_rest(ballistic(lag, offset, k_b=k_b)))
    assert mo.stable is stable
    roots = np.roots(
        [H * lag, H, _w_h() * _control() * lag + offset * k_b, _w_h() * (_control() - k_b)]
    )
    assert bool(np.all(roots.real < 0.0)) is stable


def test_a_ballistic_needs_gravity() -> None:
    # k_b = 2 rho g A d^2 and tau = R_h A / (2 rho g) are the liquid's under the
    # scenario's gravity: without gravity the liquid neither weighs nor flows.
    from gyrocompass.model import Earth

    sc = replace(
        at_rest(ballistic(600.0)), earth=Earth(rate=EARTH.rate, radius=EARTH.radius, gravity=0.0)
    )
    with pytest.raises(InputError, match=r"needs earth.gravity > 0; got 0"):
        simulate(sc, duration=1.0)


def test_ballistic_with_added_inertias() -> None:
    # With the neglected parts on, the expanded equations and their mass matrix carry the
    # ballistic's torques: an outer gimbal of 1e-9 of the rotor's J_e moves the slow and
    # liquid roots by that relative order only; a real one (J_o = J_e) lowers the slow
    # frequency, which the cubic with H unchanged does not see at this order (the
    # precession equations have no inertia), so only the liquid root is compared.
    from gyrocompass.equations.system import instrument_kind
    from gyrocompass.model import NeglectedParts

    inst = ballistic(600.0)
    bare = modes(at_rest(inst)).eigenvalues
    tiny = replace(inst, parts=NeglectedParts(outer_gimbal=1e-9 * inst.equatorial_inertia))
    assert instrument_kind(tiny) == "full"
    nearly = modes(at_rest(tiny)).eigenvalues
    for k in (2, 4):
        assert abs(nearly[k] - bare[k]) < 1e-6 * abs(bare[k])
    # DOP853: nothing to compile (the expanded equations take heyoka a minute).
    run = {"duration": 60.0, "output_step": 10.0, "solver": "dop853", "tolerance": 1e-10}
    tr = simulate(replace(at_rest(tiny), initial=START), **run)
    ref = simulate(replace(at_rest(inst), initial=START), **run)
    assert tr.liquid is not None and ref.liquid is not None
    assert np.max(np.abs(tr.liquid - ref.liquid)) < 1e-6 * np.max(np.abs(ref.liquid))
    assert np.max(np.abs(tr.alpha - ref.alpha)) < 1e-6 * START.alpha
