"""What a run will cost, known before it starts: samples, integrator steps, seconds."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from time import perf_counter

import numpy as np

from gyrocompass.equations import System
from gyrocompass.model import Scenario, SimulationSettings
from gyrocompass.solvers.reference import ScipyStepper
from gyrocompass.solvers.simulate import _stepper, count_samples
from gyrocompass.solvers.taylor import TaylorStepper

# Calibration: this many integrator steps; the time limit only bounds a solver so slow
# that 400 steps would take long, and what is measured (steps per simulated second) is
# a rate, whichever of the two ends it.
CALIBRATION_STEPS = 400
CALIBRATION_SECONDS = 5.0
#: Integrator steps per period of the fastest motion, as measured on the paper's example
#: (taylor 5.1 at tolerance 1e-13; dop853 57 steps of 12 evaluations at 1e-10).  The
#: estimate's steps are never fewer than this gives: a motion the first steps do not
#: meet yet (a heave that starts at zero) still counts.
STEPS_PER_PERIOD = {"taylor": 5.0, "dop853": 50.0, "radau": 35.0}
#: The reference seconds per integrator step of this kind of machine (2 cores, measured
#: on the paper's example with the step callback: taylor 1.4-2.9 µs, dop853 0.14 ms),
#: rounded up.  Limits compare the steps at this speed, so that a run is refused or
#: accepted alike on a fast machine and on a busy one; the measured time is shown.
STEP_SECONDS = {"taylor": 3e-6, "dop853": 4e-4, "radau": 4e-3}
# JIT compilation of the Taylor integrator, s, against the number of base harmonics n:
# about 0.7 + 0.004 n² (measured with 0, 10, 40 and 100 harmonics: 0.7, 2.7, 6.6, 38 s).
COMPILE_BASE_S, COMPILE_PER_HARMONIC2_S = 0.7, 0.004


@dataclass(frozen=True)
class RateSource:
    """One rate the integrator has to follow, rad/s, and the scenario key setting it."""

    rate: float
    key: str
    what: str


@dataclass(frozen=True)
class RunEstimate:
    """The expected cost of a :func:`~gyrocompass.solvers.simulate` run.

    Attributes
    ----------
    n_samples
        Output samples (exact).
    fastest
        The fastest motion the integrator has to follow (nutation, pendulum, a
        harmonic of the base, an initial rate), with the key that sets it.
    steps
        Expected integrator steps: the larger of ``duration`` times the steps per
        simulated second measured over the first :data:`CALIBRATION_STEPS` steps of
        the run itself and the fastest motion's periods times
        :data:`STEPS_PER_PERIOD`.  It depends on the scenario alone, not on the
        machine's speed.
    compile_seconds
        Expected JIT compilation time (0 if nothing to compile or already compiled).
    integration_seconds
        Expected wall-clock time of the integration on this machine: ``steps`` times
        the measured time per step (the reference time per step when not measured).
    reference_seconds
        ``compile_seconds`` plus ``steps`` times the reference
        :data:`STEP_SECONDS`: the machine-independent figure that limits such as
        ``--max-run-time`` are checked against.
    solver
        The solver estimated for.
    import_time, setup_time, setup
        What setting up the integrator for the calibration cost: the import of its
        library, s, then compilation or a cached copy, s (``setup`` as in
        :class:`~gyrocompass.solvers.Trajectory`); the run that follows reuses both.
    measured
        False if the calibration was not run or failed (non-finite values at once):
        ``steps`` and ``integration_seconds`` then come from the fastest rate and
        :data:`STEPS_PER_PERIOD`, :data:`STEP_SECONDS`.
    """

    n_samples: int
    fastest: RateSource
    steps: float
    compile_seconds: float
    integration_seconds: float
    measured: bool
    reference_seconds: float
    solver: str = "taylor"
    import_time: float = 0.0
    setup_time: float = 0.0
    setup: str = "none"


def rates(scenario: Scenario) -> list[RateSource]:
    r"""The rates of motion that set the integrator's steps, each with its key.

    The free motion of a pendulous gyroscope has the two frequencies of
    :math:`J_e\omega^2 - H\omega - k = 0`, with :math:`k` its torques per angle: the
    pendulum's :math:`m l g'` (``g'`` = gravity plus the base's accelerations), and
    those of the damping, damping in tilt :math:`c_t` and the liquid ballistic
    :math:`k_b(1 + |\varepsilon|)`.  The fast one,
    :math:`H/2J_e + \sqrt{(H/2J_e)^2 + k/J_e}`, is the nutation (set by the spin) or a
    pendulum (set by the offset, gravity or an acceleration, or by the damping's
    stiffness), whichever term dominates.  Viscous damping :math:`c` decays at up to
    :math:`c/J_e` (the inertia about either gimbal axis is at least :math:`J_e`), the
    ballistic's liquid relaxes at :math:`1/\tau`; the base's harmonics, its deck
    oscillations and the initial rates add theirs.
    """
    inst, base, earth = scenario.instrument, scenario.base, scenario.earth
    damping = inst.damping
    je, h, ml = inst.equatorial_inertia, abs(inst.angular_momentum), abs(inst.pendulosity)
    accel = [("earth.gravity", abs(earth.gravity))]
    accel += [(f"base.acceleration[{i}]", abs(a)) for i, a in enumerate(base.acceleration)]
    accel += [
        (f"base.harmonics[{i}].amplitude", abs(hm.amplitude)) for i, hm in enumerate(base.harmonics)
    ]
    g_key, g_max = max(accel, key=lambda ka: ka[1])
    g_eff = sum(a for _, a in accel)
    # The pendulum's rate grows with m l and with g': blame the larger excess.
    pendulum_key = "pendulum.offset" if g_max <= 10.0 * abs(earth.gravity) + 1.0 else g_key
    stiffness = [
        (pendulum_key, ml * g_eff),
        ("damping.tilt", abs(damping.tilt)),
        ("damping.ballistic", damping.ballistic * (1.0 + abs(damping.ballistic_offset))),
    ]
    half_nut = h / (2.0 * je)
    pend2 = sum(k for _, k in stiffness) / je
    fast = half_nut + math.sqrt(half_nut**2 + pend2)
    if half_nut**2 >= pend2:
        nature = RateSource(fast, "rotor.spin", "nutation")
    else:
        nature = RateSource(fast, max(stiffness, key=lambda kk: kk[1])[0], "pendulum")
    out = [nature]
    out += [
        RateSource(abs(c) / je, f"damping.{name}", "viscous damping")
        for name, c in (
            ("azimuth", damping.azimuth),
            ("outer_viscous", damping.outer_viscous),
            ("inner_viscous", damping.inner_viscous),
        )
    ]
    if damping.ballistic > 0.0:
        out.append(RateSource(1.0 / damping.ballistic_lag, "damping.ballistic_lag", "fluid lag"))
    out += [
        RateSource(hm.angular_frequency, f"base.harmonics[{i}].period", "harmonic")
        for i, hm in enumerate(base.harmonics)
    ]
    out += [
        RateSource(osc.angular_frequency, f"base.oscillations[{i}].period", "deck oscillation")
        for i, osc in enumerate(base.oscillations)
    ]
    out += [
        RateSource(abs(scenario.initial.alpha_rate), "initial.alpha_rate", "initial rate"),
        RateSource(abs(scenario.initial.beta_rate), "initial.beta_rate", "initial rate"),
    ]
    return out


def compile_seconds(scenario: Scenario, solver: str) -> float:
    """Expected JIT compilation time of the integrator, s (see the module constants)."""
    if solver != "taylor":
        return 0.0
    n = len(scenario.base.harmonics)
    return COMPILE_BASE_S + COMPILE_PER_HARMONIC2_S * n * n


@dataclass(frozen=True)
class _Calibration:
    """What the calibration's first steps did: ``err`` the integrator's message (None if
    none), ``wall`` their time, s, ``reached`` the simulated time reached, s, ``steps``
    their number."""

    err: str | None
    wall: float
    reached: float
    steps: int


def _settings(
    scenario: Scenario,
    duration: float | None,
    output_step: float | None,
    solver: str | None,
    tolerance: float | None,
) -> SimulationSettings:
    """The scenario's simulation settings with the given overrides."""
    s = scenario.simulation
    return SimulationSettings(
        duration=s.duration if duration is None else duration,
        output_step=s.output_step if output_step is None else output_step,
        solver=s.solver if solver is None else solver,
        tolerance=s.tolerance if tolerance is None else tolerance,
    )


def _analytic(scenario: Scenario, settings: SimulationSettings) -> RunEstimate:
    """The estimate from the fastest rate alone, nothing run."""
    n = count_samples(settings.duration, settings.step())
    fastest = max(rates(scenario), key=lambda r: r.rate)
    compile_s = compile_seconds(scenario, settings.solver)
    periods = settings.duration * fastest.rate / (2.0 * math.pi)
    analytic_steps = periods * STEPS_PER_PERIOD[settings.solver]
    step_s = STEP_SECONDS[settings.solver]
    return RunEstimate(
        n,
        fastest,
        analytic_steps,
        compile_s,
        analytic_steps * step_s,
        False,
        compile_s + analytic_steps * step_s,
        settings.solver,
    )


def _calibrate(
    scenario: Scenario, system: System, stepper: TaylorStepper | ScipyStepper, duration: float
) -> _Calibration:
    """Run ``stepper`` from the initial state for the calibration's first steps, then
    close it."""
    try:
        stepper.reset(0.0, system.initial_state(scenario), system.parameters(scenario))
        seg = scenario.base.segments(duration)[0]
        stepper.set_pars(system.parameters(scenario, seg.speed_rate, seg.course_rate), seg.end)
        start, steps = perf_counter(), 0

        def keep_going(t: float) -> bool:  # SciPy: after every step
            nonlocal steps
            steps += 1
            return steps < CALIBRATION_STEPS and perf_counter() - start < CALIBRATION_SECONDS

        try:
            with np.errstate(over="raise", invalid="raise", divide="raise"):
                if isinstance(stepper, TaylorStepper):  # one block of the first steps
                    end = min(seg.end, duration)
                    err = stepper.advance(end, lambda t: False, CALIBRATION_STEPS)
                    steps = stepper.steps
                else:
                    err = stepper.advance(min(seg.end, duration), keep_going)
        except (ArithmeticError, ValueError):
            err = "non-finite values"
        wall, reached = perf_counter() - start, stepper.time
    finally:
        if isinstance(stepper, TaylorStepper):
            stepper.close()
    return _Calibration(err=err, wall=wall, reached=reached, steps=steps)


def estimate_run(
    scenario: Scenario,
    *,
    duration: float | None = None,
    output_step: float | None = None,
    solver: str | None = None,
    tolerance: float | None = None,
    calibrate: bool = True,
) -> RunEstimate:
    """Estimate the cost of ``simulate(scenario, ...)`` with the same overrides.

    The integrator is set up (for heyoka: compiled, then reused by the run itself) and
    run from the initial state for at most :data:`CALIBRATION_STEPS` steps or
    :data:`CALIBRATION_SECONDS`; the steps per simulated second and the time per step
    measured there give the estimate for the whole duration.  With
    ``calibrate=False`` nothing is run (nothing compiled): the estimate is the
    analytic one.
    """
    settings = _settings(scenario, duration, output_step, solver, tolerance)
    analytic = _analytic(scenario, settings)
    if not calibrate:
        return analytic
    compile_s, analytic_steps = analytic.compile_seconds, analytic.steps
    step_s = STEP_SECONDS[settings.solver]
    system = System.of(scenario)
    stepper = _stepper(scenario, system, settings.solver, settings.tolerance)
    if stepper.setup != "compiled":
        compile_s = 0.0
    analytic = replace(
        analytic,
        import_time=stepper.import_time,
        setup_time=stepper.setup_time,
        setup=stepper.setup,
    )
    run = _calibrate(scenario, system, stepper, settings.duration)
    if run.err or not (run.reached > 0.0 and math.isfinite(run.reached)) or run.steps == 0:
        return replace(
            analytic,
            compile_seconds=compile_s,
            reference_seconds=compile_s + analytic_steps * step_s,
        )
    per_second = settings.duration / run.reached
    total_steps = max(run.steps * per_second, analytic_steps)
    return replace(
        analytic,
        steps=total_steps,
        compile_seconds=compile_s,
        integration_seconds=run.wall / run.steps * total_steps,
        measured=True,
        reference_seconds=compile_s + total_steps * step_s,
    )
