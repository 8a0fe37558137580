"""Atomic file writes and output-directory locks, shared by every layer that writes files."""

from __future__ import annotations

import contextlib
import errno
import os
import re
import secrets
import shutil
import stat
from pathlib import Path
from types import TracebackType
from typing import IO, Any

try:  # POSIX advisory locks; released by the OS when the process ends, however it ends
    import fcntl
except ImportError:  # pragma: no cover - Windows
    fcntl = None  # type: ignore[assignment]


def _temporary_name(target: Path) -> Path:
    return target.with_name(f".{target.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")


#: The name :func:`_temporary_name` gives, with the writer's process id.
_TEMPORARY = re.compile(r"^\..+\.(\d+)\.[0-9a-f]{8}\.tmp$")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    except (OverflowError, ValueError):  # not a process id at all
        return False
    return True


def remove_dead_temporaries(directory: str | Path) -> list[Path]:
    """Remove the temporary files of :class:`AtomicFile` (and the directories of
    :func:`staging_directory`) in ``directory`` whose writer is no longer running
    (killed with SIGKILL, or the machine went down): nothing else would ever remove
    them, and on a full disk they keep it full.  A writer's files are kept while its
    process id is in use.  Returns the files removed."""
    removed: list[Path] = []
    try:
        entries = list(os.scandir(directory))
    except OSError:
        return removed
    for entry in entries:
        m = _TEMPORARY.match(entry.name)
        if m is None or _alive(int(m.group(1))):
            continue
        with contextlib.suppress(OSError):
            if entry.is_dir(follow_symlinks=False):
                shutil.rmtree(entry.path)
            else:
                os.unlink(entry.path)
            removed.append(Path(entry.path))
    return removed


def staging_directory(target: str | Path) -> Path:
    """A new hidden directory beside ``target`` (``.<name>.<pid>.<hex>.tmp``) where the
    files of a report are written before they are moved into place together; the
    caller removes it, or :func:`remove_dead_temporaries` once its process is gone."""
    path = _temporary_name(Path(target))
    path.mkdir()
    return path


def _name_target(exc: BaseException, path: Path) -> None:
    """An I/O error on the temporary file, named after the file the user asked for."""
    if (
        isinstance(exc, OSError)
        and exc.errno is not None  # an error of the system, with its strerror
        and (exc.filename is None or str(exc.filename).endswith(".tmp"))
    ):
        exc.filename = str(path)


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
        try:
            self.file: IO[Any] = (
                open(self.tmp, "xb")
                if binary
                else open(self.tmp, "x", encoding="utf-8", newline="")
            )
        except OSError as exc:
            _name_target(exc, self.path)
            raise
        self._done = False

    def commit(self) -> Path:
        """Make the file appear at :attr:`path`; returns it."""
        try:
            self.file.flush()
            os.fsync(self.file.fileno())
            self.file.close()
            os.replace(self.tmp, self.path)
        except BaseException as exc:
            self.discard()
            _name_target(exc, self.path)
            raise
        self._done = True
        return self.path

    def discard(self) -> None:
        """Remove the temporary file; :attr:`path` is left as it was."""
        if not self._done:
            self._done = True
            # Removed before it is closed: closing flushes what is buffered, which on a
            # full disk fails again; that error is the one already being reported.
            with contextlib.suppress(OSError):
                self.tmp.unlink(missing_ok=True)
            with contextlib.suppress(OSError):
                self.file.close()

    def __enter__(self) -> AtomicFile:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        if kind is None and not self._done:
            self.commit()
        else:  # also Ctrl-C: never leave the temporary file behind
            self.discard()
            if exc is not None:
                _name_target(exc, self.path)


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


class LockFileError(OSError):
    """The lock file's name is taken by something a lock must not write through (a
    symbolic link, a hard link to another file, a directory, a device or a pipe)."""


#: Descriptors of the locks this process holds (see :func:`_forget_inherited_locks`).
_HELD: set[int] = set()


def _forget_inherited_locks() -> None:
    """In a child made by ``fork``: close the copies of the parent's lock descriptors.
    A ``flock`` belongs to the open file, which a forked worker shares; a worker that
    outlived its parent would otherwise keep the directory locked."""
    for fd in _HELD:
        with contextlib.suppress(OSError):
            os.close(fd)
    _HELD.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_inherited_locks)


class DirectoryLock:
    """An exclusive lock on a directory (the file ``.gyrocompass.lock`` in it), so that
    two runs cannot write into it at once.

    The lock is an advisory ``flock``: the operating system releases it when the holder
    exits, even when killed, so a crashed run never leaves the directory locked; a
    worker process forked by the holder does not keep it.  The lock file holds the
    holder's process id, for the error message.  It is opened without following a
    symbolic link and written only if it is a regular file of its own (one link), so
    that the lock cannot be turned into a write of some other file.  Once the lock is
    held, the temporary files that killed runs left in the directory are removed
    (:func:`remove_dead_temporaries`).  Where ``flock`` is not available, no lock is
    taken.
    """

    NAME = ".gyrocompass.lock"

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory)
        self.path = self.directory / self.NAME
        self._fd: int | None = None

    def _refuse(self, what: str) -> LockFileError:
        return LockFileError(
            errno.EPERM,
            f"its lock file {self.NAME} is {what}, which a lock must not write; remove it",
        )

    def _open(self) -> int:
        # Python opens descriptors non-inheritable: a process the holder starts gets none.
        flags = os.O_RDWR | os.O_CREAT
        flags |= getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0)
        try:
            fd = os.open(self.path, flags, 0o644)
        except OSError as exc:
            if self.path.is_symlink():
                raise self._refuse(f"a symbolic link (to {os.readlink(self.path)!r})") from None
            if exc.errno == errno.EISDIR:
                raise self._refuse("a directory") from None
            raise
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            os.close(fd)
            raise self._refuse("not a regular file")
        if info.st_nlink != 1:
            os.close(fd)
            raise self._refuse("a hard link (another name of another file)")
        return fd

    def acquire(self) -> DirectoryLock:
        """Take the lock or raise :class:`DirectoryBusyError` (naming the holder's pid),
        or :class:`LockFileError`."""
        fd = self._open()
        if fcntl is not None:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                text = os.read(fd, 32).decode("ascii", "replace").strip()
                # Only a process id is printed: the file may hold anything, escape codes too.
                holder = text if text.isdigit() else "unknown"
                os.close(fd)
                raise DirectoryBusyError(f"locked by process {holder}") from None
        try:
            os.ftruncate(fd, 0)
            os.write(fd, f"{os.getpid()}\n".encode("ascii"))
        except OSError:
            os.close(fd)
            raise
        self._fd = fd
        _HELD.add(fd)
        remove_dead_temporaries(self.directory)
        return self

    def release(self) -> None:
        if self._fd is not None:
            if self._fd in _HELD:  # not in a forked child, which closed its copy
                _HELD.discard(self._fd)
                os.close(self._fd)  # closing the descriptor releases the flock
            self._fd = None

    def __enter__(self) -> DirectoryLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()
