"""The cells of a stability chart and the checkpoint file that keeps them: the verdict
codes, the key of a chart's inputs, and the atomic write and the checked read of the
arrays that let an interrupted chart resume where it stopped."""

from __future__ import annotations

import hashlib
import json
import warnings
import zipfile
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gyrocompass._files import AtomicFile
from gyrocompass.model import InputError, Scenario

# Verdict codes of the chart's cells (undecided: a slow analysis whose exponent's error
# bar straddles zero, an edge nearer than the error).
NOT_COMPUTED, STABLE, UNSTABLE, NO_PERIODIC_MOTION, FAILED, UNDECIDED = -1, 0, 1, 2, 3, 4
VERDICTS = {
    NOT_COMPUTED: "not computed",
    STABLE: "stable",
    UNSTABLE: "unstable",
    NO_PERIODIC_MOTION: "no periodic motion",
    FAILED: "integration failed",
    UNDECIDED: "undecided",
}


def _inputs(
    scenario: Scenario, axis: str, freqs: NDArray[np.float64], amps: NDArray[np.float64], tol: float
) -> dict[str, Any]:
    return {
        "scenario": json.loads(json.dumps(asdict(scenario), default=str)),
        "axis": axis,
        "frequencies_rad_s": freqs.tolist(),
        "amplitudes": amps.tolist(),
        "tolerance": tol,
    }


def _key(inputs: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(inputs, sort_keys=True).encode()).hexdigest()


class _UnsavedError(Exception):
    """Raised by the chart's checkpoint write to stop the computation."""


class CheckpointError(OSError):
    """A chart's checkpoint could not be written (a full disk, a directory turned
    read-only): the chart stops, since what it computes from then on could not be
    kept; the message says how many points the checkpoint still holds."""

    def __str__(self) -> str:
        return str(self.strerror)


def _save(path: Path, key: str, arrays: dict[str, NDArray[Any]]) -> None:
    # Streamed into the file: no second copy of the arrays in memory.
    payload: dict[str, Any] = {"key": np.array(key), **arrays}
    with AtomicFile(path, "wb") as f:
        np.savez(f.file, **payload)


def _invalid(stored: dict[str, NDArray[Any]], arrays: dict[str, NDArray[Any]]) -> str | None:
    """Why the arrays read from a checkpoint cannot be resumed from, or None."""
    for name, blank in arrays.items():
        got = stored.get(name)
        if got is None:
            return f"it has no {name!r}"
        if got.shape != blank.shape or got.dtype != blank.dtype:
            want = f"{blank.dtype}{list(blank.shape)}"
            return f"its {name!r} is {got.dtype}{list(got.shape)}, not {want}"
    codes = stored["verdicts"]
    if not np.all(np.isin(codes, list(VERDICTS))):
        return "its verdicts are not verdict codes"
    done = codes != NOT_COMPUTED
    if np.any(np.isnan(stored["spectral_radius"][done])):
        return "a point marked computed has no spectral radius"
    return None


def _load(path: Path, key: str, arrays: dict[str, NDArray[Any]]) -> dict[str, NDArray[Any]] | None:
    """The checkpoint's arrays, or None when there is none or it cannot be used: one
    that is damaged (truncated by a full disk, overwritten) is said so in a warning and
    its points are computed again; one of another chart is refused."""
    if not path.exists():
        return None
    stored: dict[str, NDArray[Any]] = {}
    try:
        with open(path, "rb") as f:
            data = np.load(f, allow_pickle=False)
            if isinstance(data, np.lib.npyio.NpzFile):
                with data:
                    stored = {name: data[name] for name in data.files}
        reason = None if "key" in stored else "it is not a chart's checkpoint"
    # A damaged zip raises its own error, not an OSError; anything that fails to load
    # is damaged.  The reason is the error's first sentence.
    except (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile) as exc:
        reason = " ".join(str(exc).split()).split(". ")[0] or type(exc).__name__
    if reason is None and str(stored["key"]) != key:
        raise InputError(
            f"checkpoint {path} belongs to another chart (other scenario, grid or tolerance); "
            "delete it or name another checkpoint"
        )
    reason = reason or _invalid(stored, arrays)
    if reason is not None:
        warnings.warn(
            f"checkpoint {path} is damaged ({reason}); its points are computed again",
            UserWarning,
            stacklevel=3,
        )
        return None
    return stored
