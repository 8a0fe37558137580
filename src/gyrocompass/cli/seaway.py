"""``gyrocompass seaway``: the heading error of a compass in a seaway (a sea state or a
recorded motion log), over a Monte Carlo of seeds by sea state and course, beside the
sine-wave rolling error of the same variance, and the settling time in the seaway."""

from __future__ import annotations

import argparse
import math
from dataclasses import replace
from typing import Any

from gyrocompass.cli import _common

#: Most runs a command may ask for (sea states x courses x seeds).
MAX_RUNS = 1000


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "seaway",
        help="heading error in a seaway: mean, spread, worst 10-min mean over seeds",
        description=(
            "Run SCENARIO's compass, started at its quiet-sea settle point, in the sea state "
            "of [base.sea] (or the motion log of [base.record]) and read the heading error: "
            "its mean (the rectified, intercardinal error), standard deviation and worst "
            "10-minute mean; with --seeds, --courses and --hs over a Monte Carlo of seeds "
            "by sea state and course, beside the rolling error of a sine-wave roll and "
            "pitch of the same variance; with --settling the settling time from the "
            "scenario's initial state in the seaway and on a quiet sea.  --model auto runs "
            "the nutation-averaged model where its rule holds (docs/seaway.md)."
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument("--duration", help="each run's length (default: simulation.duration)")
    parser.add_argument(
        "--model", default="auto", choices=("auto", "exact", "averaged"), help="default auto"
    )
    parser.add_argument(
        "--run-in",
        default="0 s",
        help="time left out of the statistics at each run's start (default 0 s; the "
        "compass's damping time, see docs/seaway.md)",
    )
    parser.add_argument("--courses", help="ship's courses, deg (default: base.course)")
    parser.add_argument("--hs", help="significant wave heights, m (default: base.sea.hs)")
    parser.add_argument(
        "--seeds", type=int, default=1, help="seeds per cell: base.sea.seed onwards (default 1)"
    )
    parser.add_argument("--settling", action="store_true", help="settling time in the seaway")
    parser.add_argument("--plot", metavar="FILE.png", help="figure of the first run")
    parser.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    parser.set_defaults(handler=run)


def _numbers(text: str, option: str) -> list[float]:
    from gyrocompass.model import InputError

    try:
        values = [float(x) for x in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(f"{option} must be numbers separated by spaces; got {text!r}") from None
    if not values or not all(math.isfinite(v) for v in values):
        raise InputError(f"{option} must be finite numbers separated by spaces; got {text!r}")
    return values


def _scenarios(args: argparse.Namespace, scenario: Any) -> list[Any]:
    """One scenario per sea state, checked before any work."""
    from gyrocompass.model import InputError

    sea = scenario.base.sea
    if args.hs is None:
        return [scenario]
    if sea is None:
        raise InputError("--hs needs a sea state (base.sea) in the scenario; it has none")
    heights = _numbers(args.hs, "--hs")
    out = []
    for hs in heights:
        with _common.options_named({"sea.hs": "--hs"}):
            spectrum = replace(sea.spectrum, hs=hs)
        out.append(
            replace(scenario, base=replace(scenario.base, sea=replace(sea, spectrum=spectrum)))
        )
    return out


def run(args: argparse.Namespace) -> int:
    from gyrocompass.model import InputError

    scenario = _common.load(args.scenario)
    base = scenario.base
    if base.sea is None and base.record is None:
        raise InputError(
            f"{args.scenario}: base.sea: the scenario has neither a sea state ([base.sea]) "
            "nor a motion log ([base.record])"
        )
    duration = _common.quantity(args.duration, "time", "--duration")
    duration = scenario.simulation.duration if duration is None else duration
    run_in = _common.quantity(args.run_in, "time", "--run-in")
    assert run_in is not None
    if not run_in >= 0.0:
        raise InputError(f"--run-in must not be negative; got {args.run_in!r}")
    if not duration >= run_in + 600.0:
        named = "--duration" if args.duration is not None else "simulation.duration"
        raise InputError(
            f"{named} must be at least --run-in plus the 10-min window; got {duration:g} s"
        )
    args.run_in_s = run_in
    if args.seeds < 1:
        raise InputError(f"--seeds must be a positive integer; got {args.seeds}")
    if args.seeds > 1 and base.sea is None:
        raise InputError("--seeds needs a sea state (base.sea); a motion log has no seed")
    courses = (
        [base.course]
        if args.courses is None
        else [math.radians(c) for c in _numbers(args.courses, "--courses")]
    )
    seas = _scenarios(args, scenario)
    runs = len(seas) * len(courses) * args.seeds
    if runs > MAX_RUNS:
        raise InputError(
            f"--hs, --courses, --seeds: {len(seas)} x {len(courses)} x {args.seeds} = {runs} "
            f"runs, more than {MAX_RUNS}; give fewer"
        )
    plot = None if args.plot is None else _common.output_file(args.plot, "--plot")
    out: dict[str, Any] = {"scenario": scenario.name, "duration_s": duration}
    try:
        _compute(args, scenario, seas, courses, duration, plot, out)
    except KeyboardInterrupt:
        # What was computed is kept: the rows printed so far, or the JSON of them.
        if args.json:
            out["interrupted"] = True
            _common.print_json(out)
        raise
    if args.json:
        _common.print_json(out)
    return 0


def _compute(
    args: argparse.Namespace,
    scenario: Any,
    seas: list[Any],
    courses: list[float],
    duration: float,
    plot: Any,
    out: dict[str, Any],
) -> None:
    base = scenario.base
    if base.sea is not None:
        out["cells"] = []
        _monte_carlo(args, seas, courses, duration, out["cells"], text=not args.json)
    if plot is not None or base.sea is None:
        _first_run(args, seas[0], courses[0], duration, plot, out)
    if args.settling:
        from gyrocompass.analysis.marine.seaway import seaway_settling

        st = seaway_settling(scenario, duration=duration, model=args.model)
        out["settling"] = {
            "seaway_s": st.seaway.time,
            "quiet_s": st.quiet.time,
            "seaway_settled": st.seaway.settled,
            "quiet_settled": st.quiet.settled,
            "models": list(st.models),
        }
        if not args.json:

            def shown(s: Any) -> str:
                return f"{s.time / 3600:.2f} h" if s.settled else "not settled"

            print(
                f"settling time (ISO 22090-1, 3.10, from the initial state): in the seaway "
                f"{shown(st.seaway)}, on a quiet sea {shown(st.quiet)}"
            )


def _monte_carlo(
    args: argparse.Namespace,
    seas: list[Any],
    courses: list[float],
    duration: float,
    cells: list[dict[str, Any]],
    text: bool,
) -> None:
    """Append one row per sea state and course to ``cells`` as each is computed."""
    from gyrocompass.analysis.marine.seaway import seaway_errors

    if text:
        print(
            f"heading error in a seaway (deg, + west; {duration / 3600:.3g} h runs from the "
            f"quiet sea's settle point, statistics after {args.run_in_s / 3600:.3g} h, "
            f"{args.seeds} seed(s) each)"
        )
        print(
            f"  {'Hs m':>5} {'course':>6} {'mean':>8} {'±seeds':>7} {'std':>7} "
            f"{'worst10':>8} {'sine eq.':>8}  model"
        )
    for sc in seas:
        sea = sc.base.sea
        seeds = [sea.seed + i for i in range(args.seeds)]
        for course in courses:
            (cell,) = seaway_errors(
                sc, [course], seeds, duration=duration, model=args.model, run_in=args.run_in_s
            )
            row = {"hs_m": sea.spectrum.hs, **cell.to_dict()}
            cells.append(row)
            if text:
                print(
                    f"  {row['hs_m']:5.2f} {row['course_deg']:6.1f} {row['mean_error_deg']:8.4f} "
                    f"{row['mean_error_seed_std_deg']:7.4f} {row['std_error_deg']:7.4f} "
                    f"{row['worst_10min_mean_deg']:8.4f} {row['sine_equivalent_error_deg']:8.4f}"
                    f"  {', '.join(row['models'])}",
                    flush=True,
                )


def _first_run(
    args: argparse.Namespace,
    scenario: Any,
    course: float,
    duration: float,
    plot: Any,
    out: dict[str, Any],
) -> None:
    from gyrocompass.analysis.marine.rolling import rolling_error
    from gyrocompass.analysis.marine.seaway import equivalent_rolling_motion, quiet, seaway_run

    sc = replace(scenario, base=replace(scenario.base, course=course))
    run = seaway_run(sc, duration=duration, model=args.model, run_in=args.run_in_s)
    out["run"] = run.to_dict()
    sine = None
    if sc.base.sea is not None:
        sine = rolling_error(quiet(sc), equivalent_rolling_motion(sc), course).error
    if sc.base.record is not None:
        out["record_variance_kept"] = dict(sc.base.record.kept)
    if not args.json and sc.base.sea is None:
        r = out["run"]
        kept = ", ".join(f"{k} {v:.1%}" for k, v in out["record_variance_kept"].items())
        print(
            f"heading error on the motion log ({kept} of its variance kept): mean "
            f"{r['mean_error_deg']:.4f} deg, std {r['std_error_deg']:.4f} deg, worst 10-min "
            f"mean {r['worst_10min_mean_deg']:.4f} deg ({r['model']})"
        )
    if plot is not None:
        from gyrocompass.plots.seaway import plot_seaway

        sea = sc.base.sea
        what = (
            f"{sea.spectrum.kind} Hs {sea.spectrum.hs:g} m, wave heading "
            f"{math.degrees(sea.heading):g} deg, seed {sea.seed}"
            if sea is not None
            else "motion log"
        )
        title = f"{sc.name}: {what}, course {math.degrees(course):g} deg"
        try:
            plot_seaway(run, plot, title, sine)
        except OSError as exc:
            from gyrocompass.model import ComputationError

            raise ComputationError(f"--plot: cannot write {plot}: {exc.strerror or exc}") from None
        if not args.json:
            _common.note(f"figure: {plot}")
