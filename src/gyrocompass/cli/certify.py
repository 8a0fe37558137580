"""``gyrocompass certify``: the performance clauses of a marine gyrocompass standard run
on a scenario's instrument."""

from __future__ import annotations

import argparse
import math
import os
import shutil
from pathlib import Path
from typing import Any

import gyrocompass
from gyrocompass.cli import _common

STANDARDS = ("a424", "a821", "iso22090")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "certify",
        help="run the performance clauses of IMO A.424/A.821 or ISO 22090-1",
        description=(
            "Run each performance clause of the standard (settling, settle point error, "
            "repeatability, settling while rolling and pitching, speed change, 180 deg "
            "course change, residual error) as simulations with SCENARIO's instrument "
            "(the averaged model where its rule holds, see --model) over the standard's "
            "envelope (latitudes 0 to its top latitude, switch-on azimuths all round, "
            "turns to both sides from four courses, stops and speed-ups), and report "
            "each clause's worst case: its conditions, limit, measured value, margin and "
            "verdict.  --quick runs each clause at one point instead (not a "
            "certification).  Exit 0 when no clause fails, 1 when one fails, 2 on bad input."
        ),
        epilog=(
            "exit status: 0 every clause passes; 1 a clause fails, a computation failed "
            "or the report could not be written (the results are still printed); 2 bad "
            "input or usage (one line on stderr names the argument); 130 interrupted "
            "(the clauses completed before the stop are printed; --report is not written)"
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument(
        "--standard", default="a821", help=f"one of {', '.join(STANDARDS)} (default a821)"
    )
    parser.add_argument("--report", metavar="DIR", help="write report.md, report.html, PNGs")
    parser.add_argument(
        "--run-up-error",
        default="5 deg",
        help="switch-on azimuth of the spin axis (default 5 deg; the heading error read is it "
        "less the correctors): of the run-ups with --quick (the repeatability run starts "
        "from minus it), of the rolling clause's over the envelope",
    )
    parser.add_argument(
        "--latitude",
        help="with --quick: latitude of the manoeuvre clauses (default: the scenario's)",
    )
    parser.add_argument(
        "--compensation",
        default="none",
        help="none (default: the instrument as given at every latitude) or latitude (its "
        "ballistic compensation set for each latitude of the envelope: pendulosity "
        "Schuler-tuned there, the damping torques scaled with it); not with --quick",
    )
    parser.add_argument(
        "--quick",
        action="store_true",
        help="each clause at one point (the run-ups at the top latitude from +-RUN_UP_ERROR, "
        "the manoeuvres at --latitude): a quick check, not a certification",
    )
    parser.add_argument(
        "--model",
        default="auto",
        help="auto (default: the averaged model where its rule holds), exact or averaged",
    )
    parser.add_argument(
        "--corrector",
        default="exact",
        help=(
            "the speed corrector the heading error is read with: exact (default; tan d = "
            "v cos K/(R W cos phi + v sin K) at the true course), manufacturer (sin d = "
            "v cos K/(R W cos phi) at the compass heading, the form of manufacturers' "
            "tables), manufacturer-course (the same sine at the true course) or none"
        ),
    )
    parser.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    parser.set_defaults(handler=run)


def _line(c: object) -> str:
    from gyrocompass.analysis.marine.certification import ClauseResult

    assert isinstance(c, ClauseResult)

    def fmt(x: float) -> str:
        return f"{x:.3g} {c.unit}" if math.isfinite(x) else "-"

    # A run that never settles has no finite value and no margin: it is said so.
    measured = fmt(c.measured) if not math.isinf(c.measured) else "never settled"
    margin = fmt(c.margin) if math.isfinite(c.margin) else "none"
    flag = "" if c.confirmed else " [text not confirmed]"
    return (
        f"  {c.verdict.upper():<14} {c.title}: measured {measured}, limit {fmt(c.limit)}, "
        f"margin {margin} ({c.source}{flag}; {c.model} model)" + (f"; {c.note}" if c.note else "")
    )


def _envelope_line(envelope: object) -> str:
    """What the envelope's cases span, in one line."""
    from gyrocompass.analysis.marine.envelope import Envelope

    assert isinstance(envelope, Envelope)

    def deg(values: tuple[float, ...], signed: bool = False) -> str:
        return ", ".join(f"{math.degrees(x):{'+' if signed else ''}.0f}" for x in values)

    changes = " and ".join("stops" if s else "speed-ups" for s in envelope.stops)
    return (
        f"each clause's worst case over latitudes {deg(envelope.latitudes)} deg, switch-on "
        f"azimuths {deg(envelope.switch_on_azimuths, True)} deg, 180 deg turns to "
        f"{' and '.join(envelope.turn_directions)} from courses {deg(envelope.turn_courses)}, "
        f"{changes} on courses {deg(envelope.speed_courses)}"
    )


def _worst(table: object) -> str:
    """The line naming a clause's worst case over the envelope and how many cases fail."""
    from gyrocompass.analysis.marine.envelope import ClauseEnvelope

    assert isinstance(table, ClauseEnvelope)
    w = table.worst_case
    failed = sum(c.verdict == "fail" for c in table.cases)
    return (
        f"  {'':<14}   worst of {len(table.cases)} cases: latitude "
        f"{math.degrees(w.latitude):g} deg, {w.case}; {failed} of {len(table.cases)} fail"
    )


def run(args: argparse.Namespace) -> int:
    from gyrocompass.analysis.marine.certification import Options, standard

    std = standard(args.standard)  # bad input: one line, before any work
    if args.report is not None:
        _common.named(args.report, "--report", "directory")
    run_up = _common.quantity(args.run_up_error, "angle", "--run-up-error")
    latitude = _common.quantity(args.latitude, "angle", "--latitude")
    assert run_up is not None
    options = Options(run_up, latitude, args.model, args.corrector)  # validated first
    from gyrocompass.analysis.marine.compensation import check_compensation

    check_compensation(args.compensation)
    if args.quick and args.compensation != "none":
        raise gyrocompass.InputError(
            "--compensation applies to the envelope, not to a --quick run; got "
            f"--compensation {args.compensation} with --quick"
        )
    if latitude is not None and not args.quick:
        raise gyrocompass.InputError(
            "--latitude applies to a --quick run only (the envelope runs every latitude from 0 "
            f"to the standard's top latitude); got {args.latitude!r} without --quick"
        )
    scenario = _common.load(args.scenario)
    lock = None
    if args.report:
        # Checked before the minutes of work, not after them.
        lock = _common.prepare_output(Path(args.report), _report_files(), "--report")
    try:
        return _certify(args, scenario, std, options)
    finally:
        if lock is not None:
            lock.release()


def _report_files() -> tuple[str, ...]:
    """Every file a report can hold: the pages and a figure per clause of any standard
    (a report of another standard or instrument, left in the directory, is replaced)."""
    from gyrocompass.analysis.marine.certification import standard

    keys = dict.fromkeys(key for s in STANDARDS for key in standard(s).limits())
    return ("report.md", "report.html", *(f"{key}.png" for key in keys))


def _write_report(cert: Any, directory: Path) -> int:
    """Write the report into a staging directory inside ``directory``, then move its
    files into place together and remove the files of an earlier report that this one
    has not (a figure of a clause it does not draw); ``directory`` keeps the earlier
    report whole if the writing fails or is interrupted.  Returns the exit status (1:
    not written; the results are still printed)."""
    from gyrocompass.plots.certification import write_report

    staging = None
    try:
        staging = _common.staging_directory(directory / "report")
        files = write_report(cert, staging)
        written = []
        # Moving is quick: a signal now waits until every file is in place.
        with _common.signals_deferred(_common.STOP_SIGNALS, "moving the report into place") as seen:
            for path in (*files.figures, files.markdown, files.html):
                os.replace(path, directory / path.name)
                written.append(path.name)
            removed = _common.remove_stale(directory, _report_files(), written)
    except OSError as exc:  # the results are still printed below
        _common.note(
            f"gyrocompass certify: the report could not be written into {directory} "
            f"({exc.strerror}); the results follow on stdout"
        )
        return 1
    finally:
        if staging is not None:
            shutil.rmtree(staging, ignore_errors=True)
    _common.note(f"wrote {directory / 'report.md'} and {directory / 'report.html'}")
    if removed:
        _common.note(f"gyrocompass certify: removed {', '.join(removed)} of an earlier report")
    if seen.signum is not None:  # the report is whole; the command stops as interrupted
        raise KeyboardInterrupt
    return 0


def _commit() -> str:
    """The git commit of the source the package runs from, "" if it is not a checkout
    (an installed wheel) or git is missing; "+modified" when its files differ."""
    import subprocess

    import gyrocompass

    where = Path(gyrocompass.__file__).resolve().parent
    try:
        head = subprocess.run(
            ["git", "-C", str(where), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(where), "status", "--porcelain", "--untracked-files=no", "."],
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""
    return head + ("+modified" if dirty else "")


def _with_provenance(cert: Any, scenario_file: Path) -> Any:
    """``cert`` with the tool's version, the commit and the scenario file's SHA-256 in
    its provenance."""
    import hashlib
    from dataclasses import replace

    import gyrocompass

    if getattr(cert, "provenance", None) is None:
        return cert
    try:
        digest = hashlib.sha256(scenario_file.read_bytes()).hexdigest()
    except OSError:  # read minutes ago; gone now: the report says so
        digest = ""
    prov = replace(
        cert.provenance,
        version=gyrocompass.__version__,
        commit=_commit(),
        scenario_file=str(scenario_file),
        scenario_sha256=digest,
    )
    return replace(cert, provenance=prov)


def _certify(args: argparse.Namespace, scenario: Any, std: Any, options: Any) -> int:
    from gyrocompass.analysis.marine.certification import certify
    from gyrocompass.analysis.marine.envelope import certify_envelope

    bars: list[_common.ProgressBar] = []

    def progress(key: str) -> _common.ProgressBar:
        for bar in bars:
            bar.close()
        # Over the envelope the bars count each clause's cases, in a quick run the
        # simulated seconds.
        counting = "" if args.quick else "cases"
        bars.append(_common.ProgressBar(f"{std.key} {key}", counting=counting))
        return bars[-1]

    if args.quick:
        cert = certify(scenario, std.key, options=options, progress=progress)
    else:
        cert = certify_envelope(
            scenario,
            std.key,
            options=options,
            progress=progress,
            compensation=args.compensation,
        )
    cert = _with_provenance(cert, Path(args.scenario))
    for bar in bars:
        bar.close()
    interrupted = bool(cert.stopped) and "interrupted" in cert.stopped
    # A stop does not wait seconds for the figures: no report then.
    code = _write_report(cert, Path(args.report)) if args.report and not interrupted else 0
    if args.json:
        _common.print_json(cert.to_dict())
    else:
        verdict = "STOPPED" if cert.stopped else ("PASS" if cert.passed else "FAIL")
        print(f"{scenario.name}: {std.title}: {verdict} ({cert.wall_time:.0f} s)")
        if cert.quick:
            print(
                f"  {'QUICK RUN':<14} NOT A CERTIFICATION: each clause at one point of its envelope"
            )
        else:
            print(f"  {'ENVELOPE':<14} {_envelope_line(cert.envelope_conditions)}")
            if cert.compensation == "latitude":
                print(
                    f"  {'COMPENSATION':<14} ballistic compensation set for each latitude: "
                    "pendulosity Schuler-tuned there, damping torques scaled with it"
                )
        for check in cert.stability:
            print(f"  {'STABILITY':<14} {check.line()}")
        tables = {t.key: t for t in cert.envelope}
        for c in cert.clauses:
            print(_line(c))
            if c.key in tables:
                print(_worst(tables[c.key]))
    if cert.stopped:
        report = (
            f"; the report was not written into {args.report}"
            if interrupted and args.report
            else ""
        )
        _common.note(f"gyrocompass certify: {cert.stopped}{report}")
        return 130 if interrupted else 1
    return code or (0 if cert.passed else 1)
