"""The paper's claims about a vibrating base: combination frequencies and stability.

The stability claim's Floquet checks take most of the claims' time and need the
scenario alone, so :func:`stability_checks` starts them in a pool while the rest of the
reproduction runs (:func:`gyrocompass.paper.started_conclusions`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

from gyrocompass.analysis.approximation import averaging as av
from gyrocompass.analysis.stability import Excitation, combination_tongue, slow_floquet
from gyrocompass.analysis.stability.periodic import ExcitationAxis
from gyrocompass.analysis.stability.vibration import floquet_exponent, vibration_analysis
from gyrocompass.analysis.steady.modes import modes
from gyrocompass.model import ComputationError, Scenario
from gyrocompass.paper import _generated as generated
from gyrocompass.paper.claims import (
    COMBINATION_CHECK,
    VIBRATION,
    Claim,
    ClaimVerdict,
    Evidence,
)


def combination_frequencies(sc: Scenario) -> Claim:
    m = modes(sc)
    second = av.second_approximation(sc)
    slow24 = min(abs(z) for z in second.characteristic.roots)
    w_n, w_s = m.nutation_angular_frequency, m.slow_angular_frequency
    printed = 677.0
    return Claim(
        "after (24), conclusion",
        "the example's combination frequencies are ω1 = 677 rad/s and ω2 = 3600 rad/s",
        (
            Evidence("slow root |λ| of (24)", slow24, w_s, "rad/s"),
            Evidence(
                "nutation root |λ| of (24)", second.characteristic.nutation_frequency, w_n, "rad/s"
            ),
            Evidence("combination ω_n + ω_s", None, w_n + w_s, "rad/s"),
            Evidence("combination ω_n − ω_s", None, w_n - w_s, "rad/s"),
        ),
        "does not hold" if abs(w_s - printed) > 0.5 * printed else "holds",
        f"the slow (north-seeking) frequency is {w_s:.3g} rad/s "
        f"(period {2 * math.pi / w_s / 3600:.2f} h), "
        f"not 677 rad/s: the combination frequencies ω_n ± ω_s are {w_n:.7g} ± {w_s:.2g} rad/s",
    )


@dataclass(frozen=True)
class _AxisCheck:
    """The first-order tongues of one axis at :data:`VIBRATION`, with the exact checks."""

    evidence: tuple[Evidence, ...]
    predicted_unstable: tuple[bool, ...]
    exact_unstable: tuple[bool | None, ...]
    opened: frozenset[str]
    closed: frozenset[str]


def _axis_check(sc: Scenario, axis: ExcitationAxis, exact: bool) -> _AxisCheck:
    evidence: list[Evidence] = []
    unstable_pred: list[bool] = []
    unstable_exact: list[bool | None] = []
    opened: set[str] = set()
    closed: set[str] = set()
    va = vibration_analysis(sc, axis)
    for r in va.first_order():
        t = r.tongue(VIBRATION)
        if t is None:
            closed.add(r.label)
            continue
        opened.add(r.label)
        ex = None
        if exact and r.label == "principal 2ω[nutation]":
            ex = floquet_exponent(sc, axis)(t.centre, VIBRATION)
        elif exact and r.label == "principal 2ω[slow]":
            # One excitation period is hours: the slow analysis (the reduced model by default).
            ex = slow_floquet(sc, Excitation(axis, VIBRATION, t.centre)).largest_exponent
        if ex is not None:
            # NaN: the periodic motion was not found, and no exponent decides.
            ex = ex if math.isfinite(ex) else None
            unstable_exact.append(None if ex is None else ex > 0.5 * t.growth_rate)
        unstable_pred.append(t.growth_rate > 0.0)
        evidence.append(
            Evidence(
                f"{axis} {VIBRATION:g} m/s²: growth at the centre of {r.label}",
                t.growth_rate,
                ex,
                "1/s",
            )
        )
        evidence.append(
            Evidence(f"{axis} {VIBRATION:g} m/s²: width of {r.label}", t.width, None, "rad/s")
        )
    return _AxisCheck(
        tuple(evidence),
        tuple(unstable_pred),
        tuple(unstable_exact),
        frozenset(opened),
        frozenset(closed),
    )


@dataclass(frozen=True)
class _CombinationCheck:
    """The sum combination tongue located (:func:`combination_tongue`), or why not.

    ``confirmed`` is True when the Floquet analysis of the converged periodic motions
    finds the tongue, None when undecided (no tongue could be located).
    """

    evidence: tuple[Evidence, ...]
    confirmed: bool | None
    note: str


def _combination_check(sc: Scenario) -> _CombinationCheck:
    # The tongue lies next to the direct resonance, where the forced response moves the
    # modes: it is located about that response and checked by Floquet on converged
    # periodic motions, not at first-order averaging's centre.
    label = "combination (ω[nutation] + ω[slow])"
    head = f"sway {COMBINATION_CHECK:g} m/s²"
    try:
        ct = combination_tongue(sc, "sway", COMBINATION_CHECK)
    except ComputationError as exc:
        r = vibration_analysis(sc, "sway").resonance(label)
        t = r.tongue(COMBINATION_CHECK)
        growth = None if t is None else t.growth_rate
        return _CombinationCheck(
            (Evidence(f"{head}: growth at the centre of {label}", growth, None, "1/s"),),
            None,
            f"the sum combination tongue ({head}) is undecided: {exc}",
        )
    first, located = ct.first_order, ct.floquet
    evidence = (
        Evidence(
            f"{head}: growth at the centre of {label}, averaged about the forced response "
            "against Floquet",
            ct.predicted.growth_rate,
            located.growth_rate,
            "1/s",
        ),
        Evidence(
            f"{head}: centre of {label}, averaged about the forced response against Floquet",
            ct.predicted.centre,
            located.centre,
            "rad/s",
        ),
        Evidence(
            f"{head}: centre of {label}, first-order averaging about the rest point "
            "against Floquet",
            None if first is None else first.centre,
            located.centre,
            "rad/s",
        ),
    )
    confirmed = located.growth_rate > 0.5 * ct.predicted.growth_rate
    where = (
        f"{ct.displacement:.0f} first-order widths above where first-order averaging puts "
        f"it, and within {abs(ct.prediction_error):.2f} of its width of where averaging "
        "about the forced response does"
    )
    return _CombinationCheck(
        evidence,
        confirmed,
        f"{'confirms' if confirmed else 'does not confirm'} the sum combination tongue "
        f"({head}: {located.growth_rate:.3g} 1/s), which lies {where}",
    )


#: The axes of the stability claim, in the order of its evidence.
STABILITY_AXES: tuple[ExcitationAxis, ...] = ("heave", "sway", "surge")


def stability_checks(sc: Scenario, exact: bool, pool: ThreadPoolExecutor) -> Callable[[], Claim]:
    """Start the stability claim's analyses in ``pool`` (one task per axis, and the
    combination check: each integrates its own compiled equations, and heyoka releases
    the interpreter while it integrates, so they run side by side); the returned
    function waits for them and makes the claim."""
    axes = [pool.submit(_axis_check, sc, axis, exact) for axis in STABILITY_AXES]
    combination = pool.submit(_combination_check, sc) if exact else None
    return lambda: _stability(
        [f.result() for f in axes], combination.result() if combination else None, exact
    )


def _stability(
    checks: Sequence[_AxisCheck], combination: _CombinationCheck | None, exact: bool
) -> Claim:
    evidence = [e for c in checks for e in c.evidence]
    unstable_pred = [u for c in checks for u in c.predicted_unstable]
    unstable_exact = [u for c in checks for u in c.exact_unstable]
    opened = set().union(*(c.opened for c in checks))
    closed = set().union(*(c.closed for c in checks))
    if combination is not None:
        evidence.extend(combination.evidence)
    verdict: ClaimVerdict
    if not unstable_exact or combination is None:
        verdict = "holds" if any(unstable_pred) else "does not hold"
        checked = "not checked by the exact Floquet exponent"
    else:
        # An undecided check (no periodic motion, no tongue located) confirms nothing
        # and refutes nothing.
        principal = (
            None if any(u is None for u in unstable_exact) else all(u for u in unstable_exact)
        )
        confirmed = [principal, combination.confirmed]
        verdict = (
            "holds"
            if all(c is True for c in confirmed)
            else "does not hold"
            if all(c is False for c in confirmed)
            else "holds in part"
        )
        checked = (
            "the exact Floquet exponent "
            + {True: "confirms", False: "does not confirm", None: "leaves undecided"}[principal]
            + " the principal tongues (nutation and north-seeking) and "
            + combination.note
        )
    return Claim(
        "conclusion",
        "the base motion can make the gyrocompass lose stability through principal and "
        "combination resonances",
        tuple(evidence),
        verdict,
        f"averaging finds tongues open at 1 m/s² for {', '.join(sorted(opened))}, closed for "
        f"{', '.join(sorted(closed - opened)) or 'none'}; {checked}",
    )


def boundaries_in_paper(sc: Scenario) -> Claim:
    # A symbolic identity, proved when paper/_generated.py is written (SymPy seconds).
    same = generated.EQUATION_24_IS_16
    va = vibration_analysis(sc, "sway")
    t = va.resonance("principal 2ω[nutation]").tongue(VIBRATION)
    assert t is not None
    return Claim(
        "conclusion",
        "the boundaries of dynamic instability were found in the first and second "
        "approximations, by averaging (Bogolyubov's second theorem)",
        (
            Evidence("(24) minus (16), symbolically", 0.0 if same else 1.0, None, ""),
            Evidence(
                f"width of the principal nutation tongue, sway {VIBRATION:g} m/s²",
                t.width,
                None,
                "rad/s",
            ),
        ),
        "does not hold" if same else "holds in part",
        "the paper's (22)–(24) have the constant coefficients of (16): with the harmonic part "
        "of the base motion dropped no boundary can follow from them; the boundaries exist "
        "(averaging of the variational equations with the vibration kept, "
        f"e.g. {t.width:.3g} rad/s wide at 2ω_n), but are not in the paper",
    )
