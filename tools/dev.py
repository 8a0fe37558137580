"""Set up the project's environment and run its main job or its checks.

Usage::

    python3 tools/dev.py run      # set up, then reproduce the paper's example (out/report)
    python3 tools/dev.py test     # set up, then run linters, type checks and the test suite
    python3 tools/dev.py docs     # set up, then build the documentation site (docs/_build/html)
    python3 tools/dev.py setup    # set up only

Only ``python3`` (3.11 or newer) is needed: the script makes ``.tools/`` (a virtual
environment holding the pinned ``uv``), and ``uv`` installs the locked versions of
``uv.lock`` into ``.venv/``, compiled to bytecode at install (otherwise every process
would compile the modules it imports from source, where the bytecode cannot be
written).  Running it again reuses both.
"""

from __future__ import annotations

import os
import subprocess
import sys
import venv
from pathlib import Path

UV_VERSION = "0.13.14"
ROOT = Path(__file__).resolve().parent.parent
TOOLS = ROOT / ".tools"


def _bin(env: Path, name: str) -> Path:
    sub = "Scripts" if os.name == "nt" else "bin"
    return env / sub / name


def _run(*args: str | Path) -> None:
    print("+", " ".join(str(a) for a in args), flush=True)
    completed = subprocess.run([str(a) for a in args], cwd=ROOT, check=False)
    if completed.returncode != 0:
        sys.exit(completed.returncode)


def setup() -> Path:
    """Make ``.tools`` with uv in it, then sync ``.venv`` from the lock file."""
    if sys.version_info < (3, 11):  # noqa: UP036 - this script is what tells the user
        sys.exit(f"gyrocompass needs Python 3.11 or newer; this is {sys.version.split()[0]}")
    uv = _bin(TOOLS, "uv")
    if not uv.exists():
        venv.EnvBuilder(with_pip=True, clear=True).create(TOOLS)
        _run(_bin(TOOLS, "python"), "-m", "pip", "install", "--quiet", f"uv=={UV_VERSION}")
    _run(uv, "sync", "--frozen", "--quiet", "--compile-bytecode", "--python", sys.executable)
    return uv


def main(argv: list[str]) -> None:
    command = argv[0] if argv else "run"
    if command not in {"run", "test", "docs", "setup"}:
        sys.exit(f"tools/dev.py: unknown command {command!r}; use one of: run, test, docs, setup")
    uv = setup()
    if command == "run":
        # out/report, not out/paper: `simulate examples/paper.toml` writes into out/paper.
        _run(uv, "run", "--frozen", "gyrocompass", "paper", "--report", "out/report")
    elif command == "test":
        _run(uv, "run", "--frozen", "ruff", "check", ".")
        _run(uv, "run", "--frozen", "ruff", "format", "--check", ".")
        _run(uv, "run", "--frozen", "mypy")
        _run(uv, "run", "--frozen", "lint-imports")
        _run(uv, "run", "--frozen", "pytest", *argv[1:])
    elif command == "docs":
        # Warnings are errors; the gallery's scripts run, their figures made afresh.
        _run(
            uv,
            "run",
            "--frozen",
            "sphinx-build",
            "-b",
            "html",
            "-W",
            "--keep-going",
            "-q",
            "docs",
            "docs/_build/html",
            *argv[1:],
        )
        print(f"the site is in {ROOT / 'docs' / '_build' / 'html' / 'index.html'}")


if __name__ == "__main__":
    main(sys.argv[1:])
