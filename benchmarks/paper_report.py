"""Time of ``gyrocompass paper --report DIR``: wall and CPU time of every process, and
where the time goes.

Run from the repository root::

    python benchmarks/paper_report.py             # 5 runs of each
    python benchmarks/paper_report.py --runs 9

Each run is a fresh ``python -m gyrocompass.cli.main paper --report`` into an empty
directory: nothing computed is kept between runs (heyoka's compiled code is found in its
own cache on disk, as after any first run of an installation; Python's bytecode is
written once, as an installation does).  CPU time is user + system of the command and of
every process it waited for (the figures' process), from ``getrusage(RUSAGE_CHILDREN)``.

Then where the time goes: the same for the imports alone (the command's own and the
figures' process's), and ``-X importtime``'s heaviest top-level packages.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _env(cache: Path, src: Path) -> dict[str, str]:
    env = {**os.environ, "PYTHONPYCACHEPREFIX": str(cache)}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    env["PYTHONPATH"] = str(src)
    return env


def timed(args: list[str], env: dict[str, str]) -> tuple[float, float]:
    """Wall and CPU seconds (all the processes waited for) of one command."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    subprocess.run(args, check=True, env=env, stdin=subprocess.DEVNULL, **quiet)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def summary(label: str, runs: list[tuple[float, float]]) -> str:
    walls, cpus = [r[0] for r in runs], [r[1] for r in runs]
    load = os.getloadavg()[0]
    return (
        f"{label:<46}{statistics.median(walls):>8.2f}{min(walls):>8.2f}"
        f"{statistics.median(cpus):>9.2f}{min(cpus):>8.2f}{load:>7.1f}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument(
        "--before",
        type=Path,
        help="the src directory of an earlier version: its command is timed in turns with "
        "this one's (rows marked 'before')",
    )
    args = parser.parse_args()
    python = sys.executable
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        env = _env(folder / "pycache", ROOT / "src")
        commands = {
            "paper --report DIR": lambda k: [
                python, "-m", "gyrocompass.cli.main", "paper", "--report", str(folder / f"r{k}")
            ],
            "paper (the table and claims, no report)": lambda k: [
                python, "-m", "gyrocompass.cli.main", "paper"
            ],
            "imports of the command (gyrocompass.paper, heyoka)": lambda k: [
                python, "-c", "import gyrocompass.paper, gyrocompass.cli.main, heyoka"
            ],
            "the figures' process with nothing to draw": lambda k: [
                python, "-m", "gyrocompass.plots.draw"
            ],
            "python -c pass": lambda k: [python, "-c", "pass"],
        }  # fmt: skip
        envs = dict.fromkeys(commands, env)
        if args.before is not None:
            before = _env(folder / "pycache-before", args.before.resolve())
            for label in list(commands)[:2]:
                commands[f"before: {label}"] = commands[label]
                envs[f"before: {label}"] = before
        for label, make in commands.items():  # bytecode and heyoka's cache, once
            subprocess.run(make(-1), check=True, env=envs[label], stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
        results: dict[str, list[tuple[float, float]]] = {k: [] for k in commands}
        for k in range(args.runs):  # in turns: a busy machine slows them alike
            for label, make in commands.items():
                results[label].append(timed(make(k), envs[label]))
        print(
            f"gyrocompass paper --report: {args.runs} runs each, in turns; {os.cpu_count()} cores"
        )
        print(f"{'command':<46}{'wall':>8}{'best':>8}{'CPU':>9}{'best':>8}{'load':>7}")
        print("-" * 86)
        for label, runs in results.items():
            print(summary(label, runs))
        print("   wall, CPU: median seconds (best: the least); CPU over every process;")
        print("   load: the 1-minute load average after the row's last run.")
        done = subprocess.run(
            [python, "-X", "importtime", "-m", "gyrocompass.cli.main", "paper"],
            env=env, capture_output=True, text=True, check=True,
        )  # fmt: skip
    top: dict[str, int] = {}
    for line in done.stderr.splitlines():
        if not line.startswith("import time:") or "|" not in line:
            continue
        _, cumulative, name = line.split("|")
        if not cumulative.strip().isdigit():  # the header
            continue
        if name.startswith(" ") and not name.startswith("  "):  # imported by the command
            top[name.strip()] = int(cumulative)
    print("\nHeaviest imports of the command (-X importtime, cumulative, ms; one run):")
    for name, us in sorted(top.items(), key=lambda kv: -kv[1])[:10]:
        print(f"   {name:<44}{us / 1e3:>8.0f}")


if __name__ == "__main__":
    main()
