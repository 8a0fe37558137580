"""Start-up of the commands, cold, with the analysis's symbolic results generated ahead
(the default) and with them derived in the process (the route before, forced).

Usage::

    .venv/bin/python benchmarks/analytic_start.py [--repeat N] [--baseline REV] [--first-run]

Each command runs in a fresh interpreter, ``--repeat`` times; the table gives the median
wall time and the median CPU time (user + system) of the process.  On a machine shared
with other work the wall time includes the waits for a core; the CPU time does not.
The targets (issue 7): ``--help`` within 0.3 s, ``approximate examples/paper.toml``
within 2 s, ``paper --report DIR`` within 4 s; each row says whether its median wall
time meets it.  A run also checks that both routes print the same numbers for
``approximate --json``.

``--baseline REV`` times the same commands, in the same run and alternating with the
current code, with the package's source as it was at the git revision ``REV`` (exported
into a temporary directory and put first on ``PYTHONPATH``).  ``--first-run`` adds one
run of each command with empty caches (a fresh ``XDG_CACHE_HOME``: heyoka's compiled
integrators, pint's parsed definitions and matplotlib's font list), as the first run
after an installation is.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = str(ROOT / "examples" / "paper.toml")

# The route before: the kernels lambdified from the SymPy derivation in the process, and
# the symbolic comparison of the printed equations redone (as the reproduction did).
DERIVED = (
    "import sys\n"
    "from gyrocompass.analysis.approximation.symbolic.codegen import derivation_route\n"
    "with derivation_route():\n"
    "    if sys.argv[1] == 'paper':\n"
    "        from gyrocompass.equations.paper import compare_with_paper\n"
    "        compare_with_paper()\n"
    "    from gyrocompass.cli.main import main\n"
    "    status = main(sys.argv[1:])\n"
    "raise SystemExit(status)\n"
)
# The installed script's entry point (its start-up settings included).
GENERATED = "from gyrocompass.cli.console import main\nraise SystemExit(main())\n"


def _run(
    script: str, args: list[str], env: dict[str, str] | None = None
) -> tuple[float, float, str]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", script, *args],
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ, **(env or {})},
    )
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, done.stdout


def _differences(a: object, b: object, key: str = "") -> list[tuple[float, str]]:
    """Relative differences of the numbers of two JSON documents, with their keys."""
    if isinstance(a, dict) and isinstance(b, dict):
        return [d for k in a for d in _differences(a[k], b[k], k)]
    if isinstance(a, list) and isinstance(b, list):
        return [d for x, y in zip(a, b, strict=True) for d in _differences(x, y, key)]
    if isinstance(a, float) and isinstance(b, float) and math.isfinite(a):
        return [(abs(a - b) / max(abs(a), abs(b), 1e-300), key)]
    return []


def _source_at(revision: str, into: Path) -> Path:
    """The package's source at ``revision``, exported into ``into``; returns its ``src``."""
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", revision, "src"], capture_output=True, check=True
    )
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive.stdout, check=True)
    return into / "src"


def _verdict(wall: float, target: float | None) -> str:
    if target is None:
        return ""
    return "met" if wall <= target else "NOT met"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--baseline", metavar="REV", help="also time the source at git REV")
    parser.add_argument("--first-run", action="store_true", help="add a run with empty caches")
    opts = parser.parse_args()
    scratch = Path(tempfile.mkdtemp(prefix="gyrocompass-bench-"))
    out = str(scratch / "report")
    cases = [
        ("--help", ["--help"], None, 0.3),
        ("approximate examples/paper.toml", ["approximate", EXAMPLE], "approximate", 2.0),
        ("paper --report DIR", ["paper", "--report", out], "paper", 4.0),
    ]
    pycache = any(ROOT.glob(".venv/lib/python*/site-packages/numpy/__pycache__"))
    print(f"bytecode of the installed packages compiled: {pycache}")
    print(f"load average at start: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    routes: list[tuple[str, str, dict[str, str] | None]] = [("generated", GENERATED, None)]
    if opts.baseline:
        src = _source_at(opts.baseline, scratch)
        routes.append((f"at {opts.baseline}", GENERATED, {"PYTHONPATH": str(src)}))
    header = f"{'command':34s} {'route':14s} {'wall s':>8s} {'cpu s':>8s} {'target s':>9s}"
    print(header)
    for label, args, derived, target in cases:
        chosen = routes + ([("derived", DERIVED, None)] if derived else [])
        times: dict[str, list[tuple[float, float]]] = {name: [] for name, _, _ in chosen}
        for _ in range(opts.repeat):  # alternating, so that the load falls on all alike
            for name, script, env in chosen:
                times[name].append(_run(script, args, env)[:2])
        for name, _, _ in chosen:
            wall = statistics.median(t[0] for t in times[name])
            cpu = statistics.median(t[1] for t in times[name])
            mine = name == "generated"
            shown = f"{target:9.1f}  {_verdict(wall, target)}" if mine else ""
            print(f"{label:34s} {name:14s} {wall:8.2f} {cpu:8.2f} {shown}")
        if opts.first_run:
            empty = {"XDG_CACHE_HOME": tempfile.mkdtemp(dir=scratch, prefix="cache-")}
            wall, cpu, _ = _run(GENERATED, args, empty)
            print(f"{label:34s} {'empty caches':14s} {wall:8.2f} {cpu:8.2f}")
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")
    gen = json.loads(_run(GENERATED, ["approximate", EXAMPLE, "--json"])[2])
    der = json.loads(_run(DERIVED, ["approximate", EXAMPLE, "--json"])[2])
    diffs = sorted(_differences(gen, der), reverse=True)
    print(f"approximate --json, generated against derived, {len(diffs)} numbers; largest")
    print("relative differences (rounding, magnified where the value is a cancellation):")
    for rel, key in diffs[:4]:
        print(f"  {rel:.1e}  {key}")


if __name__ == "__main__":
    main()
