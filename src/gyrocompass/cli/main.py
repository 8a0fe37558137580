"""The ``gyrocompass`` command: one sub-command per module listed in :data:`COMMANDS`.

Adding a command is one entry in :data:`COMMANDS` (its module, and each command's name
and one-line summary).  Each command module provides::

    def register(subparsers: argparse._SubParsersAction) -> None:
        parser = subparsers.add_parser("name", help="...", description="...")
        parser.add_argument(...)
        parser.set_defaults(handler=run)

    def run(args: argparse.Namespace) -> int:
        ...

Only the module of the command being run is imported: the others appear in
``gyrocompass --help`` by the summaries of :data:`COMMANDS` (a test checks that they are
the modules' own), so that ``--help`` and a usage error need no numerics.

The handler contract:

* ``run`` returns the exit code (:data:`EXIT_STATUS`): 0 success, 1 a computation that
  failed, 130 an interruption (Ctrl-C) after which the partial results were written.
* Bad input raises :class:`gyrocompass.InputError` (a scenario file's
  :class:`gyrocompass.io.ScenarioError` is one): :func:`main` prints its one-line
  message as ``gyrocompass <command>: error: <message>`` on stderr and exits with 2,
  without a traceback.  A Ctrl-C (or SIGTERM, SIGHUP) that reaches :func:`main`, or
  any error raised after one, exits with 130 and one line.
* stdout carries the results only (with ``--json``, nothing but the JSON document);
  progress, notes and warnings go to stderr.  Warnings are shown as one line each.
* Commands use the public API (``gyrocompass``, ``gyrocompass.io``, ``gyrocompass.plots``,
  ...) and the helpers of :mod:`gyrocompass.cli._common`; heavy imports belong inside
  ``run`` so that a command's ``--help`` stays fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import warnings
from collections.abc import Sequence
from typing import Any, TextIO

from gyrocompass.cli import _signals

#: The command modules, in the order ``--help`` lists them, with the commands each one
#: registers and their one-line summaries.
COMMANDS: dict[str, dict[str, str]] = {
    "gyrocompass.cli.simulate": {
        "simulate": "integrate the full nonlinear equations for a scenario file",
    },
    "gyrocompass.cli.steady": {
        "equilibrium": "steady position of the spin axis (speed error and tilt)",
        "modes": "nutation and north-seeking frequencies about the steady position",
    },
    "gyrocompass.cli.equations_cmd": {
        "equations": "print the derived equations M(q) q'' = F, or compare them with the paper's",
    },
    "gyrocompass.cli.approximate": {
        "approximate": "first and second approximations, characteristic roots, averaged drift",
    },
    "gyrocompass.cli.paper": {
        "paper": "reproduce the paper's numerical example row by row",
    },
    "gyrocompass.cli.stability": {
        "stability": "Floquet stability chart of a scenario on a vibrating base",
    },
    "gyrocompass.cli.sweep": {
        "sweep": "compute outputs over a grid or a random sample of scenarios (Parquet)",
    },
    "gyrocompass.cli.certify": {
        "certify": "run the performance clauses of IMO A.424/A.821 or ISO 22090-1",
    },
    "gyrocompass.cli.design": {
        "design": "propose the spin or pendulosity that Schuler-tune an instrument",
    },
    "gyrocompass.cli.errors": {
        "errors": "speed error table (exact vs classical) and manoeuvre deflections",
    },
}

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130

#: The exit status of every command, as ``--help`` states it.
EXIT_STATUS = (
    f"exit status: {EXIT_OK} success; {EXIT_FAILED} a computation failed; {EXIT_USAGE} bad "
    f"input or usage (one line on stderr names the argument); {EXIT_INTERRUPTED} "
    "interrupted (what was computed before the stop is written)"
)


class _Version(argparse.Action):
    """``--version``: the installed version, looked up only when asked for."""

    def __call__(self, parser: argparse.ArgumentParser, *args: Any, **kwargs: Any) -> None:
        from importlib.metadata import version

        print(f"gyrocompass {version('gyrocompass')}")
        parser.exit()


def _command(argv: Sequence[str]) -> str | None:
    """The command named in ``argv``: the first word that is not an option (the
    top-level options ``--help`` and ``--version`` take no value)."""
    return next((word for word in argv if not word.startswith("-")), None)


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The top-level parser.

    With ``argv`` only the module of the command it names is imported and registered in
    full; the other commands are listed by their summaries.  Without, every module of
    :data:`COMMANDS` is registered.
    """
    parser = argparse.ArgumentParser(
        prog="gyrocompass",
        description="Dynamics of a pendulous gyrocompass on a moving base.",
        epilog=EXIT_STATUS,
    )
    parser.add_argument(
        "--version", action=_Version, nargs=0, help="show the version number and exit"
    )
    subparsers = parser.add_subparsers(title="commands", dest="command", metavar="COMMAND")
    chosen = None if argv is None else _command(argv)
    for module, commands in COMMANDS.items():
        if argv is None or chosen in commands:
            importlib.import_module(module).register(subparsers)
            for name in commands:
                if subparsers.choices[name].epilog is None:
                    subparsers.choices[name].epilog = EXIT_STATUS
        else:
            for name, summary in commands.items():
                subparsers.add_parser(name, help=summary, add_help=False)
    return parser


def _one_line_warning(
    message: Warning | str,
    category: type[Warning],
    filename: str,
    lineno: int,
    file: TextIO | None = None,
    line: str | None = None,
) -> None:
    print(f"gyrocompass: warning: {message}", file=sys.stderr)


def _exit_code(exc: SystemExit) -> int:
    code: Any = exc.code
    if code is None:
        return EXIT_OK
    return code if isinstance(code, int) else EXIT_USAGE


def _interrupted(command: str | None) -> int:
    """The one line of a command stopped by a signal (or Ctrl-C) that it did not report
    itself, and its exit status."""
    by = f" by {_signals.STOP.name}" if _signals.STOP.signum is not None else ""
    try:
        print(f"gyrocompass{f' {command}' if command else ''}: interrupted{by}", file=sys.stderr)
    except OSError:  # SIGHUP from a terminal that is gone: nowhere to say it
        pass
    return EXIT_INTERRUPTED


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default ``sys.argv[1:]``); return the exit code.

    SIGINT, SIGTERM and SIGHUP interrupt every command alike while it runs
    (:func:`gyrocompass.cli._signals.catching`); the previous handlers are put back when
    it returns.
    """
    with _signals.catching():
        return _main(argv)


def _main(argv: Sequence[str] | None) -> int:
    try:
        words = sys.argv[1:] if argv is None else list(argv)
        parser = build_parser(words)
        args = parser.parse_args(words)
        handler = getattr(args, "handler", None)
        if handler is not None:
            from gyrocompass.model import InputError  # after parsing: --help needs no numerics
    except SystemExit as exc:  # --help, --version and usage errors: argparse has printed
        return _exit_code(exc)
    except KeyboardInterrupt:  # a stop while the command modules load
        return _interrupted(None)
    except Exception:
        if _signals.STOP.signum is not None:  # as an import failure: C code that imports
            return _interrupted(None)  # turns an interruption into ImportError
        raise
    if handler is None:
        parser.print_help(sys.stderr)
        return EXIT_USAGE

    with warnings.catch_warnings():
        warnings.simplefilter("default", UserWarning)  # physics warnings: show, once each
        warnings.showwarning = _one_line_warning
        try:
            return int(handler(args))
        except KeyboardInterrupt:
            return _interrupted(args.command)
        except Exception as exc:
            # After a stop signal, whatever the command raises (a library that turned
            # the interruption into a stopped run and then an error) is that stop.
            if _signals.STOP.signum is not None:
                return _interrupted(args.command)
            if isinstance(exc, InputError):
                print(f"gyrocompass {args.command}: error: {exc}", file=sys.stderr)
                return EXIT_USAGE
            raise


if __name__ == "__main__":  # python -m gyrocompass.cli.main runs as the installed script
    from gyrocompass.cli import console

    sys.exit(console.main())
