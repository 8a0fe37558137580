"""A full disk for the tests, on any machine: the files that :mod:`gyrocompass._files`
opens take only so many bytes, then every write fails with ENOSPC as on a full file
system.  Writes are buffered as on a real one, so the failure can come at a flush or at
``close``, which is where a full disk is hardest to handle."""

from __future__ import annotations

import contextlib
import errno
import io
import os
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from gyrocompass import _files

NO_SPACE = os.strerror(errno.ENOSPC)


class _Disk(io.RawIOBase):
    """A raw file that takes writes while the disk has ``room`` bytes."""

    def __init__(self, raw: io.FileIO, room: list[int]) -> None:
        self.raw, self.room = raw, room

    def writable(self) -> bool:
        return True

    def write(self, data: Any) -> int:
        n = len(memoryview(data))
        if n > self.room[0]:
            raise OSError(errno.ENOSPC, NO_SPACE)
        self.room[0] -= n
        return self.raw.write(data)

    def fileno(self) -> int:
        return self.raw.fileno()

    def close(self) -> None:
        self.raw.close()
        super().close()


def fill_disk(monkeypatch: pytest.MonkeyPatch, room: int) -> list[int]:
    """From now on the files of :mod:`gyrocompass._files` share ``room`` free bytes;
    returns the counter (set ``counter[0]`` to change the room left)."""
    left = [room]

    def open_on_disk(path: Any, mode: str = "r", **kwargs: Any) -> Any:
        raw = io.FileIO(path, mode.replace("b", "").replace("t", ""))
        buffered = io.BufferedWriter(_Disk(raw, left))
        if "b" in mode:
            return buffered
        return io.TextIOWrapper(
            buffered, encoding=kwargs.get("encoding"), newline=kwargs.get("newline")
        )

    monkeypatch.setattr(_files, "open", open_on_disk, raising=False)
    return left


def temporaries(directory: Path) -> list[str]:
    """The hidden temporary files and staging directories left in ``directory``."""
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


@contextlib.contextmanager
def small_tmpfs(where: Path) -> Iterator[Path]:
    """A real 200 kB tmpfs (the size of the measured case) at ``where``, where the
    machine lets the test mount one (root on Linux); the test is skipped elsewhere."""
    mount, umount = shutil.which("mount"), shutil.which("umount")
    if os.name != "posix" or os.geteuid() != 0 or mount is None or umount is None:
        pytest.skip("mounting a tmpfs needs root on a POSIX system")
    where.mkdir()
    done = subprocess.run(
        [mount, "-t", "tmpfs", "-o", "size=200k", "tmpfs", str(where)],
        capture_output=True,
        check=False,
    )
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({done.stderr.decode(errors='replace').strip()})")
    try:
        yield where
    finally:
        subprocess.run([umount, str(where)], capture_output=True, check=False)
