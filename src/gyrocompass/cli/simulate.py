"""``gyrocompass simulate``: integrate a scenario and write CSV, JSON summary and a plot."""

from __future__ import annotations

import argparse
import math
import threading
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from gyrocompass.cli import _common, _signals
from gyrocompass.io.export import CSV_ROW_BYTES

# The default limits, checked against the estimate before the run (``--no-limits``
# lifts them), are those of every run.
from gyrocompass.model.scenario import MAX_COMPILE, MAX_SAMPLES, SLOW_PER_SECOND

CSV_NAME, SUMMARY_NAME, PLOT_NAME = "trajectory.csv", "summary.json", "trajectory.png"
OUTPUTS = (CSV_NAME, SUMMARY_NAME, PLOT_NAME)
_EXIT = {"completed": 0, "failed": 1, "interrupted": 130}
EXIT_LOST = 1  # an output could not be written

#: A run estimated longer than this, s, is announced with its estimate.
LONG_RUN = 60.0
#: Samples kept in memory for the plot (every k-th): the CSV gets them all.
PLOT_SAMPLES = 200_000


def register(subparsers: Any) -> None:
    """Add the ``simulate`` command."""
    parser = subparsers.add_parser(
        "simulate",
        help="integrate the full nonlinear equations for a scenario file",
        description=(
            "Integrate the full nonlinear equations of motion for SCENARIO (a TOML file, "
            "see docs/scenario-format.md) and write trajectory.csv, summary.json and "
            "trajectory.png into the output directory.  Before integrating, the run's "
            "samples and time are estimated and checked against --max-samples and "
            "--max-run-time."
        ),
        epilog=(
            "exit status: 0 completed; 1 the solver failed, or an output could not be "
            "written; 2 bad input (nothing is run); 130 interrupted by Ctrl-C, SIGTERM or "
            "SIGHUP (the samples computed up to the stop and the state at the stop are "
            "written)"
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument(
        "--json", action="store_true", help="print the JSON summary on stdout (and only it)"
    )
    parser.add_argument(
        "--out", metavar="DIR", help="output directory (default: out/<scenario name>)"
    )
    parser.add_argument(
        "--duration", metavar="QUANTITY", help='override simulation.duration, e.g. "10 s"'
    )
    parser.add_argument(
        "--output-step", metavar="QUANTITY", help='override simulation.output_step, e.g. "1 ms"'
    )
    parser.add_argument(
        "--solver", metavar="NAME", help="override simulation.solver: taylor, dop853 or radau"
    )
    parser.add_argument(
        "--tolerance", type=float, metavar="X", help="override simulation.tolerance, e.g. 1e-14"
    )
    parser.add_argument(
        "--model",
        metavar="NAME",
        default="exact",
        help="exact (default: the full equations, nutation resolved), averaged (the "
        "nutation-averaged model, docs/voyages.md) or auto (averaged where its rule holds)",
    )
    parser.add_argument("--no-plots", action="store_true", help="do not draw trajectory.png")
    parser.add_argument(
        "--max-samples",
        type=int,
        metavar="N",
        default=MAX_SAMPLES,
        help=f"refuse a run of more than N output samples (default {MAX_SAMPLES:,}, "
        f"about {MAX_SAMPLES * CSV_ROW_BYTES / 1e9:.0f} GB of CSV)",
    )
    parser.add_argument(
        "--max-run-time",
        metavar="QUANTITY",
        help=f"refuse a run estimated to take longer (default {_common.MAX_RUN_TIME_TEXT})",
    )
    parser.add_argument(
        "--no-limits",
        action="store_true",
        help="run even above --max-samples, --max-run-time or the compilation limit",
    )
    parser.set_defaults(handler=run)


def _angle(x: float | None) -> str:
    """A small angle in the coarsest of deg, arcmin, arcsec that shows it above 1."""
    if x is None or not math.isfinite(x):
        return "n/a"
    deg = math.degrees(x)
    if abs(deg) >= 1.0:
        return f"{deg:.6g} deg"
    if abs(deg) * 60.0 >= 1.0:
        return f"{deg * 60.0:.6g} arcmin"
    return f"{deg * 3600.0:.6g} arcsec"


def _instrument_line(s: dict[str, Any]) -> str:
    damping = s["damping_in_force"]
    laws = ", ".join(f"{k} {v:.4g}" for k, v in damping.items()) if damping else "none"
    parts = ", ".join(s["neglected_parts_in_force"])
    return f"  damping in force (SI): {laws}; neglected parts in force: " + (
        parts or "none (pendulum inertia m l^2, gimbal inertias, bearing friction left out)"
    )


def _human_summary(summary: dict[str, Any], files: dict[str, str]) -> str:
    s = summary
    lines = [
        f"{s['name']}: {s['status']}, t = {s['t_reached_s']:.6g} s of {s['t_end_s']:g} s "
        f"({s['solver']}, tolerance {s['tolerance']:g}, {s['steps']} steps, "
        f"{s['n_samples']} samples, {s['model']} model)",
        f"  {s['model_reason']}",
        f"  time: import {s['import_time_s']:.2g} s, "
        f"{'compile' if s['setup'] == 'compiled' else 'set-up'} {s['setup_time_s']:.2g} s, "
        f"integrate {s['wall_time_s']:.3g} s",
        _instrument_line(s),
    ]
    if s["final_state"] is not None:
        alpha, beta, alpha_rate, beta_rate = s["final_state"]
        lines.append(
            f"  at t = {s['final_time_s']:.6g} s: alpha = {_angle(alpha)}, "
            f"beta = {_angle(beta)}, alpha_rate = {alpha_rate:.6g} rad/s, "
            f"beta_rate = {beta_rate:.6g} rad/s"
        )
        lines.append(
            f"  max |alpha| = {_angle(s['max_abs_alpha_rad'])}, "
            f"max |beta| = {_angle(s['max_abs_beta_rad'])}"
        )
    if s["status"] != "completed":
        lines.append(f"  {s['message']}")
    lines.append("  wrote " + ", ".join(files.values()))
    return "\n".join(lines)


def _check_overrides(settings: Any, overrides: dict[str, Any]) -> Any:
    """The settings with the command-line overrides, validated (exit 2) before any
    directory is created; an error names the option when it comes from one."""
    import gyrocompass

    merged = {k: getattr(settings, k) if v is None else v for k, v in overrides.items()}
    try:
        return gyrocompass.SimulationSettings(**merged)
    except gyrocompass.InputError as exc:
        message = str(exc)
        for key, value in overrides.items():
            name = f"simulation.{key}"
            if value is not None and message.startswith(name + " "):
                option = "--" + key.replace("_", "-")
                raise gyrocompass.InputError(f"{option}: {message[len(name) + 1 :]}") from None
        raise


def _size(n_bytes: float) -> str:
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n_bytes >= size:
            return f"{n_bytes / size:.3g} {unit}"
    return f"{n_bytes:.0f} B"


def _check_cost(
    args: argparse.Namespace, scenario: Any, overrides: dict[str, Any], *, exact: bool
) -> Any:
    """Estimate the run and refuse it (one line naming the key) above the limits; warn of
    a long one.  The calibration compiles the integrator, which the run then reuses.  The
    run time is estimated for the ``exact`` model only (the averaged model does not
    resolve the nutation); the number of samples always."""
    from gyrocompass.solvers.estimate import estimate_run

    if args.max_samples < 1:
        raise _common.InputError(
            f"--max-samples must be a positive integer; got {args.max_samples}"
        )
    max_time = _common.max_run_time(args.max_run_time)
    limits = not args.no_limits
    est = estimate_run(scenario, calibrate=False, **overrides)
    if limits:
        _check_samples(args, scenario, overrides, est)
    if not exact:
        return est
    if limits and est.compile_seconds > MAX_COMPILE:
        n = len(scenario.base.harmonics)
        raise _common.InputError(
            f"{args.scenario}: base.harmonics: {n} harmonics would take about "
            f"{_common.wall_time(est.compile_seconds)} to compile for the taylor solver (limit "
            f"{_common.wall_time(MAX_COMPILE)}); use fewer, --solver dop853, or --no-limits"
        )
    est = estimate_run(scenario, **overrides)
    _check_run_time(args, scenario, overrides, est, max_time, limits=limits)
    return est


def _check_samples(
    args: argparse.Namespace, scenario: Any, overrides: dict[str, Any], est: Any
) -> None:
    """Refuse a run of more samples than --max-samples, naming the output step's key."""
    if est.n_samples > args.max_samples:
        sim = scenario.simulation
        key = "--output-step" if overrides["output_step"] is not None else "simulation.output_step"
        duration = overrides["duration"] or sim.duration
        step = overrides["output_step"] or sim.step()
        where = key if key.startswith("--") else f"{args.scenario}: {key}"
        raise _common.InputError(
            f"{where}: {step:g} s over {duration:g} s gives {est.n_samples:,} samples "
            f"(~{_size(est.n_samples * CSV_ROW_BYTES)} of CSV), more than --max-samples "
            f"{args.max_samples:,}; choose a longer output step, or raise --max-samples"
        )


def _check_run_time(
    args: argparse.Namespace,
    scenario: Any,
    overrides: dict[str, Any],
    est: Any,
    max_time: float,
    *,
    limits: bool,
) -> None:
    """Refuse (if ``limits``) a run estimated to take longer than ``max_time``, naming
    the key at fault; warn of a long one."""
    from gyrocompass.solvers.estimate import STEP_SECONDS

    # The limit is checked on the steps at the reference speed per step, which the
    # scenario alone sets; what this machine would take is shown beside it.
    total = est.compile_seconds + est.integration_seconds
    reference = est.reference_seconds
    fastest = est.fastest
    detail = (
        f"{fastest.what} at {fastest.rate:.3g} rad/s, about {est.steps:.2g} integrator steps"
        + ("" if est.measured else ", the integrator failing at once")
    )
    if limits and not reference <= max_time:
        # A sane scenario run for too long is the duration's fault; a motion so fast
        # that a simulated second takes a quarter of an hour is the key's that sets it.
        duration = overrides["duration"] or scenario.simulation.duration
        if (reference - est.compile_seconds) / duration < SLOW_PER_SECOND:
            key = "--duration" if overrides["duration"] is not None else "simulation.duration"
        else:
            key = fastest.key
        where = key if key.startswith("--") else f"{args.scenario}: {key}"
        raise _common.InputError(
            f"{where}: the run is estimated to take {_common.wall_time(reference)} at the "
            f"reference {STEP_SECONDS[est.solver] * 1e6:g} µs a step ({detail}"
            + (f"; {_common.wall_time(total)} measured here" if est.measured else "")
            + f"), more than --max-run-time "
            f"{_common.wall_time(max_time)}; check the value, shorten the duration, or raise "
            "--max-run-time"
        )
    if total > LONG_RUN:
        _common.note(
            f"gyrocompass simulate: this run will take about {_common.wall_time(total)} ({detail}) "
            f"and write {est.n_samples:,} samples (~{_size(est.n_samples * CSV_ROW_BYTES)})"
        )


class _CsvSink:
    """Streams the samples into the CSV; a write error stops the run (its results
    could not be kept) and is reported afterwards."""

    def __init__(self, path: Path, stop: threading.Event, *, liquid: bool) -> None:
        from gyrocompass.io.export import CsvStream

        self.stream = CsvStream(path, liquid=liquid)
        self.stop = stop
        self.error: OSError | None = None
        self.t_written = math.nan

    def __call__(self, t: Any, states: Any) -> None:
        if self.error is not None:
            return
        try:
            self.stream(t, states)
            self.t_written = float(t[-1])
        except OSError as exc:
            self.error = exc
            self.stop.set()


@dataclass(frozen=True)
class _Written:
    """What :func:`_write_outputs` did: the summary, the files written by kind, what was
    lost (each with its reason) and the earlier run's files it removed."""

    summary: dict[str, Any]
    files: dict[str, str]
    lost: list[str]
    removed: list[str]


def _write_outputs(
    args: argparse.Namespace, trajectory: Any, estimate: Any, sink: _CsvSink, out: Path
) -> _Written:
    """Write the CSV, the plot and the summary; each failure is recorded in the list of
    what was lost (the summary says it too) instead of losing the others.  When all
    were written, the outputs of an earlier run that this one did not replace (a plot,
    after a run with --no-plots) are removed."""
    from gyrocompass import io, plots

    files: dict[str, str] = {}
    lost: list[str] = []
    if sink.error is not None:
        sink.stream.discard()
        after = "" if math.isnan(sink.t_written) else f" after t = {sink.t_written:.9g} s"
        lost.append(f"{CSV_NAME} ({sink.error.strerror}{after}; the run was stopped)")
    else:
        try:
            files["csv"] = str(sink.stream.commit())
        except OSError as exc:
            lost.append(f"{CSV_NAME} ({exc.strerror})")
    if not args.no_plots:
        if len(trajectory.t):
            try:
                files["plot"] = str(plots.plot_trajectory(trajectory, out / PLOT_NAME))
            except OSError as exc:
                lost.append(f"{PLOT_NAME} ({exc.strerror})")
        else:
            _common.note("gyrocompass simulate: no samples were computed; no plot drawn")
    summary = io.trajectory_summary(trajectory)
    # The estimate set the integrator up (import, compilation) for the run to reuse.
    summary["import_time_s"] += estimate.import_time
    summary["setup_time_s"] += estimate.setup_time
    if estimate.setup != "none":
        summary["setup"] = estimate.setup
    if sink.error is not None:  # the run was stopped because its results could not be kept
        summary["status"] = "failed"
        summary["message"] = (
            f"stopped: {CSV_NAME} could not be written ({sink.error.strerror}); "
            f"stopped at t = {trajectory.t_reached:.9g} s"
        )
    files["summary"] = str(out / SUMMARY_NAME)
    summary["files"] = files
    summary["lost"] = lost
    try:
        io.atomic_write_text(files["summary"], io.to_json(summary))
    except OSError as exc:
        del files["summary"]
        lost.append(f"{SUMMARY_NAME} ({exc.strerror}; the summary is printed only)")
    written = [Path(f).name for f in files.values()]
    removed = _common.remove_stale(out, OUTPUTS, written) if not lost else []
    return _Written(summary, files, lost, removed)


@dataclass(frozen=True)
class _Plan:
    """A run checked before any work: the scenario, the command line's overrides of its
    ``[simulation]`` and the run's estimated cost."""

    scenario: Any
    overrides: dict[str, Any]
    estimate: Any


def _plan(args: argparse.Namespace) -> _Plan:
    """Load the scenario and check the options against it, before any work."""
    import gyrocompass
    from gyrocompass.solvers import MODELS, choose_model

    scenario = _common.load(args.scenario)
    overrides = {
        "duration": _common.quantity(args.duration, "time", "--duration"),
        "output_step": _common.quantity(args.output_step, "time", "--output-step"),
        "solver": args.solver,
        "tolerance": args.tolerance,
    }
    settings = _check_overrides(scenario.simulation, overrides)
    _common.max_run_time(args.max_run_time)  # a limit no run can meet, refused first
    scenario.base.check_track(settings.duration, scenario.earth.radius)  # not past a pole
    if args.model not in MODELS:
        raise gyrocompass.InputError(
            f"--model must be one of {', '.join(MODELS)}; got {args.model!r}"
        )
    model = choose_model(replace(scenario, simulation=settings), args.model)
    estimate = _check_cost(args, scenario, overrides, exact=model.model == "exact")
    return _Plan(scenario, overrides, estimate)


def run(args: argparse.Namespace) -> int:
    """Load, estimate, integrate while streaming the CSV, write the files, report; the
    exit code follows the run's status (see the command's epilog)."""
    import gyrocompass

    plan = _plan(args)
    scenario, overrides, estimate = plan.scenario, plan.overrides, plan.estimate
    out, what = _common.out_option(args.out, "--out", _common.output_dir(scenario.name))
    lock = _common.prepare_output(out, OUTPUTS, what)
    try:
        # The command line's stop: the integration's signal handler sets it, so that a
        # signal after the run is part of the same stop and cannot cut the writing short.
        stop = _signals.STOP.event
        sink = _CsvSink(out / CSV_NAME, stop, liquid=scenario.instrument.damping.has_ballistic)
        try:
            with _common.ProgressBar(f"simulate {scenario.name}") as progress:
                trajectory = gyrocompass.simulate(
                    scenario,
                    progress=progress,
                    sink=sink,
                    keep=PLOT_SAMPLES,
                    stop=stop,
                    stop_signals=_common.STOP_SIGNALS,
                    model=args.model,
                    **overrides,
                )
            with _common.signals_deferred(_common.STOP_SIGNALS, "writing the results") as deferred:
                written = _write_outputs(args, trajectory, estimate, sink, out)
        finally:
            sink.stream.discard()  # a no-op once committed
    finally:
        lock.release()

    return _report(args, out, trajectory, sink, written, deferred.signum)


def _report(
    args: argparse.Namespace,
    out: Path,
    trajectory: Any,
    sink: _CsvSink,
    written: _Written,
    signum: int | None,
) -> int:
    """Print the run's summary and its one-line notes; the exit code of its status."""
    summary, files, lost, removed = written.summary, written.files, written.lost, written.removed
    if args.json:
        _common.print_json(summary)
    else:
        print(_human_summary(summary, files))
    if lost:  # one line, however many outputs were lost
        _common.note(f"gyrocompass simulate: not written: {'; '.join(lost)}")
    if removed:
        _common.note(
            f"gyrocompass simulate: removed {', '.join(removed)} of an earlier run from {out}"
        )
    if not trajectory.completed and sink.error is None:
        _common.note(
            f"gyrocompass simulate: {trajectory.status} at t = {trajectory.t_reached:.9g} s "
            f"of {trajectory.scenario.simulation.duration:g} s; "
            f"the samples computed so far are in {out}"
        )
    if signum is not None or (trajectory.status == "interrupted" and not lost):
        return _EXIT["interrupted"]
    return EXIT_LOST if lost else _EXIT[trajectory.status]
