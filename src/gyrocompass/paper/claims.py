"""A claim of the paper and its evidence: what :mod:`gyrocompass.paper.conclusions` makes.

Each :class:`Claim` holds the statement, the numbers that test it (:class:`Evidence`)
and its verdict; :data:`NOTICEABLE` and :data:`MUCH_LARGER` are the thresholds the
verdicts are decided against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Literal

from gyrocompass.model import Scenario

ClaimVerdict = Literal["holds", "holds in part", "does not hold"]

#: A deviation of the spin axis that counts as noticeable: 0.1° (the heading accuracy
#: expected of a marine gyrocompass is of this order).
NOTICEABLE = math.radians(0.1)

#: A ratio of mean drift rates that counts as "far exceeds".
MUCH_LARGER = 10.0

#: The stated tilted start of the drift claims, rad: that of the report's second figure
#: of the approximations (where the drift's terms in sin β0 do not vanish).
TILT = 0.3

#: The rotor spins of the spin claim, as multiples of the scenario's own.
SPINS = (0.25, 0.5, 1.0, 2.0)

#: Damping in azimuth of the damped instrument of the settling claim, N·m·s/rad: with
#: the paper's rotor and pendulum, a damping ratio of the north-seeking mode of 0.11.
AZIMUTH_DAMPING = 0.5

#: Length of the run that shows the undamped swing, in slow (north-seeking) periods.
SWING_PERIODS = 2.0

#: Amplitude of the base vibration for the stability claims, m/s² (the paper's example
#: acceleration).
VIBRATION = 1.0

#: Amplitude at which the combination tongue is located and checked, m/s² (sway): next to
#: the direct resonance the tongue lies 346 first-order widths from where first-order
#: averaging puts it, and at 0.01 m/s² there is none on the small response's branch.
COMBINATION_CHECK = 1e-3


@dataclass(frozen=True)
class Evidence:
    """One number behind a claim.

    Attributes
    ----------
    quantity
        What it is.
    approximate
        By the paper's method (first or second approximation, averaging), or ``None``.
    exact
        From the exact solution of the full equations (or their exact linearisation),
        or ``None`` where none applies.
    unit
        SI unit.
    conditions
        The conditions the number was computed at (base, start, instrument; as
        :func:`conditions` writes them), or ``None`` where the quantity names them.
    """

    quantity: str
    approximate: float | None
    exact: float | None
    unit: str
    conditions: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "quantity": self.quantity,
            "approximate": self.approximate,
            "exact": self.exact,
            "unit": self.unit,
            "conditions": self.conditions,
        }


@dataclass(frozen=True)
class Claim:
    """One statement of the paper with its evidence and verdict.

    Attributes
    ----------
    place
        Where the paper makes it (``"introduction"``, ``"after (21)"``, ``"after (23)"``,
        ``"after (24)"``, ``"conclusion"``).
    claim
        The statement, in English.
    evidence
        The numbers that test it.
    verdict
        ``"holds"``, ``"holds in part"`` or ``"does not hold"``, decided from the
        evidence (the exact values where there are some).
    note
        Why, in one or two sentences with the numbers.
    """

    place: str
    claim: str
    evidence: tuple[Evidence, ...]
    verdict: ClaimVerdict
    note: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "place": self.place,
            "claim": self.claim,
            "evidence": [e.to_dict() for e in self.evidence],
            "verdict": self.verdict,
            "note": self.note,
        }


def deg(x: float) -> str:
    return f"{math.degrees(x):.3g}°"


def conditions(sc: Scenario, *, start: bool = False, spin: bool = False) -> str:
    """The conditions of ``sc`` as the claims' evidence names them: the base (its
    latitude, speed, course and constant acceleration), with ``start`` the initial
    state and with ``spin`` the rotor's spin."""
    b = sc.base
    parts = [f"φ = {deg(b.latitude)}"]
    if b.speed == 0.0:
        parts.append("base at rest on the Earth")
    else:
        parts.append(f"v = {b.speed * 3.6:.4g} km/h, K = {deg(b.course)}")
    a = b.acceleration
    parts.append(
        f"a = ({a[0]:g}, {a[1]:g}, {a[2]:g}) m/s² (east, north, up)" if any(a) else "a = 0"
    )
    if spin:
        parts.append(f"spin {sc.instrument.rotor.spin_rate * 30.0 / math.pi:.5g} rpm")
    if start:
        i = sc.initial
        parts.append(
            f"α0 = {deg(i.alpha)}, β0 = {deg(i.beta)}, α̇0 = {i.alpha_rate:g} rad/s, "
            f"β̇0 = {i.beta_rate:g} rad/s"
        )
    return "; ".join(parts)


def fixed(sc: Scenario) -> Scenario:
    """The same instrument on a base at rest on the Earth."""
    return replace(sc, base=replace(sc.base, speed=0.0, acceleration=(0.0, 0.0, 0.0)))
