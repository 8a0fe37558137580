"""What a process computes a sweep's rows with: gyrocompass's version, a digest of the
code that decides the numbers, and the versions of the libraries that compute them.

Two processes with the same :class:`Identity` write the same rows for the same chunk (on
the same kind of processor), so a cluster whose workers differ is refused, and so is
resuming a results directory begun with another identity.  Nothing here loads Dask: a
worker runs :func:`identity` to say what it is.
"""

from __future__ import annotations

import functools
import hashlib
import sys
from dataclasses import dataclass
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

#: The code that decides a row, in the package: the model and its constants, the
#: generated equations, the solvers, the analyses, the scenario loader, and the sweep's
#: points and outputs (the command line, the plots, the paper's report and the running
#: of a sweep do not change a number).
MODEL_SOURCES = (
    "model",
    "equations",
    "solvers",
    "analysis",
    "io",
    "sweep/spec.py",
    "sweep/outputs.py",
    "sweep/evaluate.py",
)
#: The libraries whose versions can change a row's last bits.
LIBRARIES = ("numpy", "scipy", "heyoka", "pint")


@dataclass(frozen=True)
class Identity:
    """What computes a sweep's rows in one process.

    Attributes
    ----------
    version
        gyrocompass's installed version.
    model
        SHA-256 of the Python sources of :data:`MODEL_SOURCES` (paths and contents).
    libraries
        ``(name, version)`` of each of :data:`LIBRARIES`.
    """

    version: str
    model: str
    libraries: tuple[tuple[str, str], ...]

    def __str__(self) -> str:
        libraries = ", ".join(f"{name} {v}" for name, v in self.libraries)
        return f"gyrocompass {self.version} (model {self.model[:12]}; {libraries})"


def _installed(name: str) -> str:
    try:
        return version(name)
    except PackageNotFoundError:
        return "none"


@functools.cache
def identity() -> Identity:
    """This process's :class:`Identity` (computed once: a few milliseconds)."""
    root = Path(__file__).resolve().parents[1]
    digest = hashlib.sha256()
    for source in MODEL_SOURCES:
        where = root / source
        for path in sorted(where.rglob("*.py")) if where.is_dir() else [where]:
            digest.update(path.relative_to(root).as_posix().encode() + b"\0")
            digest.update(path.read_bytes() + b"\0")
    libraries = tuple((name, _installed(name)) for name in LIBRARIES)
    return Identity(_installed("gyrocompass"), digest.hexdigest(), libraries)


class WorkerMismatchError(RuntimeError):
    """Raised in a worker asked to compute with another :class:`Identity` than its own."""


def _where() -> str:
    """This Dask worker's address, or "this process" outside a worker."""
    distributed = sys.modules.get("distributed")  # loaded in a worker, never loaded here
    if distributed is not None:
        try:
            return str(distributed.get_worker().address)
        except ValueError:  # not in a worker
            pass
    return "this process"


def check_identity(expected: Identity) -> None:
    """Raise :class:`WorkerMismatchError` unless this process is ``expected``."""
    mine = identity()
    if mine != expected:
        raise WorkerMismatchError(
            f"the worker {_where()} runs {mine} and the sweep was started with {expected}; "
            "give every worker the same installation"
        )
