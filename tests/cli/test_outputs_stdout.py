"""Standard output that goes away (``| head``) or cannot be written (``> /dev/full``): a
quiet end with the status of a pipeline's writer, or one line and exit status 1."""

from __future__ import annotations

import errno
import json
import os
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

from gyrocompass.cli.main import EXIT_BROKEN_PIPE, main

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "examples" / "paper.toml"
SMALL = ROOT / "examples" / "certify-small.toml"


class _Unwritable:
    """A stdout whose writes fail with ``error`` (ENOSPC: /dev/full; EPIPE: a reader
    that went away)."""

    def __init__(self, error: int) -> None:
        self.error = error

    def write(self, text: str) -> int:
        raise (BrokenPipeError if self.error == errno.EPIPE else OSError)(
            self.error, os.strerror(self.error)
        )

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return False


def _certified(monkeypatch: pytest.MonkeyPatch) -> None:
    import gyrocompass.analysis.marine.certification as certification

    done = SimpleNamespace(
        stopped=None, passed=True, wall_time=1.0, stability=(), clauses=(),
        to_dict=lambda: {"passed": True},
    )  # fmt: skip
    monkeypatch.setattr(certification, "certify", lambda *a, **k: done)


@pytest.mark.parametrize(
    "argv",
    [
        ["equilibrium", str(PAPER), "--json"],
        ["modes", str(PAPER)],
        ["simulate", str(PAPER), "--duration", "1 ms", "--no-plots", "--json"],
        ["certify", str(SMALL), "--json"],
    ],
    ids=["equilibrium", "modes", "simulate", "certify"],
)
def test_stdout_on_a_full_disk_is_one_line_and_status_1(
    argv: list[str],
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    if argv[0] == "simulate":
        argv = [*argv, "--out", str(tmp_path)]
    if argv[0] == "certify":
        _certified(monkeypatch)
    monkeypatch.setattr(sys, "stdout", _Unwritable(errno.ENOSPC))
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 1
    assert err.splitlines() == [
        f"gyrocompass {argv[0]}: error: the results could not be written to standard output "
        "(No space left on device)"
    ]
    if argv[0] == "simulate":  # the files were written before the summary was printed
        assert json.loads((tmp_path / "summary.json").read_text())["status"] == "completed"


def test_a_closed_stdout_ends_quietly(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(sys, "stdout", _Unwritable(errno.EPIPE))
    assert main(["modes", str(PAPER)]) == EXIT_BROKEN_PIPE == 141
    assert capsys.readouterr().err == ""


def _command(*argv: str, stdout: Any) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "gyrocompass.cli.main", *argv],
        stdout=stdout,
        stderr=subprocess.PIPE,
        text=True,
        timeout=300,
        env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)},
        check=False,
    )


def test_a_pipe_closed_by_its_reader_ends_the_command_quietly() -> None:
    # `modes | head -c5`, made certain: the reader has gone before the first write.
    read, write = os.pipe()
    os.close(read)
    try:
        done = _command("modes", str(PAPER), stdout=write)
    finally:
        os.close(write)
    assert done.returncode == 141  # as a writer killed by SIGPIPE: 128 + 13
    assert done.stderr == ""  # no traceback, nor "Exception ignored" at exit


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="/dev/full is Linux's")
def test_json_to_dev_full_is_one_line() -> None:
    with open("/dev/full", "w") as full:
        done = _command("equilibrium", str(PAPER), "--json", stdout=full)
    assert done.returncode == 1
    assert done.stderr.splitlines() == [
        "gyrocompass equilibrium: error: the results could not be written to standard output "
        "(No space left on device)"
    ]


@pytest.mark.parametrize(
    ("argv", "prefix"),
    [
        (["--version"], "gyrocompass"),
        (["--help"], "gyrocompass"),
        (["modes", "--help"], "gyrocompass modes"),
    ],
)
def test_help_and_version_on_a_full_disk_are_one_line(
    argv: list[str],
    prefix: str,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # --version was a 25-line traceback; --help ended with status 0, its text lost.
    monkeypatch.setattr(sys, "stdout", _Unwritable(errno.ENOSPC))
    assert main(argv) == 1
    assert capsys.readouterr().err.splitlines() == [
        f"{prefix}: error: the results could not be written to standard output "
        "(No space left on device)"
    ]


def test_a_closed_stdout_descriptor_is_one_line(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # `gyrocompass equilibrium P >&-`: Python starts with sys.stdout None.
    monkeypatch.setattr(sys, "stdout", None)
    assert main(["equilibrium", str(PAPER)]) == 1
    assert capsys.readouterr().err.splitlines() == [
        "gyrocompass equilibrium: error: the results could not be written to standard output "
        "(Bad file descriptor)"
    ]
