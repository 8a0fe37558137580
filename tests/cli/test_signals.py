"""Real processes stopped by SIGINT and SIGTERM mid-run: what they computed is kept.

Each test starts ``gyrocompass simulate`` on a run of minutes, waits until the first
chunk of samples is on disk, sends the signal, and checks the CSV against an
uninterrupted run of the same scenario up to the stop.
"""

from __future__ import annotations

import csv
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.io import load_scenario
from gyrocompass.solvers import simulate

ROOT = Path(__file__).resolve().parents[2]
PAPER = str(ROOT / "examples" / "paper.toml")
STEP = 0.01
pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")


def _read_csv(path: Path) -> np.ndarray:
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    return np.array([[float(x) for x in r] for r in rows[1:]])


def _start(out: Path) -> subprocess.Popen[str]:
    # 5e4 s at a 10 ms step: minutes, 5 000 001 samples, 2000 (20 s) to a chunk.
    cmd = [
        sys.executable, "-m", "gyrocompass.cli.main", "simulate", PAPER,
        "--duration", "5e4 s", "--output-step", "10 ms", "--out", str(out), "--json",
        "--no-plots",
    ]  # fmt: skip
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_for_samples(proc: subprocess.Popen[str], out: Path, timeout: float = 120.0) -> None:
    """Until the streamed CSV (a temporary file while the run goes on) holds a chunk."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        assert proc.poll() is None, proc.communicate()
        if any(p.stat().st_size > 100_000 for p in out.glob(".trajectory.csv.*.tmp")):
            return
        time.sleep(0.05)
    proc.kill()
    pytest.fail("the run did not start writing samples")


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_mid_run_keeps_every_sample_and_the_stop(
    tmp_path: Path, signum: signal.Signals
) -> None:
    out = tmp_path / "o"
    proc = _start(out)
    _wait_for_samples(proc, out)
    sent = time.monotonic()
    proc.send_signal(signum)
    stdout, stderr = proc.communicate(timeout=60)
    reacted = time.monotonic() - sent
    assert proc.returncode == 130, stderr
    summary = json.loads(stdout)
    assert summary["status"] == "interrupted"
    assert summary["message"].startswith(f"interrupted by {signum.name}; stopped at t = ")
    assert f"interrupted at t = {summary['t_reached_s']:.9g} s of 50000 s" in stderr
    # Reacted within one integrator step (the process then writes its summary): seconds
    # on a loaded machine, nothing like the minutes the run had left.
    assert reacted < 20.0

    data = _read_csv(out / "trajectory.csv")
    n = len(data)
    assert n == summary["n_samples"] and 500 <= n < 5_000_001
    t_stop = data[-1, 0]
    assert t_stop == summary["t_reached_s"] == summary["final_time_s"]
    # Every grid sample up to the stop is there, then the state at the stop, between two
    # grid points.
    np.testing.assert_array_equal(data[:-1, 0], np.arange(n - 1) * STEP)
    assert (n - 2) * STEP < t_stop < (n - 1) * STEP + 1e-9

    # The same run, uninterrupted, up to the last grid sample: the CSV holds 17
    # significant digits, which read back to the same doubles, and the integrator took
    # the same steps, so the samples agree to the last bit.
    sc = load_scenario(PAPER)
    full = simulate(sc, duration=(n - 2) * STEP, output_step=STEP)
    np.testing.assert_array_equal(data[:-1, 1:5], full.states())
    # The state at the stop is that of a run to that time (its last steps differ:
    # a tolerance of 1e-14 per step leaves differences ~1e-10 of the state's scale).
    to_stop = simulate(sc, duration=t_stop, output_step=t_stop)
    scale = np.max(np.abs(full.states()), axis=0)
    assert np.all(np.abs(data[-1, 1:5] - to_stop.states()[-1]) <= 1e-8 * scale)


def _session(sid: int) -> list[str]:
    """The command lines of the live processes of session ``sid`` (from /proc)."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            cmdline = (stat.parent / "cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:  # ended meanwhile
            continue
        if int(fields[3]) == sid and fields[0] != "Z":
            found.append(cmdline)
    return found


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_while_the_paper_s_figures_are_drawn(tmp_path: Path, signum: int) -> None:
    # paper --report draws its figures in a process of its own.  A terminal's Ctrl-C
    # reaches the whole process group (SIGINT to both), a scheduler's SIGTERM the
    # command alone: either way the command ends the drawing, leaves the directory as it
    # was, says so in one line, and no process is left behind.
    out = tmp_path / "report"
    cmd = [sys.executable, "-m", "gyrocompass.cli.main", "paper", "--report", str(out)]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    end = time.monotonic() + 120.0
    while not any(out.glob(".report.*.tmp/*.png")) and time.monotonic() < end:  # drawing
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.02)
    drawer = [c for c in _session(proc.pid) if "gyrocompass.plots.draw" in c]
    if signum == signal.SIGINT:
        import os

        os.killpg(proc.pid, signum)
    else:
        proc.send_signal(signum)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    assert err.splitlines() == [  # one line: the command's, not also the command line's
        f"gyrocompass paper: interrupted; the report in {out} is not written (the directory "
        "was left as it was)"
    ]
    assert sorted(p.name for p in out.iterdir()) == [".gyrocompass.lock"]
    assert drawer, "the figures' process was running"
    time.sleep(0.5)  # an orphan, if any, reaped
    assert _session(proc.pid) == [], "a process of the run is left"
