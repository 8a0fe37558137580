"""The ``gyrocompass`` command: one sub-command per module listed in :data:`COMMANDS`.

Adding a command is one line in :data:`COMMANDS`.  Each command module provides::

    def register(subparsers: argparse._SubParsersAction) -> None:
        parser = subparsers.add_parser("name", help="...", description="...")
        parser.add_argument(...)
        parser.set_defaults(handler=run)

    def run(args: argparse.Namespace) -> int:
        ...

The handler contract:

* ``run`` returns the exit code: 0 success, 1 a computation that failed, 130 an
  interruption (Ctrl-C) after which the partial results were written.
* Bad input raises :class:`gyrocompass.InputError` (a scenario file's
  :class:`gyrocompass.io.ScenarioError` is one): :func:`main` prints its one-line
  message as ``gyrocompass <command>: error: <message>`` on stderr and exits with 2,
  without a traceback.  A Ctrl-C that reaches :func:`main` exits with 130.
* stdout carries the results only (with ``--json``, nothing but the JSON document);
  progress, notes and warnings go to stderr.  Warnings are shown as one line each.
* Commands use the public API (``gyrocompass``, ``gyrocompass.io``, ``gyrocompass.plots``,
  ...) and the helpers of :mod:`gyrocompass.cli._common`; heavy imports belong inside
  ``run`` so that ``gyrocompass --help`` stays fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import warnings
from collections.abc import Sequence
from importlib.metadata import version
from typing import Any, TextIO

# The command modules, in the order ``--help`` lists them.
COMMANDS: tuple[str, ...] = (
    "gyrocompass.cli.simulate",
    "gyrocompass.cli.steady",
    "gyrocompass.cli.equations_cmd",
    "gyrocompass.cli.approximate",
    "gyrocompass.cli.paper",
    "gyrocompass.cli.certify",
    "gyrocompass.cli.design",
    "gyrocompass.cli.errors",
)

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED = 0, 1, 2, 130


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with every command of :data:`COMMANDS` registered."""
    parser = argparse.ArgumentParser(
        prog="gyrocompass",
        description="Dynamics of a pendulous gyrocompass on a moving base.",
    )
    parser.add_argument(
        "--version", action="version", version=f"gyrocompass {version('gyrocompass')}"
    )
    subparsers = parser.add_subparsers(title="commands", dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(name).register(subparsers)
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


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default ``sys.argv[1:]``); return the exit code."""
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version and usage errors: argparse has printed
        return _exit_code(exc)
    handler = getattr(args, "handler", None)
    if handler is None:
        parser.print_help(sys.stderr)
        return EXIT_USAGE

    from gyrocompass.model import InputError  # after parsing: --help needs no numerics

    with warnings.catch_warnings():
        warnings.simplefilter("default", UserWarning)  # physics warnings: show, once each
        warnings.showwarning = _one_line_warning
        try:
            return int(handler(args))
        except InputError as exc:
            print(f"gyrocompass {args.command}: error: {exc}", file=sys.stderr)
            return EXIT_USAGE
        except KeyboardInterrupt:
            print(f"gyrocompass {args.command}: interrupted", file=sys.stderr)
            return EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
