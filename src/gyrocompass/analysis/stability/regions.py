r"""A stability chart's regions: the resonances of the quiet base's modes, the connected
regions of unstable cells labelled with the resonance nearest to each tip, and the
boundaries located between a stable and an unstable cell.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from gyrocompass.analysis.stability.checkpoint import NO_PERIODIC_MOTION, UNSTABLE

MAX_ORDER = 3


@dataclass(frozen=True)
class Resonance:
    r"""One resonance of the quiet base's modes.

    Attributes
    ----------
    kind
        ``"principal"``, ``"combination"`` or ``"direct"``.
    label
        For instance ``"2wn/1"``, ``"(wn+ws)/2"``, ``"ws/1"``.
    angular_frequency
        Its excitation frequency, rad/s.
    order
        :math:`n`.
    """

    kind: str
    label: str
    angular_frequency: float
    order: int

    @property
    def symbol(self) -> str:
        """The label in the chart's notation: ``"2ωn"``, ``"(ωn+ωs)/2"``, ``"ωs/3"`` (the
        averaging's predictions use the same,
        :func:`gyrocompass.analysis.stability.vibration.resonance_symbol`)."""
        core, n = self.label.rsplit("/", 1)
        core = core.replace("wn", "ωn").replace("ws", "ωs").replace("-", "−")
        if n == "1":
            return core.strip("()")
        return f"{core}/{n}"


def resonances(nutation: float, slow: float, max_order: int = MAX_ORDER) -> tuple[Resonance, ...]:
    """The candidate resonances of modes at ``nutation`` and ``slow`` (rad/s)."""
    out: list[Resonance] = []
    for n in range(1, max_order + 1):
        for name, w in (("wn", nutation), ("ws", slow)):
            if w > 0.0:
                out.append(Resonance("principal", f"2{name}/{n}", 2.0 * w / n, n))
                out.append(Resonance("direct", f"{name}/{n}", w / n, n))
        if slow > 0.0:
            out.append(Resonance("combination", f"(wn+ws)/{n}", (nutation + slow) / n, n))
            out.append(Resonance("combination", f"(wn-ws)/{n}", (nutation - slow) / n, n))
    return tuple(out)


def chart_resonance(
    frequencies: Sequence[float],
    candidates: Sequence[Resonance],
    regions: Sequence[Region] = (),
) -> Resonance | None:
    """The resonance a chart over ``frequencies`` is centred on, from which its detuning
    is measured: that of its largest unstable region, or without one the candidate
    nearest to its middle frequency (None without candidates)."""
    labelled = [r for r in regions if r.resonance is not None]
    if labelled:
        return max(labelled, key=lambda r: r.cells).resonance
    mid = 0.5 * (float(frequencies[0]) + float(frequencies[-1]))
    return nearest_resonance(mid, candidates)


def nearest_resonance(nu: float, candidates: Sequence[Resonance]) -> Resonance | None:
    """The candidate nearest to ``nu`` in relative frequency."""
    if not candidates:
        return None
    return min(candidates, key=lambda r: abs(nu - r.angular_frequency) / r.angular_frequency)


@dataclass(frozen=True)
class Region:
    """One connected region of unstable cells (an instability tongue, as far as the grid
    shows it).

    Attributes
    ----------
    index
        Its number in :attr:`StabilityChart.regions` (1, 2, ...).
    cells
        How many grid cells it covers.
    tip_frequency, tip_amplitude
        The frequency and amplitude of its cell with the smallest amplitude (the tongue's
        tip, where the resonance is read).
    resonance
        The resonance nearest to the tip (None if there is no candidate).
    largest_exponent
        The largest characteristic exponent inside it, 1/s.
    """

    index: int
    cells: int
    tip_frequency: float
    tip_amplitude: float
    resonance: Resonance | None
    largest_exponent: float


@dataclass(frozen=True)
class Boundary:
    """A stability boundary located by bisection in frequency at one amplitude.

    ``stable_frequency`` and ``unstable_frequency`` bracket it (their distance is at most
    the tolerance asked for); ``frequency`` is their midpoint.
    """

    amplitude: float
    frequency: float
    stable_frequency: float
    unstable_frequency: float
    evaluations: int


def label_regions(
    verdicts: NDArray[np.int64],
    exponents: NDArray[np.float64],
    freqs: NDArray[np.float64],
    amps: NDArray[np.float64],
    w_n: float,
    w_s: float,
) -> tuple[NDArray[np.int64], tuple[Region, ...]]:
    """Number the connected regions of unstable cells (1, 2, ...; 0 elsewhere) and
    describe each, its tip's resonance read from the modes at ``w_n`` and ``w_s``."""
    # Loaded here: the package's other users (the paper's claims) never label regions,
    # and scipy.ndimage takes a tenth of a second to import.
    from scipy import ndimage

    unstable = (verdicts == UNSTABLE) | (verdicts == NO_PERIODIC_MOTION)
    labels, _ = ndimage.label(unstable)
    candidates = resonances(w_n, w_s)
    info = []
    # Each region looked at inside its bounding box: a noisy chart of many regions
    # costs the cells once, not once per region.
    for k, box in enumerate(ndimage.find_objects(labels), start=1):
        assert box is not None  # labels run from 1 to count without gaps
        rows, cols = np.nonzero(labels[box] == k)
        rows, cols = rows + box[0].start, cols + box[1].start
        i = int(rows.min())
        at_tip = np.sort(cols[rows == i])
        j = int(at_tip[len(at_tip) // 2])
        nu = float(freqs[j])
        lam = exponents[rows, cols]
        info.append(
            Region(
                index=k,
                cells=len(rows),
                tip_frequency=nu,
                tip_amplitude=float(amps[i]),
                resonance=nearest_resonance(nu, candidates),
                largest_exponent=float(np.nanmax(lam)) if np.any(np.isfinite(lam)) else math.nan,
            )
        )
    return labels.astype(np.int64), tuple(info)
