"""An approximate solution sampled at given times, and the propagation :math:`e^{Zt}z_0`
of a linear system that the approximations are sampled with.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from gyrocompass.model import InputError


@dataclass(frozen=True, eq=False)
class ApproximateMotion:
    """An approximate solution sampled at times ``t``: total angles and rates.

    Attributes
    ----------
    t
        Times, s.
    alpha, beta
        :math:`\\alpha(t), \\beta(t)`, rad.
    alpha_rate, beta_rate
        Their rates, rad/s.
    """

    t: NDArray[np.float64]
    alpha: NDArray[np.float64]
    beta: NDArray[np.float64]
    alpha_rate: NDArray[np.float64]
    beta_rate: NDArray[np.float64]

    def states(self) -> NDArray[np.float64]:
        """``(n, 4)`` array of (α, β, α̇, β̇)."""
        return np.column_stack([self.alpha, self.beta, self.alpha_rate, self.beta_rate])


def times(t: ArrayLike, name: str = "t") -> NDArray[np.float64]:
    """``t`` as a 1-D float array of finite, non-negative, non-decreasing times."""
    tt = np.atleast_1d(np.asarray(t, dtype=float))
    if tt.ndim != 1 or tt.size == 0:
        raise InputError(f"{name} must be a non-empty 1-D array of times; got shape {tt.shape}")
    if not np.all(np.isfinite(tt)) or tt[0] < 0.0 or np.any(np.diff(tt) < 0.0):
        raise InputError(
            f"{name} must be finite, non-negative and non-decreasing; got values from "
            f"{tt.min():g} s to {tt.max():g} s"
        )
    return tt


def propagate(generator: NDArray[Any], z0: NDArray[Any], t: NDArray[np.float64]) -> NDArray[Any]:
    """:math:`z(t) = e^{Zt}z_0` at the (sorted) times ``t``, shape ``(len(t), n)``.

    Notes
    -----
    On a uniform grid (steps equal to :math:`10^{-15}` s) the samples are built in blocks
    of :math:`B \\approx \\sqrt{N}`: the first block by steps of :math:`e^{Zh}`, each next
    one as :math:`e^{ZBh}` times the previous, one matrix product per block.  Otherwise
    it steps from one sample to the next with :math:`e^{Z\\Delta t}` (one matrix
    exponential per distinct step).  Either way a sample is reached through at most a
    few hundred products, whose rounding is far below what the approximations are
    compared at.
    """
    out = np.empty((len(t), len(z0)), dtype=np.result_type(generator, z0))
    z = np.array(z0, dtype=out.dtype)
    if len(t) == 0:
        return out
    if t[0] != 0.0:
        z = sla.expm(generator * float(t[0])) @ z
    steps = np.diff(t)
    if len(steps) > 1 and np.all(np.abs(steps - steps[0]) <= 1e-15) and steps[0] > 0.0:
        h = float(steps[0])
        block = max(1, math.isqrt(len(t)))
        phi = sla.expm(generator * h)
        for i in range(min(block, len(t))):
            out[i] = z
            z = phi @ z
        jump = sla.expm(generator * (block * h))
        for start in range(block, len(t), block):
            stop = min(start + block, len(t))
            out[start:stop] = (jump @ out[start - block : stop - block].T).T
        return out
    out[0] = z
    cache: dict[float, NDArray[Any]] = {}
    for i in range(1, len(t)):
        dt = float(t[i] - t[i - 1])
        if dt != 0.0:
            key = round(dt, 15)
            phi = cache.get(key)
            if phi is None:
                phi = sla.expm(generator * dt)
                if len(cache) < 64:
                    cache[key] = phi
            z = phi @ z
        out[i] = z
    return out
