"""SIGINT, SIGTERM and SIGHUP in every command, in real processes.

Each test starts a command with ``python -m gyrocompass.cli.main``, waits (bounded) until
it demonstrably works (a checkpoint, a part, a progress bar, a module loaded), sends
the signal and checks the standard: exit status 130, one line on stderr, no traceback,
what was computed kept, no process of the run left, the output directory's lock free.
Waits are generous and bounded; no outcome depends on the machine's speed.
"""

from __future__ import annotations

import fcntl
import os
import pty
import re
import signal
import struct
import subprocess
import sys
import termios
import threading
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from gyrocompass._files import DirectoryLock

ROOT = Path(__file__).resolve().parents[2]
PAPER = str(ROOT / "examples" / "paper.toml")
CERTIFY = str(ROOT / "examples" / "certify.toml")
MAIN = [sys.executable, "-m", "gyrocompass.cli.main"]
# Generous bounds for a loaded two-core machine; a run that needs them has hung.
START, STOP = 120.0, 60.0

pytestmark = pytest.mark.skipif(
    not Path("/proc/self/stat").exists(), reason="POSIX signals, processes read from /proc"
)


def _start(args: list[str], stderr: int = subprocess.PIPE) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [*MAIN, *args],
        stdout=subprocess.PIPE,
        stderr=stderr,
        text=True,
        start_new_session=True,  # its own process group and session, as a terminal's job
    )


def _wait_until(proc: subprocess.Popen[str], ready: Callable[[], bool], what: str) -> None:
    end = time.monotonic() + START
    while not ready():
        if proc.poll() is not None:
            out, err = proc.communicate()
            pytest.fail(f"the command ended before {what}: {proc.returncode}\n{out}\n{err}")
        if time.monotonic() > end:
            os.killpg(proc.pid, signal.SIGKILL)
            pytest.fail(f"no {what} within {START:g} s")
        time.sleep(0.02)


def _stat(pid: int) -> list[str] | None:
    """The fields of /proc/PID/stat after the command name (state first), or None."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None


def _children(pid: int) -> list[int]:
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        fields = _stat(int(stat.parent.name))
        if fields is not None and int(fields[1]) == pid and fields[0] != "Z":
            found.append(int(stat.parent.name))
    return found


def _session(sid: int) -> list[int]:
    """The live processes of session ``sid``."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        fields = _stat(int(stat.parent.name))
        if fields is not None and int(fields[3]) == sid and fields[0] != "Z":
            found.append(int(stat.parent.name))
    return found


def _gone(pids: list[int], timeout: float = 10.0) -> list[int]:
    """Those of ``pids`` still alive after ``timeout`` s (an orphan takes a moment to be
    reaped)."""
    end = time.monotonic() + timeout
    alive = pids
    while alive and time.monotonic() < end:
        time.sleep(0.05)
        alive = [p for p in alive if (f := _stat(p)) is not None and f[0] != "Z"]
    return alive


def _kill(pids: list[int]) -> None:
    """End those of ``pids`` still alive (a failed test leaves no process behind)."""
    for pid in [p for p in pids if (f := _stat(p)) is not None and f[0] != "Z"]:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass


def _open_files(pid: int) -> list[str]:
    names = []
    for fd in Path(f"/proc/{pid}/fd").iterdir():
        try:
            names.append(os.readlink(fd))
        except OSError:
            continue
    return names


def _send(proc: subprocess.Popen[str], signum: int, group: bool) -> float:
    """Send ``signum`` to the command (or, as a terminal's Ctrl-C does, to its whole
    process group); returns the time sent."""
    sent = time.monotonic()
    if group:
        os.killpg(proc.pid, signum)
    else:
        proc.send_signal(signum)
    return sent


def _check_one_line(err: str, pattern: str) -> re.Match[str]:
    assert "Traceback" not in err, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    match = re.fullmatch(pattern, lines[0])
    assert match is not None, err
    return match


# Stop by SIGTERM or SIGHUP sent to the command alone (a scheduler, a closed terminal's
# session leader), or SIGINT to its whole process group (a terminal's Ctrl-C).
WAYS = [(signal.SIGTERM, False), (signal.SIGHUP, False), (signal.SIGINT, True)]
WAY_IDS = ["SIGTERM", "SIGHUP", "SIGINT-to-group"]

# 200 x 200 points on two worker processes: minutes of work on two busy cores.
CHART = [
    "stability", PAPER, "--frequency", "7296.6024..7296.6042 rad/s",
    "--amplitude", "0..10 m/s^2", "--grid", "200x200", "--workers", "2", "--no-plots",
]  # fmt: skip


@pytest.mark.parametrize(("signum", "group"), WAYS, ids=WAY_IDS)
def test_a_stopped_stability_chart_keeps_its_points_and_leaves_no_worker(
    tmp_path: Path, signum: int, group: bool
) -> None:
    out = tmp_path / "chart"
    checkpoint = out / "stability.checkpoint.npz"
    proc = _start([*CHART, "--out", str(out)])
    _wait_until(proc, checkpoint.exists, "checkpoint")  # points computed and saved
    workers = _children(proc.pid)
    try:
        assert len(workers) == 2
        # The lock is the command's alone: no worker has its file open.
        lock = str(out / DirectoryLock.NAME)
        assert lock in _open_files(proc.pid)
        assert all(lock not in _open_files(w) for w in workers)
        sent = _send(proc, signum, group)
        _, err = proc.communicate(timeout=STOP)
    finally:
        _kill([proc.pid, *workers])
    reacted = time.monotonic() - sent
    assert proc.returncode == 130, err
    match = _check_one_line(
        err,
        r"gyrocompass stability: interrupted after (\d+) of 40000 points; they are in "
        + re.escape(str(checkpoint))
        + " and a rerun resumes from them",
    )
    # Seconds at most on a loaded machine (the workers are killed, not waited for),
    # nothing like the minutes the chart had left.
    assert reacted < 20.0
    with np.load(checkpoint) as data:
        computed = int(np.sum(data["verdicts"] != -1))
    assert computed == int(match.group(1)) > 0
    assert _gone(workers) == [], "a worker outlived the command"
    DirectoryLock(out).acquire().release()  # free for the rerun


def test_workers_die_with_a_killed_chart_and_its_directory_can_be_taken(tmp_path: Path) -> None:
    # SIGKILL cannot be handled: the kernel kills the workers with their parent, and the
    # lock, which no worker holds, ends with the parent.  Before, the two workers ran on
    # as orphans holding the lock, and the rerun was refused.
    out = tmp_path / "chart"
    proc = _start([*CHART, "--out", str(out)])
    _wait_until(proc, (out / "stability.checkpoint.npz").exists, "checkpoint")
    workers = _children(proc.pid)
    try:
        assert len(workers) == 2
        proc.kill()
        proc.communicate(timeout=STOP)  # the workers held its pipes open while they lived
        assert _gone(workers) == [], "a worker outlived the killed command"
    finally:
        _kill(workers)
    DirectoryLock(out).acquire().release()


def _sweep_file(tmp_path: Path) -> Path:
    # 400 runs of a minute of the paper's example, one per part: each part takes a
    # fraction of a second, the whole sweep minutes.
    path = tmp_path / "sweep.toml"
    path.write_text(
        f'name = "signals"\nscenario = {PAPER!r}\noutputs = ["simulate"]\nchunk = 1\n'
        '[grid]\n"simulation.duration" = ["60 s"]\n'
        '"base.latitude" = { start = "0 deg", stop = "80 deg", num = 400 }\n',
        encoding="utf-8",
    )
    return path


@pytest.mark.parametrize(
    ("where", "signum"),
    [(["--serial"], signal.SIGTERM), (["--workers", "2"], signal.SIGHUP)],
    ids=["serial-SIGTERM", "local-cluster-SIGHUP"],
)
def test_a_stopped_sweep_keeps_its_parts_and_leaves_no_process(
    tmp_path: Path, where: list[str], signum: int
) -> None:
    from gyrocompass.sweep import read_sweep

    out = tmp_path / "out"

    def parts() -> int:
        return len(list(out.glob("part-*.parquet")))

    proc = _start(["sweep", str(_sweep_file(tmp_path)), *where, "--out", str(out)])
    try:
        _wait_until(proc, lambda: parts() >= 2, "two parts")
        proc.send_signal(signum)
        stdout, err = proc.communicate(timeout=STOP)
    finally:
        _kill(_session(proc.pid))
    assert proc.returncode == 130, err
    # One line, and no Dask or multiprocessing complaint (the cluster's semaphores were
    # leaked when SIGTERM or SIGHUP ended the command by their default action).
    match = _check_one_line(
        err,
        r"gyrocompass sweep: interrupted: (\d+) of 400 scenarios in "
        + re.escape(str(out))
        + "; run the same sweep again to resume",
    )
    assert "interrupted" in stdout
    assert len(read_sweep(out).frame) == int(match.group(1)) == parts() >= 2
    assert _gone(_session(proc.pid)) == [], "a process of the run is left"


def test_a_stopped_certification_keeps_the_clauses_it_finished(tmp_path: Path) -> None:
    # The progress bars need a terminal: stderr is one, so that the rolling clause's bar
    # shows when the four static clauses are done.
    leader, follower = pty.openpty()
    # A terminal of 160 columns (tqdm draws nothing on one of no width).
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 160, 0, 0))
    proc = _start(["certify", CERTIFY, "--report", str(tmp_path / "report")], stderr=follower)
    os.close(follower)
    seen = bytearray()

    def drain() -> None:
        while True:
            try:
                chunk = os.read(leader, 4096)
            except OSError:  # the command closed the terminal
                return
            if not chunk:
                return
            seen.extend(chunk)

    reader = threading.Thread(target=drain, daemon=True)
    reader.start()
    _wait_until(proc, lambda: b"a821 rolling" in seen, "the rolling clause's progress")
    proc.send_signal(signal.SIGTERM)
    stdout, _ = proc.communicate(timeout=STOP)
    reader.join(timeout=STOP)
    os.close(leader)
    err = seen.decode(errors="replace")
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    notes = [line for line in err.replace("\r", "\n").splitlines() if "gyrocompass" in line]
    assert len(notes) == 1, err
    assert notes[0].startswith("gyrocompass certify: ")
    assert notes[0].endswith(
        "clauses completed before it: settling, settle_point, settle_rms, repeatability; "
        f"the report was not written into {tmp_path / 'report'}"
    )
    # The finished clauses are printed with their verdicts (over the envelope the run-ups
    # from 45 deg and more of switch-on azimuth do not settle: FAIL), the rest not.
    assert "tuned-damped: IMO A.821(19), gyrocompasses for high-speed craft: STOPPED" in stdout
    for title in (
        "settling time (static)",
        "settle point error",
        "RMS of the readings about their mean",
        "repeatability of the settle point",
    ):
        assert f"FAIL           {title}: measured" in stdout
    assert "rolling and pitching" not in stdout
    DirectoryLock(tmp_path / "report").acquire().release()


def test_a_stopped_error_table_is_one_line(tmp_path: Path) -> None:
    latitudes = " ".join(str(0.5 * k) for k in range(161))  # 0 to 80 deg: seconds of work
    proc = _start(["errors", CERTIFY, "--latitudes", latitudes])

    def numerics_loaded() -> bool:
        try:
            return "_multiarray_umath" in Path(f"/proc/{proc.pid}/maps").read_text()
        except OSError:
            return False

    _wait_until(proc, numerics_loaded, "NumPy loaded")
    proc.send_signal(signal.SIGTERM)
    stdout, err = proc.communicate(timeout=STOP)
    assert proc.returncode == 130, err
    _check_one_line(err, r"gyrocompass( errors)?: interrupted by SIGTERM")
    assert stdout == ""
