"""Atomic file writes and output-directory locks, shared by every layer that writes files."""

from __future__ import annotations

import os
import secrets
from pathlib import Path
from types import TracebackType
from typing import IO, Any

try:  # POSIX advisory locks; released by the OS when the process ends, however it ends
    import fcntl
except ImportError:  # pragma: no cover - Windows
    fcntl = None  # type: ignore[assignment]


def _temporary_name(target: Path) -> Path:
    return target.with_name(f".{target.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")


class AtomicFile:
    """A file written in pieces that appears at ``path`` only when :meth:`commit` is called.

    The pieces go to a temporary file in the same directory; :meth:`commit` flushes it to
    disk and moves it over ``path`` with :func:`os.replace` (a reader never sees half a
    file, and an interrupted write leaves the previous file intact); :meth:`discard`
    (or leaving the ``with`` block by an exception) removes it.  The parent directory
    must exist.
    """

    def __init__(self, path: str | Path, mode: str = "w") -> None:
        self.path = Path(path)
        self.tmp = _temporary_name(self.path)
        # Exclusive create (not mkstemp) so the file gets the usual umask permissions.
        binary = "b" in mode
        self.file: IO[Any] = (
            open(self.tmp, "xb") if binary else open(self.tmp, "x", encoding="utf-8", newline="")
        )
        self._done = False

    def commit(self) -> Path:
        """Make the file appear at :attr:`path`; returns it."""
        try:
            self.file.flush()
            os.fsync(self.file.fileno())
            self.file.close()
            os.replace(self.tmp, self.path)
        except BaseException:
            self.discard()
            raise
        self._done = True
        return self.path

    def discard(self) -> None:
        """Remove the temporary file; :attr:`path` is left as it was."""
        if not self._done:
            self._done = True
            self.file.close()
            self.tmp.unlink(missing_ok=True)

    def __enter__(self) -> AtomicFile:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        if kind is None and not self._done:
            self.commit()
        else:  # also Ctrl-C: never leave the temporary file behind
            self.discard()


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file in the same directory, then
    :func:`os.replace`); the parent directory must exist.  Returns the path written."""
    with AtomicFile(path, "wb") as f:
        f.file.write(data)
    return Path(path)


def atomic_write_text(path: str | Path, text: str) -> Path:
    """:func:`atomic_write_bytes` for UTF-8 text."""
    return atomic_write_bytes(path, text.encode("utf-8"))


class DirectoryBusyError(OSError):
    """Another process holds the lock of an output directory."""


class DirectoryLock:
    """An exclusive lock on a directory (the file ``.gyrocompass.lock`` in it), so that
    two runs cannot write into it at once.

    The lock is an advisory ``flock``: the operating system releases it when the holder
    exits, even when killed, so a crashed run never leaves the directory locked (its
    forked worker processes do not hold it: :func:`_leave_locks_to_parent`).  The
    lock file holds the holder's process id, for the error message.  Where ``flock`` is
    not available, no lock is taken.
    """

    NAME = ".gyrocompass.lock"

    def __init__(self, directory: str | Path) -> None:
        self.path = Path(directory) / self.NAME
        self._fd: int | None = None

    def acquire(self) -> DirectoryLock:
        """Take the lock or raise :class:`DirectoryBusyError` (naming the holder's pid)."""
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        if fcntl is not None:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = os.read(fd, 32).decode("ascii", "replace").strip() or "unknown"
                os.close(fd)
                raise DirectoryBusyError(f"locked by process {holder}") from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode("ascii"))
        self._fd = fd
        _HELD.add(self)
        return self

    def release(self) -> None:
        _HELD.discard(self)
        if self._fd is not None:
            os.close(self._fd)  # closing the descriptor releases the flock
            self._fd = None

    def __enter__(self) -> DirectoryLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


#: The locks this process holds.
_HELD: set[DirectoryLock] = set()


def _leave_locks_to_parent() -> None:
    """In a forked child (a worker process), close the copies of the parent's lock
    descriptors: a ``flock`` lasts while any copy is open, so a worker that outlived
    its parent would keep the directory locked.  The parent's locks are not touched."""
    for lock in list(_HELD):
        if lock._fd is not None:
            os.close(lock._fd)
            lock._fd = None
    _HELD.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_leave_locks_to_parent)
