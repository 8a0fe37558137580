"""``gyrocompass stability``: a Floquet stability chart (or one point) of a scenario on a
periodically shaken base."""

from __future__ import annotations

import argparse
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gyrocompass.cli import _common

CSV_NAME, NPZ_NAME, JSON_NAME, PLOT_NAME = (
    "stability.csv",
    "stability.npz",
    "stability.json",
    "stability.png",
)
CHECKPOINT_NAME = "stability.checkpoint.npz"
AXES = ("heave", "sway", "surge", "roll", "pitch", "yaw")


def register(subparsers: Any) -> None:
    """Add the ``stability`` command."""
    parser = subparsers.add_parser(
        "stability",
        help="Floquet stability chart of a scenario on a vibrating base",
        description=(
            "Floquet analysis of the exact equations of motion of SCENARIO, its ship on a "
            "steady course and speed, shaken by one harmonic along --axis.  With ranges "
            "(--frequency A..B --amplitude C..D --grid NxM) it writes stability.csv, "
            "stability.npz, stability.json and stability.png into the output directory; "
            "with single values (--frequency F --amplitude A) it prints the multipliers."
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument(
        "--frequency",
        metavar="RANGE",
        help='angular frequency or range, e.g. "7296.6 rad/s" or "7296.6..7296.61 rad/s" '
        "(required but with --combination)",
    )
    parser.add_argument(
        "--amplitude",
        required=True,
        metavar="RANGE",
        help='amplitude or range: an acceleration ("0..10 m/s^2") or, for roll, pitch, yaw, '
        'an angle ("0..1 arcsec")',
    )
    parser.add_argument("--grid", metavar="NxM", help="N frequencies by M amplitudes, e.g. 40x20")
    parser.add_argument("--axis", choices=AXES, default="heave", help="excitation axis")
    parser.add_argument(
        "--refine",
        metavar="QUANTITY",
        help='locate each stable/unstable edge by bisection to this tolerance, e.g. "1e-6 rad/s"',
    )
    parser.add_argument(
        "--slow",
        action="store_true",
        help="excitations far below the nutation: the slow analysis (docs/stability.md)",
    )
    parser.add_argument(
        "--slow-method",
        choices=("reduced", "scaled"),
        help="with --slow: the reduced model's Floquet analysis (default) or the scaled "
        "inertia, extrapolated",
    )
    parser.add_argument(
        "--combination",
        choices=("sum", "difference"),
        help="locate the combination tongue nu ~ omega_n +- omega_s at one --amplitude: by "
        "averaging about the forced response and by Floquet analysis (docs/stability.md)",
    )
    parser.add_argument("--workers", type=int, metavar="N", help="processes (default: all cores)")
    parser.add_argument(
        "--max-run-time",
        metavar="QUANTITY",
        help=f"refuse an analysis estimated to take longer (default {_common.MAX_RUN_TIME_TEXT})",
    )
    parser.add_argument("--out", metavar="DIR", help="output directory (default: out/<name>)")
    parser.add_argument("--json", action="store_true", help="print the JSON summary (only it)")
    parser.add_argument("--no-plots", action="store_true", help="do not draw stability.png")
    parser.add_argument(
        "--colour",
        choices=("exponent", "e-folding"),
        default="exponent",
        help="colour the unstable cells of stability.png by the largest exponent (1/s) or "
        "by the e-folding time of the growth (s)",
    )
    parser.set_defaults(handler=run)


_RANGE = re.compile(r"^\s*(.*?)\s*\.\.\s*(.*?)\s*$")
_NUMBER = re.compile(r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def parse_range(text: str, kind: Any, option: str) -> tuple[float, float | None]:
    """``"A..B unit"`` (or ``"A unit..B unit"``) as SI ``(A, B)``; a single value as
    ``(A, None)``.  A bare lower number takes the upper value's unit."""
    from gyrocompass import InputError

    match = _RANGE.match(text)
    if match is None:
        value = _common.quantity(text, kind, option)
        assert value is not None
        return value, None
    low, high = match.groups()
    number = _NUMBER.match(high)
    if number is None or not low:
        raise InputError(
            f"{option}: expected a range A..B with a unit, e.g. '0..10 m/s^2'; got {text!r}"
        )
    unit = high[number.end() :].strip()
    if _NUMBER.fullmatch(low) and unit:
        low = f"{low} {unit}"
    lo = _common.quantity(low, kind, option)
    hi = _common.quantity(high, kind, option)
    assert lo is not None and hi is not None
    return lo, hi


def _grid(text: str | None) -> tuple[int, int]:
    from gyrocompass import InputError
    from gyrocompass.analysis.stability import CELL_BYTES, MAX_CHART_CELLS

    if text is None:
        raise InputError("--grid: ranges need a grid size NxM (frequencies x amplitudes)")
    match = re.fullmatch(r"\s*([-+]?\d+)\s*[xX×]\s*([-+]?\d+)\s*", text)
    if match is None:
        raise InputError(f"--grid: expected NxM with positive integers, e.g. 40x20; got {text!r}")
    n, m = int(match.group(1)), int(match.group(2))
    if n < 1 or m < 1:
        raise InputError(f"--grid: sizes must be positive integers; got {n}x{m}")
    if n * m > MAX_CHART_CELLS:
        raise InputError(
            f"--grid: a chart may have at most {MAX_CHART_CELLS:,} cells (about "
            f"{MAX_CHART_CELLS * CELL_BYTES / 1e9:.1f} GB of arrays; e.g. 2000x2000); got "
            f"{n}x{m} = {n * m:,}; use a coarser grid or chart a narrower range"
        )
    return n, m


def _check_cost(
    scenario: Any,
    args: argparse.Namespace,
    frequencies: tuple[float, ...],
    amplitude: float,
    points: int,
) -> None:
    """Refuse, before any work, an analysis estimated to take longer than
    --max-run-time (one line naming what makes it slow): its costliest point (the
    extreme frequencies at the largest amplitude) times the points over the workers."""
    import os

    from gyrocompass import InputError
    from gyrocompass.analysis.stability import Excitation
    from gyrocompass.analysis.stability.cost import floquet_cost

    limit = _common.max_run_time(args.max_run_time)
    costs = [
        floquet_cost(
            scenario,
            Excitation(args.axis, amplitude, nu),
            slow=args.slow,
            slow_method=args.slow_method,
        )
        for nu in frequencies
    ]
    worst = max(costs, key=lambda c: c.seconds)
    workers = min(args.workers or os.cpu_count() or 1, points)
    total = worst.seconds * points / workers
    if total <= limit:
        return
    fast = worst.fastest
    detail = (
        f"{fast.what} at {fast.rate:.3g} rad/s over an excitation period of {worst.period:.3g} "
        f"s, about {worst.steps:.2g} Taylor steps a point"
    )
    if worst.seconds <= limit:
        where, hint = "--grid", "use fewer points or more --workers"
    elif fast.key.startswith("base.harmonics[0].amplitude"):
        where, hint = "--amplitude", "check the value"
    elif fast.key.startswith("base.") or fast.what.startswith(("nutation", "north-seeking")):
        where = "--frequency"
        hint = "check the value" + ("" if args.slow else ", or use --slow far below the nutation")
    else:
        where, hint = f"{args.scenario}: {fast.key}", "check the value"
    raise InputError(
        f"{where}: the analysis is estimated to take {_common.wall_time(total)} ({detail}), "
        f"more than --max-run-time {_common.wall_time(limit)}; {hint}, or raise "
        "--max-run-time"
    )


def _point(scenario: Any, args: argparse.Namespace, nu: float, amp: float) -> int:
    from gyrocompass.analysis.stability import (
        Excitation,
        FloquetError,
        floquet,
        periodic_motions,
        slow_floquet,
    )

    try:
        if args.slow:
            slow = slow_floquet(scenario, Excitation(args.axis, amp, nu), method=args.slow_method)
            return _slow_point(scenario, args, nu, amp, slow)
        res = floquet(scenario, Excitation(args.axis, amp, nu))
        motions = periodic_motions(scenario, Excitation(args.axis, amp, nu))
    except FloquetError as exc:
        _common.note(
            f"gyrocompass stability: the Floquet analysis of {args.axis} {amp:.6g} at nu = "
            f"{nu:.6g} rad/s failed: {exc}"
        )
        return 1
    data = {
        "axis": args.axis,
        "angular_frequency_rad_s": nu,
        "amplitude": amp,
        **res.to_dict(),
    }
    data["periodic_motions"] = motions.to_dict()
    if args.json:
        _common.print_json(data)
        return 0
    print(
        f"{scenario.name}: {args.axis} {amp:.6g} at nu = {nu:.12g} rad/s "
        f"(T = {res.period:.6g} s): {data['verdict']}"
    )
    if not res.converged:
        print(f"  {res.reason}")
        return 0
    if len(motions.motions) > 1:
        print(f"  {len(motions.motions)} periodic motions: {motions.verdict}")
        for k, m in enumerate(motions.motions):
            print(
                f"  motion {k + 1}: response {m.alpha_amplitude:.4g} rad (alpha), "
                f"{m.beta_amplitude:.4g} rad (beta): {m.verdict}, largest exponent "
                f"{m.floquet.largest_exponent:.6e} 1/s"
            )
        print("  the multipliers below are those of the motion continued from the rest point")
    for k, mu in enumerate(res.multipliers):
        print(
            f"  mu{k + 1} = {mu.real:+.15f} {mu.imag:+.15f}i   |mu| - 1 = {abs(mu) - 1.0:+.3e}   "
            f"exponent = {res.exponents[k]:+.6e} 1/s"
        )
    print(
        f"  largest exponent {res.largest_exponent:.6e} 1/s; margin {res.margin:.2e}; "
        f"|det M - 1| = {res.determinant_error:.1e}; pairing error {res.pairing_error:.1e}"
    )
    return 0


def _slow_point(scenario: Any, args: argparse.Namespace, nu: float, amp: float, res: Any) -> int:
    """Report one slow analysis: the real instrument's exponent, error bar, multipliers."""
    data = {"axis": args.axis, "angular_frequency_rad_s": nu, "amplitude": amp, **res.to_dict()}
    if args.json:
        _common.print_json(data)
        return 0
    how = (
        "the reduced model (precession equations)"
        if res.method == "reduced"
        else f"J_e scaled by {res.inertia_scale:.4g}, 2x and 4x, extrapolated"
    )
    print(
        f"{scenario.name}: {args.axis} {amp:.6g} at nu = {nu:.12g} rad/s "
        f"(T = {res.period:.6g} s): {res.verdict}"
    )
    if not res.converged:
        print(
            f"  slow analysis by {how}: the shooting found no periodic motion near the rest point"
        )
        return 0
    print(
        f"  slow analysis by {how}: largest exponent {res.largest_exponent:.6e} "
        f"+- {res.exponent_error:.1e} 1/s"
    )
    for k, mu in enumerate(res.multipliers):
        print(
            f"  north-seeking mu{k + 1} = {mu.real:+.15f} {mu.imag:+.15f}i   "
            f"|mu| - 1 = {abs(mu) - 1.0:+.3e}"
        )
    return 0


@dataclass(frozen=True)
class _Prediction:
    """The averaging's boundaries to draw over a chart, and what the figure says about
    those it lacks."""

    bounds: list[Any]
    curves: list[Any]
    notes: list[str]


def _predicted(scenario: Any, axis: str, freqs: Any, amps: Any) -> _Prediction:
    """The averaging boundaries (Krylov-Bogolyubov, first and second order) inside the
    chart, to draw over it; none, with a note on the figure and on stderr, where the
    averaging is undefined (a damped instrument) or predicts no tongue here."""
    import numpy as np

    from gyrocompass import ComputationError, InputError
    from gyrocompass.analysis.stability.vibration import predicted_boundaries, vibration_analysis
    from gyrocompass.plots import BoundaryCurve

    try:
        analysis = vibration_analysis(scenario, axis)
    except (InputError, ComputationError) as exc:
        _common.note(f"gyrocompass stability: no averaging boundaries drawn: {exc}")
        return _Prediction([], [], [f"no averaging prediction: {exc}"])
    window = (freqs[0], freqs[-1])
    bounds = list(predicted_boundaries(analysis, amps, frequency_range=window))
    notes = []
    if not bounds:
        notes.append(
            "no averaging prediction: no tongue of the first harmonic opens between "
            f"{freqs[0]:.10g} and {freqs[-1]:.10g} rad/s"
        )
    else:
        try:
            second = predicted_boundaries(analysis, amps, frequency_range=window, order=2)
        except ComputationError as exc:
            second = ()
            notes.append(f"no second-order prediction: {exc}")
        if not second and not notes and axis not in ("surge", "sway", "heave"):
            notes.append(
                "no second-order prediction: its coefficients are derived for an "
                "acceleration of the base (surge, sway, heave), not for a deck oscillation"
            )
        missing = sorted({b.symbol for b in bounds} - {b.symbol for b in second})
        if missing and axis in ("surge", "sway", "heave"):
            notes.append(
                f"no second-order tongue of {', '.join(missing)} found about the first "
                "order's centre"
            )
        moved = [
            max(abs(np.subtract(b.lower, a.lower)).max(), abs(np.subtract(b.upper, a.upper)).max())
            for a, b in zip(bounds, second, strict=False)
            if a.label == b.label
        ]
        if moved:
            notes.append(
                f"the second order moves the first order's edges by at most {max(moved):.2g} "
                "rad/s on this chart"
            )
        bounds += second
    styles = {1: "-", 2: "--"}
    curves = [BoundaryCurve(b.legend, *b.outline(), styles[b.order]) for b in bounds]
    return _Prediction(bounds, curves, notes)


#: The model's keys that --frequency and --amplitude set: their errors name the option.
OPTION_KEYS = {
    "excitation.angular_frequency": "--frequency",
    "harmonic.amplitude": "--amplitude",
    "oscillation.amplitude": "--amplitude",
}


def run(args: argparse.Namespace) -> int:
    """Parse and check every input, then compute, write and report."""
    try:
        with _common.options_named(OPTION_KEYS):
            return _run(args)
    except _common.InputError as exc:
        # The library's advice names its function; here the choice is the option.
        message = str(exc)
        if args.slow and message.endswith("use floquet()"):
            raise _common.InputError(
                message.removesuffix("use floquet()") + "drop --slow"
            ) from None
        raise


def _run(args: argparse.Namespace) -> int:
    from gyrocompass import InputError
    from gyrocompass.analysis.stability import chart_grid, finest_refinement

    scenario = _common.load(args.scenario)
    amp_kind = "angle" if args.axis in ("roll", "pitch", "yaw") else "acceleration"
    if args.combination is not None:
        return _combination(scenario, args, amp_kind)
    if args.frequency is None:
        raise InputError("--frequency is required (a value or a range) unless --combination")
    f_lo, f_hi = parse_range(args.frequency, "angular_rate", "--frequency")
    a_lo, a_hi = parse_range(args.amplitude, amp_kind, "--amplitude")
    if (f_hi is None) != (a_hi is None):
        raise InputError(
            "--frequency and --amplitude must both be ranges or both single values; got "
            f"--frequency {args.frequency!r} and --amplitude {args.amplitude!r}"
        )
    if args.slow_method is not None and not args.slow:
        raise InputError(f"--slow-method: only with --slow; got {args.slow_method!r}")
    args.slow_method = args.slow_method or "reduced"
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers must be a positive integer; got {args.workers}")
    refine = _common.quantity(args.refine, "angular_rate", "--refine")
    if refine is not None and refine <= 0.0:
        raise InputError(f"--refine must be a positive tolerance; got {args.refine!r}")
    if f_hi is None or a_hi is None:
        _check_cost(scenario, args, (f_lo,), a_lo, 1)
        return _point(scenario, args, f_lo, a_lo)

    n, m = _grid(args.grid)
    freqs = chart_grid(f_lo, f_hi, n, "--frequency")
    amps = chart_grid(a_lo, a_hi, m, "--amplitude")
    if refine is not None and refine < finest_refinement(f_hi):
        raise InputError(
            f"--refine must be at least {finest_refinement(f_hi):.3g} rad/s, what floating "
            f"point resolves at {f_hi:.9g} rad/s (a finer bisection never ends); got "
            f"{args.refine!r}"
        )
    largest = a_hi if abs(a_hi) >= abs(a_lo) else a_lo
    _check_cost(scenario, args, (f_lo, f_hi), largest, n * m)
    out, what = _common.out_option(args.out, "--out", _common.output_dir(scenario.name))
    names = (CSV_NAME, NPZ_NAME, JSON_NAME, PLOT_NAME, CHECKPOINT_NAME)
    lock = _common.prepare_output(out, names, what)
    try:
        return _chart(scenario, args, freqs, amps, refine, out)
    finally:
        lock.release()


def _combination(scenario: Any, args: argparse.Namespace, amp_kind: str) -> int:
    """Locate one combination tongue at one amplitude and print it."""
    from gyrocompass import InputError
    from gyrocompass.analysis.stability import combination_tongue

    if args.axis not in ("surge", "sway", "heave"):
        raise InputError(f"--combination needs --axis surge, sway or heave; got {args.axis!r}")
    if args.frequency is not None or args.grid is not None or args.slow:
        raise InputError(
            "--combination finds the frequency itself: drop --frequency, --grid and --slow"
        )
    amp, high = parse_range(args.amplitude, amp_kind, "--amplitude")
    if high is not None or amp <= 0.0:
        raise InputError(
            f"--amplitude: --combination needs one positive amplitude; got {args.amplitude!r}"
        )
    ct = combination_tongue(scenario, args.axis, amp, kind=args.combination)
    if args.json:
        _common.print_json(ct.to_dict())
        return 0
    print(f"{scenario.name}: {args.combination} combination tongue, {args.axis} {amp:.6g}")
    rows = (
        ("first-order averaging about the rest point", ct.first_order),
        ("averaging about the forced response", ct.predicted),
        ("Floquet (converged periodic motions)", ct.floquet),
    )
    for what, t in rows:
        if t is None:
            print(f"  {what}: closed")
            continue
        print(
            f"  {what}: centre {t.centre:.13g} rad/s, edges {t.lower:.13g} .. "
            f"{t.upper:.13g} (width {t.width:.3g}), growth {t.growth_rate:.4g} 1/s"
        )
    print(
        f"  Floquet centre {ct.displacement:+.1f} first-order widths from the first order's; "
        f"averaging about the response {ct.prediction_error:+.3f} Floquet widths from it"
    )
    print(
        f"  modes about the response: omega_n' = {ct.nutation_frequency:.13g} rad/s, "
        f"omega_s' = {ct.slow_frequency:.6g} rad/s"
    )
    return 0


def _chart(
    scenario: Any, args: argparse.Namespace, freqs: Any, amps: Any, refine: Any, out: Path
) -> int:
    """Compute the chart into ``out`` (checked and locked), write and report it."""
    from gyrocompass.analysis.stability import stability_chart

    n, m = len(freqs), len(amps)
    checkpoint = out / CHECKPOINT_NAME
    with _common.ProgressBar(f"stability {scenario.name}", counting="points") as bar:
        chart = stability_chart(
            scenario,
            args.axis,
            freqs,
            amps,
            workers=args.workers,
            checkpoint=checkpoint,
            refine=refine,
            slow=args.slow,
            slow_method=args.slow_method,
            progress=lambda done, total: bar(float(done), float(total)),
        )
    # A signal now waits until the files are written.
    with _common.signals_deferred(_common.STOP_SIGNALS, "writing the chart") as deferred:
        result = _write_chart(scenario, args, chart, freqs, amps, out)
        if result is None:
            return 1
    files = result.files
    # A figure left by an earlier chart (this one run with --no-plots) is not this one's.
    written = [Path(v).name for v in files.values()]
    removed = _common.remove_stale(out, (CSV_NAME, NPZ_NAME, JSON_NAME, PLOT_NAME), written)
    earlier = f"removed {', '.join(removed)} of an earlier run"
    if removed and chart.complete:  # else said in the one line of the interruption
        _common.note(f"gyrocompass stability: {earlier}")
    summary = chart.summary()
    if "plot" in files and result.prediction is not None:
        drawn = result.prediction.bounds
        summary["predicted_boundaries"] = [b.label for b in drawn if b.order == 1]
        summary["predicted_boundaries_second_order"] = [b.label for b in drawn if b.order == 2]
        summary["prediction_notes"] = result.prediction.notes
    summary["files"] = {k: str(v) for k, v in files.items()}
    if args.json:
        _common.print_json(summary)
    else:
        _print_chart(scenario.name, args.axis, chart, summary, n, m)
    if not chart.complete:
        _common.note(
            f"gyrocompass stability: interrupted after {chart.computed} of {n * m} points; "
            f"they are in {checkpoint} and a rerun resumes from them"
            + (f" ({earlier})" if removed else "")
        )
        return 130
    checkpoint.unlink(missing_ok=True)
    return 0 if deferred.signum is None else 130


@dataclass(frozen=True)
class _Written:
    """The files a chart was written to (by kind), and the predictions drawn."""

    files: dict[str, Any]
    prediction: _Prediction | None


def _write_chart(
    scenario: Any, args: argparse.Namespace, chart: Any, freqs: Any, amps: Any, out: Path
) -> _Written | None:
    """Write the chart's tables and, if complete, its figure into ``out``; ``None``
    (after saying so in one line) if a file could not be written."""
    from gyrocompass.io.stability import write_chart_csv, write_chart_json, write_chart_npz

    checkpoint = out / CHECKPOINT_NAME
    files = {"csv": out / CSV_NAME, "npz": out / NPZ_NAME, "json": out / JSON_NAME}
    prediction = None
    # An interrupted chart is not drawn: the figure takes seconds, and the rerun that
    # completes it draws it.
    try:
        write_chart_csv(chart, files["csv"])
        write_chart_npz(chart, files["npz"])
        write_chart_json(chart, files["json"])
        if not args.no_plots and chart.complete:
            from gyrocompass import plots
            from gyrocompass.analysis.stability.regions import chart_resonance

            prediction = _predicted(scenario, args.axis, freqs, amps)
            files["plot"] = plots.plot_stability_chart(
                chart,
                out / PLOT_NAME,
                title=scenario.name,
                predicted=prediction.curves,
                reference=chart_resonance(freqs, chart.resonances, chart.region_info),
                notes=prediction.notes,
                colour=args.colour,
            )
    except OSError as exc:  # the checkpoint, written last by the chart, keeps the points
        kept = (
            f"the {chart.computed} points computed are in {checkpoint}, from which a rerun "
            "writes the chart"
            if checkpoint.is_file()
            else "the points computed could not be kept"
        )
        _common.note(
            f"gyrocompass stability: error: {exc.filename or out} could not be written "
            f"({exc.strerror}); {kept}"
        )
        return None
    return _Written(files, prediction)


def _print_chart(name: str, axis: str, chart: Any, summary: dict[str, Any], n: int, m: int) -> None:
    """Print the chart's summary (cells, regions, boundaries, files) for a reader."""
    counts = summary["cells"]
    print(
        f"{name}: {axis} chart {n}x{m}: {counts['stable']} stable, "
        f"{counts['unstable']} unstable, {counts['undecided']} undecided, "
        f"{counts['no periodic motion']} without periodic "
        f"motion, {counts['not computed']} not computed ({chart.wall_time:.3g} s wall, "
        f"{chart.resumed} resumed)"
    )
    for r in summary["regions"]:
        lam = r["largest_exponent_1_s"]
        print(
            f"  region {r['index']}: {r['cells']} cells, tip at nu = "
            f"{r['tip_frequency_rad_s']:.12g} rad/s, amplitude {r['tip_amplitude']:.6g}; "
            f"resonance {r['resonance']}; largest exponent "
            f"{'n/a' if lam is None or not math.isfinite(lam) else f'{lam:.3e} 1/s'}"
        )
    for b in chart.boundaries:
        print(
            f"  boundary at amplitude {b.amplitude:.6g}: nu = {b.frequency:.12g} rad/s "
            f"(+- {0.5 * abs(b.unstable_frequency - b.stable_frequency):.2g})"
        )
    print("  wrote " + ", ".join(str(v) for v in summary["files"].values()))
