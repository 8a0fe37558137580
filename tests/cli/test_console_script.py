"""The installed console script and ``python -m``: real processes, real exit codes."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

PAPER = str(Path(__file__).resolve().parents[2] / "examples" / "paper.toml")


def test_console_script_and_module(tmp_path: Path) -> None:
    # The installed console script and `python -m` run the same main(); one good run and
    # one rejected file, in real processes.
    script = Path(sys.executable).with_name("gyrocompass")
    command = [str(script)] if script.exists() else [sys.executable, "-m", "gyrocompass.cli.main"]
    env = {**os.environ, "PYTHONWARNINGS": "error"}
    good = subprocess.run(
        [*command, "simulate", PAPER, "--duration", "0.02 s", "--json", "--no-plots",
         "--out", str(tmp_path / "o")],
        capture_output=True, text=True, env=env, check=False, timeout=120,
    )  # fmt: skip
    assert good.returncode == 0, good.stderr
    summary = json.loads(good.stdout)
    assert summary["t_end_s"] == 0.02 and len(summary["final_state"]) == 4

    bad = subprocess.run(
        [sys.executable, "-m", "gyrocompass.cli.main", "simulate", str(tmp_path / "none.toml")],
        capture_output=True, text=True, env=env, check=False, timeout=120,
    )  # fmt: skip
    assert bad.returncode == 2
    assert bad.stdout == ""
    assert bad.stderr.strip().count("\n") == 0 and "Traceback" not in bad.stderr
    assert "cannot read the file" in bad.stderr


def _driver(
    tmp_path: Path, *, entry: bool, sigint: Any = signal.SIG_DFL
) -> subprocess.CompletedProcess[str]:
    """A process that starts as the installed script does (its entry module first, when
    ``entry``) and is interrupted while a later import runs: the module ``slow_import``
    sends the process SIGINT from inside its own import, as a Ctrl-C landing in the
    command line's imports would.  The process starts with SIGINT's disposition
    ``sigint`` (a shell starts background jobs with it ignored)."""
    (tmp_path / "slow_import.py").write_text(
        "import signal\nsignal.raise_signal(signal.SIGINT)\nLOADED = True\n"
    )
    lines = ["import sys", f"sys.path.insert(0, {str(tmp_path)!r})"]
    if entry:
        lines.append("import gyrocompass.cli.console")
    lines += ["import slow_import", "print('not interrupted')"]
    return subprocess.run(
        [sys.executable, "-c", "\n".join(lines)],
        capture_output=True, text=True, check=False, timeout=60,
        preexec_fn=lambda: signal.signal(signal.SIGINT, sigint),
    )  # fmt: skip


def test_ctrl_c_while_the_script_imports_is_one_line(tmp_path: Path) -> None:
    done = _driver(tmp_path, entry=True)
    assert done.returncode == 130
    assert done.stderr == "gyrocompass: interrupted\n" and done.stdout == ""
    # The control: without the entry module the same Ctrl-C is a traceback.
    plain = _driver(tmp_path, entry=False)
    assert plain.returncode != 0 and "KeyboardInterrupt" in plain.stderr  # killed by SIGINT
    assert "Traceback" in plain.stderr
    # A script started with SIGINT ignored keeps it ignored.
    ignored = _driver(tmp_path, entry=True, sigint=signal.SIG_IGN)
    assert ignored.returncode == 0 and ignored.stdout == "not interrupted\n"


def test_main_takes_the_interrupts_back() -> None:
    # The entry module's handler (exit at once) holds SIGINT, SIGTERM and SIGHUP until
    # main() runs, which turns them into KeyboardInterrupt; once the command has
    # returned, the process ignores them while it exits.
    probe = (
        "import signal, sys\n"
        "from gyrocompass.cli import _signals, console\n"
        "stops = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)\n"
        "assert all(signal.getsignal(s) is _signals.interrupted_at_start for s in stops)\n"
        "sys.argv = ['gyrocompass', '--version']\n"
        "code = console.main()\n"
        "print(code, all(signal.getsignal(s) is signal.SIG_IGN for s in stops))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe],
        capture_output=True, text=True, check=True, timeout=60,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )  # fmt: skip
    assert done.stdout.splitlines()[-1] == "0 True"


def test_the_installed_script_starts_with_the_entry_module() -> None:
    import tomllib

    root = Path(__file__).resolve().parents[2]
    scripts = tomllib.loads((root / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts == {"gyrocompass": "gyrocompass.cli.console:main"}
    script = Path(sys.executable).with_name("gyrocompass")
    if script.exists():  # installed: the script imports nothing of ours before it
        text = script.read_text()
        ours = [ln for ln in text.splitlines() if "gyrocompass" in ln and "import" in ln]
        assert ours == ["from gyrocompass.cli.console import main"]


def _blas_threads(env: dict[str, str]) -> list[int]:
    """The thread counts of the BLAS libraries NumPy and SciPy load, in a process that
    starts as the installed script does."""
    code = (
        "import gyrocompass.cli.console, json\n"
        "import numpy, scipy.linalg\n"
        "from threadpoolctl import threadpool_info\n"
        "print(json.dumps([i['num_threads'] for i in threadpool_info() "
        "if i['user_api'] == 'blas']))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True,
        timeout=60,
    )  # fmt: skip
    counts: list[int] = json.loads(done.stdout)
    return counts


def test_console_runs_blas_on_one_thread_unless_told_otherwise() -> None:
    # The entry module sets the BLAS thread count before NumPy loads its BLAS: one thread,
    # unless the environment asks for another number, which is kept.
    env = {
        k: v
        for k, v in os.environ.items()
        if k not in {"OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS"}
    }
    assert set(_blas_threads(env)) == {1}
    # (OpenBLAS takes no more threads than the cores the process may run on.)
    assert set(_blas_threads({**env, "OPENBLAS_NUM_THREADS": "2"})) == {
        min(2, len(os.sched_getaffinity(0)))
    }


def test_console_leaves_the_run_s_objects_to_the_exit(tmp_path: Path) -> None:
    # After a command returns, whatever its exit status, the entry point freezes the
    # objects the run made, so that the interpreter's teardown does not walk them.
    code = (
        "import gc, sys\n"
        "from gyrocompass.cli import console\n"
        "sys.argv = ['gyrocompass', *sys.argv[1:]]\n"
        "code = console.main()\n"
        "print(code, gc.get_freeze_count() > 10000)\n"
    )
    env = {**os.environ, "PYTHONWARNINGS": "error"}
    done = subprocess.run(
        [sys.executable, "-c", code, "approximate", PAPER, "--json"],
        capture_output=True, text=True, env=env, check=True, timeout=120,
    )  # fmt: skip
    assert done.stdout.splitlines()[-1] == "0 True"
    bad = subprocess.run(
        [sys.executable, "-c", code, "approximate", str(tmp_path / "none.toml")],
        capture_output=True, text=True, env=env, check=True, timeout=120,
    )  # fmt: skip
    assert bad.stdout.splitlines()[-1] == "2 True"
