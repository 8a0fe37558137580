"""A stop signal at the edges of a command, in real processes: while it imports its
numerics, once its results are out, repeatedly near its end; and worker processes that
never hold their parent's lock.

The signal during the imports is sent from inside the process (a ``sitecustomize``
module that the test puts on the path traps the first import of NumPy or SymPy), so
that it lands there whatever the machine's speed.
"""

from __future__ import annotations

import csv
import json
import multiprocessing
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from gyrocompass._files import DirectoryBusyError, DirectoryLock

ROOT = Path(__file__).resolve().parents[2]
PAPER = str(ROOT / "examples" / "paper.toml")
CERTIFY = str(ROOT / "examples" / "certify.toml")
MAIN = [sys.executable, "-m", "gyrocompass.cli.main"]
TIMEOUT = 120.0  # generous for a loaded two-core machine; a run that needs it has hung

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")

# Sends the process a signal from inside the first import of NumPy or SymPy: directly,
# or from text run by exec() (as dataclasses and namedtuples build their methods while a
# module is imported), after which CPython would end the process by SIGINT.
TRAP = """
import os, sys

class _Trap:
    fired = False

    def find_spec(self, name, path=None, target=None):
        if name in ("numpy", "sympy") and not _Trap.fired:
            _Trap.fired = True
            signum = int(os.environ["TRAP_SIGNUM"])
            if os.environ["TRAP_HOW"] == "exec":
                exec(f"import os\\nos.kill(os.getpid(), {signum})\\nx = [k for k in range(3)]")
            elif os.environ["TRAP_HOW"] == "swallow":  # a library that catches it, goes on
                try:
                    os.kill(os.getpid(), signum)
                    x = [k for k in range(3)]
                except KeyboardInterrupt:
                    open(os.environ["TRAP_HOW"] + ".done", "w").close()
            else:
                os.kill(os.getpid(), signum)
        return None

sys.meta_path.insert(0, _Trap())
"""


def _trapped(tmp_path: Path, signum: int, how: str) -> dict[str, str]:
    (tmp_path / "sitecustomize.py").write_text(TRAP, encoding="utf-8")
    path = os.pathsep.join(p for p in (str(tmp_path), os.environ.get("PYTHONPATH")) if p)
    return {**os.environ, "PYTHONPATH": path, "TRAP_SIGNUM": str(signum), "TRAP_HOW": how}


def _sweep(tmp_path: Path) -> str:
    path = tmp_path / "sweep.toml"
    path.write_text(
        f'scenario = {PAPER!r}\noutputs = ["modes"]\n[grid]\n"base.latitude" = ["10 deg"]\n',
        encoding="utf-8",
    )
    return str(path)


POINT = ["--frequency", "7296.6 rad/s", "--amplitude", "1 m/s^2"]  # one Floquet analysis
COMMANDS: dict[str, Any] = {
    "simulate": lambda tmp: ["simulate", PAPER, "--duration", "3000 s", "--out", f"{tmp}/o"],
    "equilibrium": lambda tmp: ["equilibrium", PAPER],
    "modes": lambda tmp: ["modes", PAPER],
    "equations": lambda tmp: ["equations"],
    "approximate": lambda tmp: ["approximate", PAPER],
    "paper": lambda tmp: ["paper"],
    "stability": lambda tmp: ["stability", PAPER, *POINT],
    "sweep": lambda tmp: ["sweep", _sweep(tmp), "--serial", "--out", f"{tmp}/s"],
    "certify": lambda tmp: ["certify", CERTIFY],
    "design": lambda tmp: ["design", CERTIFY, "--schuler-latitude", "45deg"],
    "errors": lambda tmp: ["errors", CERTIFY],
}

CASES = [(name, signal.SIGTERM, "exec") for name in COMMANDS] + [
    ("simulate", signal.SIGTERM, "import"),
    ("simulate", signal.SIGHUP, "exec"),
    ("simulate", signal.SIGINT, "exec"),
    ("certify", signal.SIGHUP, "import"),
]


@pytest.mark.parametrize(
    ("command", "signum", "how"),
    CASES,
    ids=[f"{c}-{signal.Signals(s).name}-{h}" for c, s, h in CASES],
)
def test_a_signal_while_a_command_imports_its_numerics_is_one_line(
    tmp_path: Path, command: str, signum: int, how: str
) -> None:
    # Before, SIGTERM and SIGHUP ended every command by their default action here
    # (exit -15, -1) and the SIGINT caught by the command line still ended the process
    # by SIGINT once it had passed through exec().
    done = subprocess.run(
        [*MAIN, *COMMANDS[command](tmp_path)],
        capture_output=True, text=True, check=False, timeout=TIMEOUT,
        env=_trapped(tmp_path, signum, how),
    )  # fmt: skip
    assert done.returncode == 130, done.stderr
    assert done.stdout == ""
    name = signal.Signals(signum).name
    assert re.fullmatch(f"gyrocompass( {command})?: interrupted by {name}\n", done.stderr), (
        done.stderr
    )


def test_a_stop_lost_by_the_code_it_interrupted_is_taken_by_a_later_signal(
    tmp_path: Path,
) -> None:
    # The first SIGTERM's KeyboardInterrupt is caught and dropped (the trap stands for a
    # library that does so); the signals after it would join a stop that is not under
    # way, and the table of 16 000 equilibria would go on for tens of seconds.  Once
    # that stop has been "under way" longer than a stop takes, the next one stops it.
    latitudes = " ".join(f"{0.1 * k:.1f}" for k in range(801))
    proc = subprocess.Popen(
        [*MAIN, "errors", CERTIFY, "--latitudes", latitudes],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env=_trapped(tmp_path, signal.SIGTERM, "swallow"), cwd=tmp_path,
    )  # fmt: skip
    end = time.monotonic() + TIMEOUT
    while not (tmp_path / "swallow.done").exists():  # the first signal, and its loss
        assert proc.poll() is None and time.monotonic() < end, proc.communicate()
        time.sleep(0.01)
    while proc.poll() is None and time.monotonic() < end:
        proc.send_signal(signal.SIGTERM)
        time.sleep(0.05)
    stdout, err = proc.communicate(timeout=TIMEOUT)
    assert proc.returncode == 130, err
    assert err == "gyrocompass errors: interrupted by SIGTERM\n" and stdout == ""


def test_signals_once_the_results_are_out_never_kill_the_command(tmp_path: Path) -> None:
    # The summary on stdout comes after every file is written and the lock released:
    # signals from then on (every 20 ms until the process is gone) find the command
    # ending.  Before, the first one after the command's own handling ended killed it
    # by SIGTERM's default action (-15) in the interpreter's teardown.
    proc = subprocess.Popen(
        [*MAIN, "simulate", PAPER, "--duration", "0.5 s", "--out", str(tmp_path), "--no-plots"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    assert proc.stdout is not None
    first = proc.stdout.readline()
    assert first.startswith("paper:"), first
    end = time.monotonic() + TIMEOUT
    while proc.poll() is None and time.monotonic() < end:
        proc.send_signal(signal.SIGTERM)
        time.sleep(0.02)
    _, err = proc.communicate(timeout=TIMEOUT)
    # 0 if the signals came once the status was decided (ignored while the process
    # exits), 130 if one came before: never a death by signal, never more than a line.
    assert proc.returncode in (0, 130), err
    assert "Traceback" not in err and len(err.splitlines()) == (proc.returncode == 130)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["status"] == "completed"


def test_repeated_signals_to_the_end_of_a_run_keep_every_sample(tmp_path: Path) -> None:
    # SIGHUP every 40 ms from the first chunk of samples until the process is gone: the
    # first stops the run, the others are part of that stop and cannot cut the writing
    # of the results short.
    proc = subprocess.Popen(
        [*MAIN, "simulate", PAPER, "--duration", "3000 s", "--out", str(tmp_path), "--json",
         "--no-plots"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    end = time.monotonic() + TIMEOUT
    # Samples streamed: the integration runs (the file is created before it compiles).
    while not any(p.stat().st_size > 10_000 for p in tmp_path.glob(".trajectory.csv.*.tmp")):
        assert proc.poll() is None and time.monotonic() < end, proc.communicate()
        time.sleep(0.01)
    sent = 0
    while proc.poll() is None and time.monotonic() < end:
        proc.send_signal(signal.SIGHUP)
        sent += 1
        time.sleep(0.04)
    stdout, err = proc.communicate(timeout=TIMEOUT)
    assert proc.returncode == 130, err
    summary = json.loads(stdout)
    assert summary["status"] == "interrupted" and summary["message"].startswith(
        "interrupted by SIGHUP; stopped at t = "
    )
    # (A note of the run's expected cost comes first on a machine slow enough to make
    # the run a long one.)
    notes = [line for line in err.splitlines() if "this run will take" not in line]
    assert notes == [
        f"gyrocompass simulate: interrupted at t = {summary['t_reached_s']:.9g} s of 3000 s; "
        f"the samples computed so far are in {tmp_path}"
    ]
    with (tmp_path / "trajectory.csv").open(newline="") as f:
        rows = list(csv.reader(f))
    assert len(rows) - 1 == summary["n_samples"] > 0
    assert json.loads((tmp_path / "summary.json").read_text()) == summary
    assert sent >= 1


def _hold(ready: Any, done: Any) -> None:
    ready.set()
    done.wait(TIMEOUT)


@pytest.mark.skipif("fork" not in multiprocessing.get_all_start_methods(), reason="fork")
def test_a_forked_worker_does_not_hold_its_parent_s_lock(tmp_path: Path) -> None:
    # The stability chart forks its workers while its output directory is locked.  A
    # flock lasts while any copy of its descriptor is open, so before, a worker that
    # outlived its parent kept the directory locked in the parent's name.
    lock = DirectoryLock(tmp_path).acquire()
    context = multiprocessing.get_context("fork")
    ready, done = context.Event(), context.Event()
    child = context.Process(target=_hold, args=(ready, done))
    child.start()
    try:
        assert ready.wait(TIMEOUT)
        with pytest.raises(DirectoryBusyError):  # the parent holds it
            DirectoryLock(tmp_path).acquire()
        lock.release()
        DirectoryLock(tmp_path).acquire().release()  # free, though the child lives on
    finally:
        done.set()
        child.join(TIMEOUT)
    assert child.exitcode == 0
