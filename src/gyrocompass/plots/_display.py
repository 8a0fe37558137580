"""What the figures show of values that are zero to rounding: 0.

A curve whose samples are all within rounding of zero, beside others of the same
quantity that are not (β on a level base while α swings, say), is rounding noise:
drawn as computed, its axis would zoom into the noise and label it ``1e-17`` with an
offset text ``1e-16``.  The rule is that of the text outputs
(:func:`gyrocompass.analysis.approximation.roots.zero_to_rounding`): a value within
:data:`~gyrocompass.analysis.approximation.roots.ROUNDING` (64 machine epsilons) of the scale of the
quantities it is shown with is shown as 0.  Every figure applies it here, to the values
it draws and to the numbers it writes.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: :data:`gyrocompass.analysis.approximation.roots.ROUNDING`, written out so that the
#: figures' process (:mod:`gyrocompass.plots.draw`) loads no analysis package, and
#: SciPy with it, for one number (a test holds the two equal).
ROUNDING = 64 * float(np.finfo(float).eps)


def _peak(values: ArrayLike) -> float:
    a = np.abs(np.asarray(values, dtype=float))
    a = a[np.isfinite(a)]
    return float(a.max()) if a.size else 0.0


def shown(*arrays: ArrayLike) -> list[NDArray[np.float64]]:
    """The arrays as drawn: every value within rounding of zero, relative to the largest
    finite magnitude among all of them (their common scale), set to 0."""
    tol = ROUNDING * max((_peak(a) for a in arrays), default=0.0)
    out = []
    for a in arrays:
        v = np.array(a, dtype=float)
        v[np.abs(v) <= tol] = 0.0
        out.append(v)
    return out


def number(x: float, spec: str, scale: float) -> str:
    """``x`` formatted with ``spec``, or ``"0"`` when it is within rounding of zero
    relative to ``scale`` (the magnitude of the quantities it is shown with)."""
    if abs(x) <= ROUNDING * abs(scale):
        return "0"
    return format(x, spec)
