"""``gyrocompass simulate``: integrate a scenario and write CSV, JSON summary and a plot."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

from gyrocompass.cli import _common

CSV_NAME, SUMMARY_NAME, PLOT_NAME = "trajectory.csv", "summary.json", "trajectory.png"
_EXIT = {"completed": 0, "failed": 1, "interrupted": 130}


def register(subparsers: Any) -> None:
    """Add the ``simulate`` command."""
    parser = subparsers.add_parser(
        "simulate",
        help="integrate the full nonlinear equations for a scenario file",
        description=(
            "Integrate the full nonlinear equations of motion for SCENARIO (a TOML file, "
            "see docs/scenario-format.md) and write trajectory.csv, summary.json and "
            "trajectory.png into the output directory."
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


def _human_summary(summary: dict[str, Any], files: dict[str, str]) -> str:
    s = summary
    lines = [
        f"{s['name']}: {s['status']}, t = {s['t_reached_s']:.6g} s of {s['t_end_s']:g} s "
        f"({s['solver']}, tolerance {s['tolerance']:g}, {s['steps']} steps, "
        f"{s['wall_time_s']:.3g} s wall, {s['n_samples']} samples, {s['model']} model)",
        f"  {s['model_reason']}",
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


def _check_overrides(settings: Any, overrides: dict[str, Any]) -> None:
    """Validate the command-line overrides (exit 2) before any directory is created; an
    error names the option when it comes from one."""
    import gyrocompass

    merged = {k: getattr(settings, k) if v is None else v for k, v in overrides.items()}
    try:
        gyrocompass.SimulationSettings(**merged)
    except gyrocompass.InputError as exc:
        message = str(exc)
        for key, value in overrides.items():
            name = f"simulation.{key}"
            if value is not None and message.startswith(name + " "):
                option = "--" + key.replace("_", "-")
                raise gyrocompass.InputError(f"{option}: {message[len(name) + 1 :]}") from None
        raise


def run(args: argparse.Namespace) -> int:
    """Load, integrate, write the files, report; the exit code follows the run's status."""
    import gyrocompass
    from gyrocompass import io, plots

    scenario = _common.load(args.scenario)
    overrides = {
        "duration": _common.quantity(args.duration, "time", "--duration"),
        "output_step": _common.quantity(args.output_step, "time", "--output-step"),
        "solver": args.solver,
        "tolerance": args.tolerance,
    }
    _check_overrides(scenario.simulation, overrides)
    if args.model not in gyrocompass.solvers.MODELS:
        raise gyrocompass.InputError(
            f"--model must be one of {', '.join(gyrocompass.solvers.MODELS)}; got {args.model!r}"
        )
    out = Path(args.out) if args.out else _common.output_dir(scenario.name)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise gyrocompass.InputError(
            f"--out must be a directory that can be created; got {str(out)!r} ({exc.strerror})"
        ) from None

    with _common.ProgressBar(f"simulate {scenario.name}") as progress:
        trajectory = gyrocompass.simulate(
            scenario, progress=progress, model=args.model, **overrides
        )

    summary = io.trajectory_summary(trajectory)
    files = {"csv": str(out / CSV_NAME), "summary": str(out / SUMMARY_NAME)}
    io.write_csv(trajectory, files["csv"])
    if not args.no_plots:
        if len(trajectory.t):
            files["plot"] = str(plots.plot_trajectory(trajectory, out / PLOT_NAME))
        else:
            _common.note("gyrocompass simulate: no samples were computed; no plot drawn")
    summary["files"] = files
    io.atomic_write_text(files["summary"], io.to_json(summary))

    if args.json:
        _common.print_json(summary)
    else:
        print(_human_summary(summary, files))
    if not trajectory.completed:
        _common.note(
            f"gyrocompass simulate: {trajectory.status} at t = {trajectory.t_reached:.9g} s "
            f"of {trajectory.scenario.simulation.duration:g} s; "
            f"the samples computed so far are in {out}"
        )
    return _EXIT[trajectory.status]
