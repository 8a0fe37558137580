"""The paper's claims judged on evidence computed at their own conditions, each pinned to
a method of its own: the torque balance of a gyroscope whose axis turns with the base
(vector mechanics, not the generated equations), closed-form limits, a second integrator
(DOP853) and direct runs of the exact or the nutation-averaged equations."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import root

from gyrocompass.analysis.approximation.drift import exact_drift
from gyrocompass.analysis.steady.equilibrium import equilibrium
from gyrocompass.model import Damping, InitialState, Scenario
from gyrocompass.paper import conclusions, reproduce_paper
from gyrocompass.paper.claims import AZIMUTH_DAMPING, NOTICEABLE, SPINS, TILT, Claim, fixed
from gyrocompass.paper.example import paper_scenario
from gyrocompass.solvers import simulate


@pytest.fixture(scope="module")
def claims() -> dict[str, Claim]:
    # The stability claim's Floquet checks are another module's; the rest is a few s.
    return {c.claim: c for c in conclusions(reproduce_paper(), exact=False)}


def claim(claims: dict[str, Claim], start: str) -> Claim:
    return next(c for text, c in claims.items() if text.startswith(start))


def evidence(c: Claim, quantity: str) -> float:
    e = next(e for e in c.evidence if e.quantity == quantity)
    assert e.exact is not None, quantity
    return e.exact


def torque_balance(sc: Scenario) -> tuple[float, float]:
    """(α*, β*) from the gyroscope's torque balance: an axis at rest in the geographic
    frame turns with it at ω0, so H ω0 × s is the torque about the suspension point; the
    gimbals pass none about the vertical and the inner-gimbal axis, so there it is the
    pendulum's, m l z1 × (a + g e_z).  The rotor's equatorial part J_e ω0 is left out:
    its torque is J_e ω0², 1e-8 of H ω0, so the result is good to ~1e-8 rad."""
    b, earth, ins = sc.base, sc.earth, sc.instrument
    v, k, phi, r = b.speed, b.course, b.latitude, earth.radius
    w0 = np.array(
        [
            -v * math.cos(k) / r,
            earth.rate * math.cos(phi) + v * math.sin(k) / r,
            earth.rate * math.sin(phi) + v * math.sin(k) * math.tan(phi) / r,
        ]
    )
    h, ml = ins.angular_momentum, ins.pendulum_mass * ins.offset

    def residual(q: np.ndarray, apparent: np.ndarray) -> list[float]:
        a, e = q
        s = np.array([-math.sin(a) * math.cos(e), math.cos(a) * math.cos(e), math.sin(e)])
        x1 = np.array([math.cos(a), math.sin(a), 0.0])
        z1 = np.array([math.sin(a) * math.sin(e), -math.cos(a) * math.sin(e), math.cos(e)])
        # In units of H|ω0|, so that the tolerances are relative.
        m = np.cross(w0, s) - ml / h * np.cross(z1, apparent)
        scale = float(np.linalg.norm(w0))
        return [float(m[2]) / scale, float(m @ x1) / scale]

    # Continued from the unaccelerated base in steps of the acceleration: the balance
    # has other roots (the axis pointing south, or far tilted).
    q = np.array([math.atan(-w0[0] / w0[1]), 0.0])
    for f in np.linspace(0.0, 1.0, 11):
        apparent = f * np.array(b.acceleration) + np.array([0.0, 0.0, earth.gravity])
        sol = root(residual, q, args=(apparent,), tol=1e-13)
        # Converged, or already at the root to rounding (hybr then reports no progress).
        assert max(abs(r) for r in residual(sol.x, apparent)) < 1e-12
        q = sol.x
    return float(q[0]), float(q[1])


def test_torque_balance_is_the_equilibrium() -> None:
    # The vector-mechanics balance against the full equations' rest point, and the
    # classical tilt on a base at rest, β* = Hω sin φ/(m l g + Hω cos φ) at α* = 0.
    sc = paper_scenario()
    eq = equilibrium(sc)
    assert torque_balance(sc) == pytest.approx((eq.alpha, eq.beta), abs=1e-7)
    ins, w, phi = sc.instrument, sc.earth.rate, sc.base.latitude
    h, mlg = ins.angular_momentum, ins.pendulum_mass * ins.offset * sc.earth.gravity
    tilt = math.atan(h * w * math.sin(phi) / (mlg + h * w * math.cos(phi)))
    assert torque_balance(fixed(sc)) == pytest.approx((0.0, tilt), abs=1e-9)


def test_inner_frame_judged_by_its_own_threshold(claims: dict[str, Claim]) -> None:
    c = claim(claims, "the base motion causes no noticeable deviation of the inner frame")
    sc = paper_scenario()
    rest, moving = torque_balance(fixed(sc))[1], torque_balance(sc)[1]
    accelerated = replace(fixed(sc), base=replace(fixed(sc).base, acceleration=(1.0, 1.0, 0.0)))
    shift = evidence(c, "steady elevation β*, moving minus fixed base")
    # -5.43 deg: 3.36 deg on a base at rest, -2.08 deg on the example's (1e-7 rad: the
    # balance's J_e terms and the root's tolerance).
    assert shift == pytest.approx(moving - rest, abs=1e-7)
    assert math.degrees(shift) == pytest.approx(-5.43, abs=5e-3)
    acc = evidence(c, "steady elevation β*, constant acceleration alone minus fixed base")
    assert acc == pytest.approx(torque_balance(accelerated)[1] - rest, abs=1e-7)
    # The tilt exceeds the 0.1 deg that counts as noticeable: the claim does not hold
    # (it was "holds in part").
    assert abs(shift) > NOTICEABLE
    assert c.verdict == "does not hold"
    assert all(e.conditions for e in c.evidence)


def test_any_turn_keeps_the_example_acceleration(claims: dict[str, Claim]) -> None:
    c = claim(claims, "whatever turns the ship makes")
    sc = paper_scenario()
    for course, expected in ((0, 0.353), (180, -14.206)):
        s = replace(sc, base=replace(sc.base, course=math.radians(course)))
        got = evidence(c, f"steady azimuth α* at course {course}°, the example's base")
        assert got == pytest.approx(torque_balance(s)[0], abs=1e-7)
        assert math.degrees(got) == pytest.approx(expected, abs=1e-3)
        e = next(e for e in c.evidence if e.exact == got)
        assert e.conditions is not None and "a = (1, 1, 0) m/s²" in e.conditions
    # Without the acceleration, the classical speed error tan δ = v cos K/(Rω cos φ + v sin K).
    b, earth = sc.base, sc.earth
    delta = math.atan(b.speed / (earth.radius * earth.rate * math.cos(b.latitude)))
    got = evidence(c, "steady azimuth α* at course 0°, a steady voyage (no acceleration)")
    assert got == pytest.approx(delta, abs=1e-7)
    assert c.verdict == "does not hold"


def test_fixed_base_swings_about_north_and_settles_only_with_damping(
    claims: dict[str, Claim],
) -> None:
    c = claim(claims, "on a base fixed to the Earth")
    sc = fixed(paper_scenario())
    eq = equilibrium(sc)
    ins, earth, phi = sc.instrument, sc.earth, sc.base.latitude
    h, mlg = ins.angular_momentum, ins.pendulum_mass * ins.offset * earth.gravity
    w_h, w_z, tilt = earth.rate * math.cos(phi), earth.rate * math.sin(phi), eq.beta
    # The slow frequency to leading order in J_e ω/H (docs of modes):
    # ω_s² = (ω_h/H)(m l g + H ω_h + H ω_0z tan β*); J_e's terms are ~1e-7 of it.
    w_s = math.sqrt(w_h / h * (mlg + h * w_h + h * w_z * math.tan(tilt)))
    period = evidence(c, "period of the slow mode, small swings")
    assert period == pytest.approx(2.0 * math.pi / w_s, rel=1e-5)
    assert period / 3600.0 == pytest.approx(8.786, abs=1e-3)  # not 9.37 h: the moving base's
    swing = evidence(c, "swing of α about north (half the range)")
    # A direct exact run from α0 = β0 = 0: over the first 400 s (ω_s t = 0.08) the slow
    # motion is α = -A sin ω_s t; the nutation (1e-7 rad) averages out of the fit.
    run = simulate(sc, duration=400.0, output_step=0.5, tolerance=1e-12)
    fitted = -float(np.linalg.lstsq(np.sin(w_s * run.t)[:, None], run.alpha, rcond=None)[0][0])
    # Linear swing against the exact start: sin β vs β at 3.4 deg and the leading-order
    # ω_s, ~1e-3.
    assert swing == pytest.approx(fitted, rel=3e-3)
    assert math.degrees(swing) == pytest.approx(18.28, abs=0.01)
    approx = next(e for e in c.evidence if e.quantity.startswith("swing")).approximate
    # The averaged model's nonlinear swing: the wide swing makes it 0.4 % larger.
    assert approx == pytest.approx(swing, rel=1e-2)
    assert evidence(c, "decay rate of the slow mode") == 0.0  # rounding, set to zero
    assert evidence(c, "steady azimuth α*, damped") == pytest.approx(0.0, abs=1e-12)
    assert evidence(c, "decay rate of the slow mode, damped") > 0.0
    # Undamped it never settles: "holds in part" (it was "holds").
    assert c.verdict == "holds in part"


def test_averaged_swing_does_not_decay() -> None:
    # The nutation-averaged model over two slow periods: the second swing is the first's.
    sc = fixed(paper_scenario())
    w = 2.0 * math.pi / 31823.75
    run = simulate(sc, duration=2.0 * 2.0 * math.pi / w, output_step=60.0, model="averaged")
    half = len(run.t) // 2
    first, second = np.ptp(run.alpha[:half]), np.ptp(run.alpha[half:])
    assert second == pytest.approx(first, rel=1e-4)


def test_damped_swing_decays_as_the_slow_mode_says(claims: dict[str, Claim]) -> None:
    # The nutation-averaged model with the claim's damping in azimuth, run over three
    # periods from α0 = β0 = 0: the swing shrinks by exp(-σ 2T) from the first period to
    # the third, σ the exact linearisation's decay rate (measured: 0.2616 against 0.2615).
    c = claim(claims, "on a base fixed to the Earth")
    sc = fixed(paper_scenario())
    damped = replace(
        sc, instrument=replace(sc.instrument, damping=Damping(azimuth=AZIMUTH_DAMPING))
    )
    sigma = evidence(c, "decay rate of the slow mode, damped")
    period = 31810.0  # the damped slow period, s (settle_point: 31810.03)
    run = simulate(damped, duration=3.0 * period, output_step=60.0, model="averaged")
    first, third = np.ptp(run.alpha[run.t < period]), np.ptp(run.alpha[run.t >= 2 * period])
    # 1e-2: the sampling (60 s) and the wide swing's nonlinearity; measured 4e-4.
    assert third / first == pytest.approx(math.exp(-2.0 * sigma * period), rel=1e-2)
    # From the undamped swing to within 0.35 deg: ln(A/b)/σ.
    swing = evidence(c, "swing of α about north (half the range)")
    settle = evidence(c, "time to settle from the swing to within 0.35°")
    assert settle == pytest.approx(math.log(swing / math.radians(0.35)) / sigma, rel=1e-9)


def dop853_drift(sc: Scenario, beta0: float) -> float:
    """⟨α̇2⟩/α̇0² by DOP853 at α̇0 = 1 rad/s over 0.04 s (23 nutation periods)."""
    init = InitialState(0.0, beta0, 1.0, 0.0)
    fit = exact_drift(replace(sc, initial=init), duration=0.04, solver="dop853", tolerance=1e-13)
    return fit.alpha_even.slope


def test_magnus_plus_base_judged_where_both_parts_exist(claims: dict[str, Claim]) -> None:
    c = claim(claims, "the azimuth drift is Magnus's term")
    sc = paper_scenario()
    tilt = equilibrium(sc).beta
    for beta0, label, ratio in (
        (tilt, "β0 = β*, the example's steady tilt", 16.46),
        (TILT, f"β0 = {TILT:g} rad", 3.096),
    ):
        moving, rest = dop853_drift(sc, beta0), dop853_drift(fixed(sc), beta0)
        # Another integrator, 100 times the rate and a 0.04 s window against the
        # claim's 0.5 s: the slope changes with the window by ~0.3 %, the rest part's
        # fit at β* is good to ~1 %.
        assert evidence(c, f"⟨α̇2⟩ / α̇0², {label}, moving base") == pytest.approx(moving, rel=1e-2)
        assert evidence(c, f"⟨α̇2⟩ / α̇0², {label}, base at rest") == pytest.approx(rest, rel=2e-2)
        got = evidence(c, f"the base's part over the part at rest, {label}")
        assert got == pytest.approx(abs((moving - rest) / rest), rel=3e-2)
        assert got == pytest.approx(ratio, rel=1e-3)
    # Same order at 0.3 rad, not at the steady tilt (the old verdict rested on a ratio
    # to the vanishing part at β0 = 0).
    assert c.verdict == "holds in part"


def test_base_part_at_zero_tilt_is_the_whole_drift(claims: dict[str, Claim]) -> None:
    c = claim(claims, "with the inner frame started level")
    sc = paper_scenario()
    moving, rest = dop853_drift(sc, 0.0), dop853_drift(fixed(sc), 0.0)
    label = "β0 = 0 (the paper's)"
    base = evidence(c, f"⟨α̇2⟩ / α̇0², {label}: the base's part (moving minus at rest)")
    assert base == pytest.approx(moving - rest, rel=1e-2)
    # At rest the drift vanishes at β0 = 0 (the averaging gives 2e-20): below the fits'
    # error, 1e-3 of the base's part.
    assert abs(rest) < 1e-3 * abs(base)
    assert abs(evidence(c, f"⟨α̇2⟩ / α̇0², {label}, base at rest")) < 1e-3 * abs(base)
    assert c.verdict == "does not hold"


def test_fast_spin_reduces_the_nutation_not_the_steady_deviation(
    claims: dict[str, Claim],
) -> None:
    c = claim(claims, "to reduce the deviation, spin the rotor as fast as possible")
    sc = paper_scenario()
    rows = [e for e in c.evidence if e.quantity.startswith("nutation amplitude")]
    steady = [e for e in c.evidence if e.quantity == "steady azimuth α*"]
    assert len(rows) == len(steady) == len(SPINS)
    for f, row, st in zip(SPINS, rows, steady, strict=True):
        rotor = replace(sc.instrument.rotor, spin_rate=f * sc.instrument.rotor.spin_rate)
        s = replace(sc, instrument=replace(sc.instrument, rotor=rotor))
        # The nutation amplitude per unit rate is J_e/H (the spun-up limit, 1e-5 here).
        je_h = s.instrument.equatorial_inertia / s.instrument.angular_momentum
        assert row.exact == pytest.approx(je_h, rel=1e-4)
        assert st.exact == pytest.approx(torque_balance(s)[0], abs=1e-7)
    # The steady azimuth -27.8, -14.9, -0.04, +9.39 deg at 5000...40000 rpm: not reduced.
    assert [round(math.degrees(e.exact), 1) for e in steady] == [-27.8, -14.9, -0.0, 9.4]  # type: ignore[arg-type]
    assert c.verdict == "holds in part"
