"""Atomic files and directory locks on a hostile file system: a full disk, temporary
files left by killed runs, lock files replaced by links, workers forked by the holder."""

from __future__ import annotations

import errno
import multiprocessing
import os
import subprocess
import sys
import time
import warnings
from pathlib import Path
from typing import Any

import pytest

from full_disk import NO_SPACE, fill_disk, temporaries
from gyrocompass._files import (
    AtomicFile,
    DirectoryBusyError,
    DirectoryLock,
    LockFileError,
    atomic_write_bytes,
    remove_dead_temporaries,
    staging_directory,
)


def test_a_file_that_fills_the_disk_is_discarded_without_a_second_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    fill_disk(monkeypatch, 10)
    f = AtomicFile(tmp_path / "t.csv")
    f.file.write("x" * 100)  # buffered: the disk is not touched yet
    # Closing flushes the buffer onto the full disk; the discard must not raise that
    # again (it did, over the error being reported) and must remove the file.
    f.discard()
    assert temporaries(tmp_path) == []
    assert not (tmp_path / "t.csv").exists()


def test_a_write_that_fills_the_disk_names_the_file_and_leaves_nothing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "t.bin").write_bytes(b"earlier")
    fill_disk(monkeypatch, 1000)
    with pytest.raises(OSError) as caught:
        atomic_write_bytes(tmp_path / "t.bin", b"x" * 100_000)
    assert caught.value.errno == errno.ENOSPC and caught.value.strerror == NO_SPACE
    # The error names the file asked for, not the hidden temporary one.
    assert caught.value.filename == str(tmp_path / "t.bin")
    assert temporaries(tmp_path) == []
    assert (tmp_path / "t.bin").read_bytes() == b"earlier"  # the previous file intact


def _dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_the_temporaries_of_killed_runs_are_removed_when_the_directory_is_locked(
    tmp_path: Path,
) -> None:
    # What a SIGKILL during a write leaves: nothing else would ever remove it.
    dead = _dead_pid()
    (tmp_path / f".trajectory.csv.{dead}.0123abcd.tmp").write_bytes(b"x" * 1000)
    (tmp_path / f".report.{dead}.89abcdef.tmp").mkdir()
    (tmp_path / f".report.{dead}.89abcdef.tmp" / "report.md").write_text("partial")
    # A run still alive (this one) keeps its files, and other hidden files are left.
    alive = tmp_path / f".summary.json.{os.getpid()}.00000000.tmp"
    alive.write_text("{")
    (tmp_path / ".keep.tmp").write_text("not ours")
    with DirectoryLock(tmp_path):
        assert temporaries(tmp_path) == sorted([alive.name, ".keep.tmp"])
    assert remove_dead_temporaries(tmp_path) == []


def test_a_staging_directory_is_hidden_and_named_for_its_process(tmp_path: Path) -> None:
    staging = staging_directory(tmp_path / "report")
    assert staging.is_dir() and staging.parent == tmp_path
    assert staging.name.startswith(f".report.{os.getpid()}.") and staging.name.endswith(".tmp")
    assert remove_dead_temporaries(tmp_path) == []  # its process is alive


def test_the_lock_does_not_follow_a_symbolic_link(tmp_path: Path) -> None:
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me\n")
    out = tmp_path / "out"
    out.mkdir()
    (out / DirectoryLock.NAME).symlink_to(victim)
    with pytest.raises(LockFileError, match="is a symbolic link"):
        DirectoryLock(out).acquire()
    assert victim.read_text() == "keep me\n"  # it was overwritten with the pid
    (out / DirectoryLock.NAME).unlink()
    (out / DirectoryLock.NAME).symlink_to(tmp_path / "missing")  # dangling: not created
    with pytest.raises(LockFileError, match="is a symbolic link"):
        DirectoryLock(out).acquire()
    assert not (tmp_path / "missing").exists()


def test_the_lock_does_not_write_through_a_hard_link(tmp_path: Path) -> None:
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me\n")
    out = tmp_path / "out"
    out.mkdir()
    os.link(victim, out / DirectoryLock.NAME)
    with pytest.raises(LockFileError, match="a hard link"):
        DirectoryLock(out).acquire()
    assert victim.read_text() == "keep me\n"


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes are POSIX")
def test_a_pipe_in_place_of_the_lock_file_is_refused_without_blocking(tmp_path: Path) -> None:
    os.mkfifo(tmp_path / DirectoryLock.NAME)
    with pytest.raises(LockFileError, match="not a regular file"):
        DirectoryLock(tmp_path).acquire()


def test_the_lock_still_excludes_a_second_holder(tmp_path: Path) -> None:
    with DirectoryLock(tmp_path), pytest.raises(DirectoryBusyError, match=str(os.getpid())):
        DirectoryLock(tmp_path).acquire()
    DirectoryLock(tmp_path).acquire().release()


def _work(started: Any) -> None:
    started.set()
    time.sleep(60)


@pytest.mark.skipif("fork" not in multiprocessing.get_all_start_methods(), reason="fork is POSIX")
def test_a_forked_worker_does_not_keep_the_lock(tmp_path: Path) -> None:
    lock = DirectoryLock(tmp_path).acquire()
    context = multiprocessing.get_context("fork")
    started = context.Event()
    with warnings.catch_warnings():  # fork in a process with threads: not an issue here
        warnings.simplefilter("ignore", DeprecationWarning)
        worker = context.Process(target=_work, args=(started,))
        worker.start()
    try:
        assert started.wait(60)  # the worker runs (a generous bound: a busy machine)
        # The holder goes (as when it is killed); its worker lives on.  The directory
        # must be free: the worker's copy of the descriptor held the flock before.
        lock.release()
        DirectoryLock(tmp_path).acquire().release()
    finally:
        worker.kill()
        worker.join()


def test_a_busy_lock_names_only_a_process_id(tmp_path: Path) -> None:
    # The holder writes its pid; whatever else the file holds is not printed raw.
    with DirectoryLock(tmp_path):
        # Another descriptor of the file: closing it leaves the flock held.
        (tmp_path / DirectoryLock.NAME).write_bytes(b"\x1b[2J\x1b]0;owned\x07")
        with pytest.raises(DirectoryBusyError, match=r"^locked by process unknown$"):
            DirectoryLock(tmp_path).acquire()
