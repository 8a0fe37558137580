"""Reading the input files (scenarios, sweeps): bounded, regular files only, strict TOML."""

from __future__ import annotations

import os
import stat
import tomllib
from pathlib import Path
from typing import Any

from gyrocompass.io.errors import ScenarioError

#: Largest scenario file read, bytes (a scenario is a few kB; this bounds the memory a
#: wrong file, such as /dev/zero, can take).
MAX_FILE_BYTES = 1_000_000


def _file_type(mode: int) -> str:
    for test, name in (
        (stat.S_ISDIR, "directory"),
        (stat.S_ISFIFO, "FIFO"),
        (stat.S_ISSOCK, "socket"),
        (stat.S_ISCHR, "character device"),
        (stat.S_ISBLK, "block device"),
    ):
        if test(mode):
            return name
    return "special file"


def read_file(path: str | Path, kind: str = "scenario") -> str:
    """The text of a ``kind`` file (a scenario or a sweep, UTF-8), read no further than
    :data:`MAX_FILE_BYTES`; a path that is not a regular file (a FIFO, which would wait
    for a writer for ever, ``/dev/zero``, a directory) is refused before reading.

    Raises
    ------
    ScenarioError
        ``"cannot read the file: ..."``, its source the path.
    """
    try:
        # Opened without blocking and checked before reading: a FIFO or a terminal
        # would wait for a writer for ever, a device may never end.
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            os.close(fd)
            raise ScenarioError(
                f"cannot read the file: not a regular file (a {_file_type(mode)}); "
                f"give the path of a {kind} file",
                source=str(path),
            )
        with os.fdopen(fd, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
        if len(data) > MAX_FILE_BYTES:
            raise ScenarioError(
                f"cannot read the file: larger than the {MAX_FILE_BYTES:,} bytes a {kind} "
                f"file may have (a {kind} is a few kB)",
                source=str(path),
            )
        return data.decode("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        raise ScenarioError(f"cannot read the file: {reason}", source=str(path)) from None


def parse_toml(text: str) -> dict[str, Any]:
    """TOML ``text`` as a table.

    Raises
    ------
    ScenarioError
        Malformed TOML, or arrays or tables nested too deeply for the parser.
    """
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"malformed TOML: {exc}") from None
    except RecursionError:
        raise ScenarioError("malformed TOML: arrays or tables nested too deeply") from None
