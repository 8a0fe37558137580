"""estimate_run(): the cost of a run, known before it, against the run itself."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from gyrocompass.io import load_scenario
from gyrocompass.model import Damping, Harmonic, Scenario
from gyrocompass.solvers import estimate, simulate
from gyrocompass.solvers.estimate import compile_seconds, estimate_run, rates

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_sample_count_is_that_of_the_run(paper_scenario: Scenario) -> None:
    for duration, step in ((0.0105, 1e-3), (0.01, 1e-3), (0.002, None)):
        est = estimate_run(paper_scenario, duration=duration, output_step=step, calibrate=False)
        assert est.n_samples == len(simulate(paper_scenario, duration=duration, output_step=step).t)
    # Counted, not made: 1e12 samples cost nothing to estimate.
    assert estimate_run(paper_scenario, output_step=1e-12, calibrate=False).n_samples == 10**12 + 1


@pytest.mark.parametrize(("solver", "tolerance"), [("taylor", 0.01), ("dop853", 0.15)])
def test_measured_estimate_against_the_run(
    paper_scenario: Scenario, solver: str, tolerance: float
) -> None:
    """The steps measured over the first few hundred steps, scaled to the duration,
    predict the run's steps: the paper's example is steady.  Measured: 5930 against
    5940 Taylor steps (-0.17 %; 1 % leaves room for a calibration cut short by its time
    limit), 18 489 against 19 946 DOP853 evaluations (-7.3 %: the rejected steps'
    evaluations, which the estimate's 12 per step leaves out).  (SciPy's ``steps``
    counts right-hand-side evaluations, 12 per DOP853 step.)"""
    duration = 2.0 if solver == "taylor" else 0.05
    est = estimate_run(paper_scenario, duration=duration, solver=solver)
    tr = simulate(paper_scenario, duration=duration, solver=solver)
    assert est.measured
    per_step = 1 if solver == "taylor" else 12
    assert est.steps * per_step == pytest.approx(tr.steps, rel=tolerance)
    assert est.integration_seconds > 0


def test_the_fastest_motion_and_its_key(paper_scenario: Scenario) -> None:
    """The paper's rotor nutates at J0 Ω / Je (H/Je, the fast root of
    Je ω² − H ω − m l g = 0, to 1e-6 since m l g Je / H² is tiny)."""
    inst = paper_scenario.instrument
    nut = rates(paper_scenario)[0]
    assert nut.key == "rotor.spin" and nut.what == "nutation"
    assert nut.rate == pytest.approx(inst.angular_momentum / inst.equatorial_inertia, rel=1e-6)


def _spin(sc: Scenario, rate: float) -> Scenario:
    inst = sc.instrument
    return replace(sc, instrument=replace(inst, rotor=replace(inst.rotor, spin_rate=rate)))


@pytest.mark.parametrize(
    ("change", "key"),
    [
        (lambda sc: _spin(sc, 1e30 * math.pi / 30), "rotor.spin"),
        (
            lambda sc: replace(sc, instrument=replace(sc.instrument, offset=1e300)),
            "pendulum.offset",
        ),
        (
            lambda sc: replace(
                sc, base=replace(sc.base, harmonics=(Harmonic("heave", 1e30, 1.0),))
            ),
            "base.harmonics[0].amplitude",
        ),
        (
            lambda sc: replace(
                sc, base=replace(sc.base, harmonics=(Harmonic("sway", 0.1, 1e-12),))
            ),
            "base.harmonics[0].period",
        ),
    ],
    ids=["spin", "offset", "amplitude", "period"],
)
def test_absurd_values_give_absurd_estimates(paper_scenario: Scenario, change, key: str) -> None:
    """Finite but absurd inputs: the estimate at the reference speed (measured steps or,
    when the integrator fails at once, from the rate) is over 100 days for a 10 s run,
    a hundred times the command line's default limit of 24 h (the least absurd case,
    the 1e-12 s fluid lag, is 2.4e7 s), and blames the key."""
    est = estimate_run(change(paper_scenario), duration=10.0)
    assert est.fastest.key == key
    assert est.reference_seconds > 100 * 86_400


@pytest.mark.parametrize("slowdown", [0.05, 20.0])
def test_the_deciding_figures_do_not_depend_on_the_machine_speed(
    paper_scenario: Scenario, monkeypatch: pytest.MonkeyPatch, slowdown: float
) -> None:
    """The same calibration on a machine 20 times faster or slower (its clock scaled):
    the steps and the reference time that limits compare are the same, computed from
    the same integrator steps (the calibration stops on a count of steps, not of
    seconds).  Before, a busy machine's slow steps let a 1e30 m/s^2 heave through the
    24 h limit."""
    heave = replace(
        paper_scenario, base=replace(paper_scenario.base, harmonics=(Harmonic("heave", 1.0, 1.0),))
    )
    normal = estimate_run(heave, duration=10.0)
    real = estimate.perf_counter
    origin = real()
    monkeypatch.setattr(estimate, "perf_counter", lambda: origin + (real() - origin) * slowdown)
    scaled = estimate_run(heave, duration=10.0)
    assert normal.measured and scaled.measured
    # Identical steps give identical arithmetic; 1e-12 leaves room for nothing else.
    assert scaled.steps == pytest.approx(normal.steps, rel=1e-12)
    assert scaled.reference_seconds == pytest.approx(normal.reference_seconds, rel=1e-12)
    # The time measured here is only shown: how it scales is the machine's business (on a
    # loaded machine one calibration can take 16 times another), so it is not asserted.


def test_the_steps_never_fall_below_the_fastest_motions_periods(paper_scenario: Scenario) -> None:
    """A 1e30 m/s^2 heave of period 1 s starts at zero acceleration: the first steps do
    not meet it, yet the run must: the steps are at least STEPS_PER_PERIOD times the
    pendulum's periods over the run (sqrt(m l a / J_e) / 2 pi of them a second)."""
    heave = replace(
        paper_scenario, base=replace(paper_scenario.base, harmonics=(Harmonic("heave", 1e30, 1.0),))
    )
    est = estimate_run(heave, duration=1.0)
    inst = heave.instrument
    pendulum = math.sqrt(inst.pendulosity * 1e30 / inst.equatorial_inertia)
    # The rate also counts gravity, and the nutation half-rate: 1e-3 relative of 1e30.
    floor = estimate.STEPS_PER_PERIOD["taylor"] * pendulum / (2 * math.pi)
    assert est.steps >= floor * (1 - 1e-3)
    assert est.reference_seconds > 1e3 * 86_400


def test_compilation_estimate_grows_with_the_harmonics(paper_scenario: Scenario) -> None:
    many = replace(
        paper_scenario,
        base=replace(paper_scenario.base, harmonics=(Harmonic("heave", 0.1, 1.0),) * 1000),
    )
    assert compile_seconds(many, "taylor") > 3600  # measured: 38 s for 100
    assert compile_seconds(many, "dop853") == 0.0
    assert compile_seconds(paper_scenario, "taylor") < 2.0


def _damped(sc: Scenario, **laws: float) -> Scenario:
    return replace(sc, instrument=replace(sc.instrument, damping=Damping(**laws)))


@pytest.mark.parametrize(
    ("laws", "key"),
    [
        ({"inner_viscous": 1e30}, "damping.inner_viscous"),
        ({"azimuth": 1e30}, "damping.azimuth"),
        ({"tilt": 1e30}, "damping.tilt"),
        ({"ballistic": 1e30, "ballistic_lag": 10.0}, "damping.ballistic"),
        ({"ballistic": 1e-4, "ballistic_lag": 1e-12}, "damping.ballistic_lag"),
    ],
    ids=["inner_viscous", "azimuth", "tilt", "ballistic", "ballistic_lag"],
)
def test_absurd_damping_gives_absurd_estimates(
    paper_scenario: Scenario, laws: dict[str, float], key: str
) -> None:
    """The damping's own rates: a viscous law's decay c/J_e, a torque per angle's
    pendulum sqrt(k/J_e), the liquid's relaxation 1/tau.  Absurd values make a 10 s run
    take over 100 days at the reference speed and blame their key (before, the
    integrator failed at t = 0, or the nutation was blamed)."""
    est = estimate_run(_damped(paper_scenario, **laws), duration=10.0)
    assert est.fastest.key == key
    assert est.reference_seconds > 100 * 86_400


def test_the_examples_dampers_leave_the_nutation_fastest() -> None:
    # The example instruments' dampers are slow beside their nutation: it still sets
    # the steps, at the fast root of J_e w^2 - H w - m l g = 0 within 1e-4 (damping in
    # tilt adds c_t = 0.0125 m l g to the stiffness, which moves the root by that times
    # m l g J_e / H^2 relative: 1e-7 and 4e-5 for the two examples).
    for name in ("certify.toml", "certify-small.toml"):
        sc = load_scenario(EXAMPLES / name)
        assert sc.instrument.damping.active and sc.base.acceleration == (0.0, 0.0, 0.0)
        fastest = max(rates(sc), key=lambda r: r.rate)
        inst = sc.instrument
        half = inst.angular_momentum / (2.0 * inst.equatorial_inertia)
        root = half + math.sqrt(
            half**2 + inst.pendulosity * sc.earth.gravity / inst.equatorial_inertia
        )
        assert fastest.key == "rotor.spin"
        assert fastest.rate == pytest.approx(root, rel=1e-4)
