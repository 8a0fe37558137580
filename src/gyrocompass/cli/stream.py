"""``gyrocompass stream``: the compass's heading as NMEA 0183 sentences, as the
simulation advances (to an autopilot, ECDIS or a bridge simulator)."""

from __future__ import annotations

import argparse
import math

from gyrocompass.cli import _common, _signals
from gyrocompass.model.scenario import MAX_RUN_TIME

#: Most readings a second that --rate takes (a high-speed craft's compass gives 10).
MAX_RATE = 1000.0


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``stream`` command."""
    parser = subparsers.add_parser(
        "stream",
        help="send the compass's heading as NMEA 0183 (HDT, THS, ROT) as it is simulated",
        description=(
            "Simulate SCENARIO and send, as the simulation advances, the sentences a "
            "gyrocompass puts out: $HEHDT (true heading), $HETHS (true heading and its mode: "
            "A autonomous, E estimated while a turn or a speed change is under way, or S "
            "simulator with --mode simulator) and $HEROT (rate of turn, deg/min).  The "
            "heading sent is the ship's heading as this compass reads it: the true heading "
            "(course plus the deck's yaw) plus the compass error of the simulation "
            "(docs/nmea.md)."
        ),
        epilog=(
            "exit status: 0 the duration was sent; 1 the simulation failed or the target "
            "stopped taking sentences; 2 bad input, or an address that cannot be bound or "
            "reached (nothing is sent); 130 stopped by Ctrl-C, SIGTERM or SIGHUP (a file "
            "target keeps the sentences sent)"
        ),
    )
    parser.add_argument("scenario", metavar="SCENARIO.toml", help="scenario file")
    parser.add_argument(
        "--nmea",
        required=True,
        metavar="ADDRESS",
        help="udp://HOST:PORT (datagrams), tcp://HOST:PORT (a server that clients connect "
        "to) or file:PATH",
    )
    parser.add_argument(
        "--rate",
        type=float,
        default=1.0,
        metavar="HZ",
        help="readings a second of simulated time (default 1; 10 for a high-speed craft)",
    )
    parser.add_argument(
        "--duration",
        metavar="QUANTITY",
        help='simulated time to send, e.g. "2 h" (default: until stopped, at most 24 h)',
    )
    parser.add_argument(
        "--speedup",
        type=float,
        default=1.0,
        metavar="N",
        help="run N times faster than real time (default 1; 0: as fast as it can)",
    )
    parser.add_argument(
        "--mode",
        choices=("compass", "simulator"),
        default="compass",
        help="THS mode indicator: compass (A, or E during a manoeuvre; default) or simulator (S)",
    )
    parser.set_defaults(handler=run)


def _check(args: argparse.Namespace) -> float:
    """The options checked before any work; returns the duration, s."""
    if not (math.isfinite(args.rate) and 0.0 < args.rate <= MAX_RATE):
        raise _common.InputError(
            f"--rate must be a number of readings a second in (0, {MAX_RATE:g}]; got {args.rate:g}"
        )
    if not (math.isfinite(args.speedup) and args.speedup >= 0.0):
        raise _common.InputError(
            f"--speedup must be 0 (as fast as it can) or a positive, finite factor; "
            f"got {args.speedup:g}"
        )
    duration = _common.quantity(args.duration, "time", "--duration")
    if duration is None:
        return MAX_RUN_TIME
    if not (math.isfinite(duration) and 0.0 < duration <= MAX_RUN_TIME):
        raise _common.InputError(
            f"--duration must be a positive duration of at most {_common.MAX_RUN_TIME_TEXT}; "
            f"got {args.duration!r}"
        )
    if duration * args.rate < 1.0:
        raise _common.InputError(
            f"--duration must hold at least one reading at --rate {args.rate:g} Hz; "
            f"got {args.duration!r}"
        )
    return duration


def run(args: argparse.Namespace) -> int:
    """Check, open the target, stream; the exit code of how the stream ended."""
    from gyrocompass.io.nmea import open_target
    from gyrocompass.io.nmea_stream import stream_nmea

    duration = _check(args)
    scenario = _common.load(args.scenario)  # _check has held the run's settings to their rules
    scenario.base.check_track(duration, scenario.earth.radius)  # not past a pole
    target = open_target(args.nmea)
    try:
        end = stream_nmea(
            scenario,
            target,
            rate=args.rate,
            duration=duration,
            speedup=args.speedup,
            mode=args.mode,
            stop=_signals.STOP.event,
        )
    finally:
        with _common.signals_deferred(_common.STOP_SIGNALS, "closing the stream", note=False):
            target.close()
    sent = (
        f"{end.readings:,} readings up to t = {end.t_reached:.9g} s"
        if end.readings
        else "no reading"
    )
    if end.status == "completed":
        _common.note(f"gyrocompass stream: sent {sent} to {args.nmea}")
        return 0
    if end.status == "interrupted":
        by = f" by {_signals.STOP.name}" if _signals.STOP.signum is not None else ""
        _common.note(f"gyrocompass stream: stopped{by}; sent {sent} to {args.nmea}")
        return _signals.EXIT_INTERRUPTED
    _common.note(f"gyrocompass stream: failed: {end.message}; sent {sent} to {args.nmea}")
    return 1
