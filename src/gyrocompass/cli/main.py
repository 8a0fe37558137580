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
  without a traceback.  A message about a model key that an option set names the
  option (:func:`gyrocompass.cli._common.options_named`).  Valid input for which the
  computation finds no result (no equilibrium) raises
  :class:`gyrocompass.ComputationError`: ``gyrocompass <command>: failed: <message>``,
  exit 1.  A Ctrl-C (or SIGTERM, SIGHUP) that reaches :func:`main`, or any error
  raised after one, exits with 130 and one line.
* A usage error (an unknown option, a missing value) is one line too, ending with
  ``see gyrocompass <command> --help`` (:class:`Parser`); a value may start with ``-``
  (``--grid -3x3``, ``--schuler-latitude -45deg``).
* stdout carries the results only (with ``--json``, nothing but the JSON document);
  progress, notes and warnings go to stderr.  Warnings are shown as one line each.
  A reader that closes stdout early (``| head``) ends the command quietly with the
  status of a process killed by SIGPIPE (141), as a shell pipeline expects; stdout that
  cannot be written (a full disk, ``> /dev/full``) is one line and exit status 1.
* An :class:`OSError` that reaches :func:`main` (an output file that could not be
  written) is one line naming the file, exit status 1; a command that can keep part
  of its results catches it first and says where they are.
* Commands use the public API (``gyrocompass``, ``gyrocompass.io``, ``gyrocompass.plots``,
  ...) and the helpers of :mod:`gyrocompass.cli._common`; heavy imports belong inside
  ``run`` so that a command's ``--help`` stays fast.
"""

from __future__ import annotations

import argparse
import contextlib
import errno
import importlib
import os
import re
import signal
import sys
import warnings
from collections.abc import Mapping, Sequence
from typing import Any, NoReturn, TextIO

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
    "gyrocompass.cli.seaway": {
        "seaway": "heading error in a seaway: mean, spread, worst 10-min mean over seeds",
    },
    "gyrocompass.cli.stream": {
        "stream": "send the compass's heading as NMEA 0183 (HDT, THS, ROT) as it is simulated",
    },
}

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130

#: The exit status of every command, as ``--help`` states it.
EXIT_STATUS = (
    f"exit status: {EXIT_OK} success; {EXIT_FAILED} a computation failed; {EXIT_USAGE} bad "
    f"input or usage (one line on stderr names the argument); {EXIT_INTERRUPTED} "
    "interrupted (what was computed before the stop is written)"
)


#: A word that is a value, not an option, although it starts with '-': a negative number
#: with or without a unit or a grid ("-45deg", "-3x3", "-.5 m").
_NEGATIVE_VALUE = re.compile(r"-\.?\d")


class Parser(argparse.ArgumentParser):
    """The parser of ``gyrocompass`` and of each command.

    A usage error is one line on stderr that names the argument and ends with where to
    read the usage (``gyrocompass stability: error: argument --grid: ...; see gyrocompass
    stability --help``), and exits with 2.  A word that starts with ``-`` and a digit or
    ``.`` (``--grid -3x3``, ``--schuler-latitude -45deg``) is a value: argparse alone takes
    it for an unknown option unless it is a bare number, and then blames the option for
    missing its value instead of the value for its sign.
    """

    #: The parsers of the commands, by name (on the top-level parser).
    commands: Mapping[str, argparse.ArgumentParser]

    def error(self, message: str) -> NoReturn:
        """Print ``message`` as one line naming the command and exit with 2."""
        line = " ".join(message.split())
        self.exit(EXIT_USAGE, f"{self.prog}: error: {line}; see {self.prog} --help\n")

    def _parse_optional(self, arg_string: str) -> Any:
        if _NEGATIVE_VALUE.match(arg_string):
            return None  # a positional word, or the value of the option before it
        return super()._parse_optional(arg_string)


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


def build_parser(argv: Sequence[str] | None = None) -> Parser:
    """The top-level parser.

    With ``argv`` only the module of the command it names is imported and registered in
    full; the other commands are listed by their summaries.  Without, every module of
    :data:`COMMANDS` is registered.
    """
    parser = Parser(
        prog="gyrocompass",
        description="Dynamics of a pendulous gyrocompass on a moving base.",
        epilog=EXIT_STATUS,
    )
    parser.add_argument(
        "--version", action=_Version, nargs=0, help="show the version number and exit"
    )
    subparsers = parser.add_subparsers(title="commands", dest="command", metavar="COMMAND")
    parser.commands = subparsers.choices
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


#: The exit status of a process killed by SIGPIPE, which a shell reports for a writer
#: whose reader went away.
EXIT_BROKEN_PIPE = 128 + getattr(signal, "SIGPIPE", 13)


class StdoutError(Exception):
    """Writing the results on standard output failed (:attr:`error` says why).  Not an
    :class:`OSError`, so that no command takes it for a failure of its own files."""

    def __init__(self, error: OSError) -> None:
        super().__init__(str(error))
        self.error = error


class _Stdout:
    """``sys.stdout`` while a command runs: a failed write raises :class:`StdoutError`."""

    def __init__(self, stream: TextIO | None) -> None:
        self.stream = stream

    def _open(self) -> TextIO:
        if self.stream is None:  # started with stdout closed (`>&-`)
            raise StdoutError(OSError(errno.EBADF, os.strerror(errno.EBADF)))
        return self.stream

    def write(self, text: str) -> int:
        try:
            return self._open().write(text)
        except OSError as exc:
            raise StdoutError(exc) from exc

    def flush(self) -> None:
        if self.stream is None:
            return
        try:
            self.stream.flush()
        except OSError as exc:
            raise StdoutError(exc) from exc

    def __getattr__(self, name: str) -> Any:
        return getattr(self.stream, name)


def _silence_stdout(stream: TextIO | None) -> None:
    """Point stdout's descriptor at the null device: what is still buffered would fail
    again when the interpreter flushes it at exit and print a traceback-like report."""
    if stream is None:
        return
    with contextlib.suppress(AttributeError, OSError, ValueError):
        fd = stream.fileno()
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, fd)
        os.close(null)


def _stdout_failed(command: str | None, exc: StdoutError, stream: TextIO | None) -> int:
    _silence_stdout(stream)
    if isinstance(exc.error, BrokenPipeError):  # `| head`: the reader has what it wanted
        return EXIT_BROKEN_PIPE
    reason = exc.error.strerror or str(exc.error)
    print(
        f"gyrocompass{f' {command}' if command else ''}: error: the results could not be "
        f"written to standard output ({reason})",
        file=sys.stderr,
    )
    return EXIT_FAILED


def _run_handler(handler: Any, args: argparse.Namespace) -> int:
    """The command's exit status; an output file it could not write is one line."""
    try:
        return int(handler(args))
    except OSError as exc:
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"gyrocompass {args.command}: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return EXIT_FAILED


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
    it returns.  A failure to write stdout is one line (a closed pipe, none).
    """
    stream = sys.stdout
    sys.stdout = _Stdout(stream)
    try:
        with _signals.catching():
            code = _main(argv)
        sys.stdout.flush()  # a failure shows here, not in the interpreter's exit
        return code
    except StdoutError as exc:
        return _stdout_failed(_command(sys.argv[1:] if argv is None else argv), exc, stream)
    finally:
        sys.stdout = stream


def _main(argv: Sequence[str] | None) -> int:
    """:func:`main` with stdout guarded and the stop signals caught."""
    try:
        words = sys.argv[1:] if argv is None else list(argv)
        parser = build_parser(words)
        args, extra = parser.parse_known_args(words)
        if extra:  # blamed on the command they were given to, not on gyrocompass
            where = parser.commands.get(getattr(args, "command", None) or "", parser)
            where.error(f"unrecognized arguments: {' '.join(extra)}")
        handler = getattr(args, "handler", None)
        if handler is None:
            names = ", ".join(name for commands in COMMANDS.values() for name in commands)
            parser.error(f"a command is required, one of {names}")
        # After parsing: --help needs no numerics.
        from gyrocompass.model import ComputationError, InputError
    except SystemExit as exc:  # --help, --version and usage errors: argparse has printed
        return _exit_code(exc)
    except KeyboardInterrupt:  # a stop while the command modules load
        return _interrupted(None)
    except Exception:
        if _signals.STOP.signum is not None:  # as an import failure: C code that imports
            return _interrupted(None)  # turns an interruption into ImportError
        raise

    with warnings.catch_warnings():
        warnings.simplefilter("default", UserWarning)  # physics warnings: show, once each
        warnings.showwarning = _one_line_warning
        try:
            return _run_handler(handler, args)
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
            if isinstance(exc, ComputationError):  # valid input without a result
                print(f"gyrocompass {args.command}: failed: {exc}", file=sys.stderr)
                return EXIT_FAILED
            raise


if __name__ == "__main__":  # python -m gyrocompass.cli.main runs as the installed script
    from gyrocompass.cli import _entry

    _entry.start()
    sys.exit(_entry.run(main))
