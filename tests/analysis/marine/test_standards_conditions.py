"""Each standard's own conditions, read from its text with the clause cited, and the
rolling clause run under the standard's own deck motion."""

from __future__ import annotations

import math

import pytest

from gyrocompass.analysis.marine.certification import STANDARDS, Options, standard
from gyrocompass.analysis.marine.rolling_scan import (
    compass_height,
    deck_oscillations,
    rolling_clause,
)
from small_instruments import at_rest, damped


def test_every_condition_cites_its_source_and_says_if_it_was_read() -> None:
    for std in STANDARDS.values():
        names = {c.name for c in std.conditions}
        assert {"settled", "settle point heading"} <= names
        for c in (*std.conditions, *std.unevaluated, std.deck_motion.condition):
            assert c.note, (std.key, c.name)
            # A condition read in a standard's text names its clause.
            assert c.clause or not c.confirmed, (std.key, c.name)


def test_iso_22090_rolls_as_its_scorsby_table_test_and_holds_its_dynamic_limit() -> None:
    iso = standard("iso22090")
    motion = iso.deck_motion
    # 6.5: roll 5 deg at 15 s and pitch 5 deg at 6 s at once; 5.3.1: 0.22 m/s^2 at most.
    axes = {o.axis: (math.degrees(o.amplitude), o.period) for o in deck_oscillations(motion)}
    assert axes == {"roll": pytest.approx((5.0, 15.0)), "pitch": pytest.approx((5.0, 6.0))}
    assert motion.period_range is None and motion.acceleration == 0.22
    # h sqrt((A nu_r^2)^2 + (A nu_p^2)^2) = 0.22 m/s^2 (closed form).
    nu_r, nu_p = 2 * math.pi / 15.0, 2 * math.pi / 6.0
    expected = 0.22 / (math.radians(5.0) * math.hypot(nu_r**2, nu_p**2))
    assert compass_height(motion) == pytest.approx(expected, rel=1e-12)
    # 5.3.2: dynamic error amplitude below 1.5 deg sec(lat), read in the draft.
    assert (motion.band.value, motion.band.secant, motion.band.clause) == (1.5, True, "5.3.2")
    assert motion.band.confirmed
    # 6.4: any two settle point headings within 0.35 deg sec(lat).
    assert (iso.repeatability.value, iso.repeatability.clause) == (0.35, "6.4")
    unevaluated = {c.name: c for c in iso.unevaluated}
    assert "roll 20 deg at 6 s, pitch 10 deg at 10 s, yaw 5 deg at 15 s" in (
        unevaluated["Scorsby test"].value
    )
    assert unevaluated["Scorsby test"].clause == "6.6"
    assert "0.5 deg up to 10 deg/s" in unevaluated["follow-up error"].value
    assert "1.0 deg sec(lat)" in unevaluated["static error, class B"].value


def test_a821_rolls_in_phase_over_its_period_range() -> None:
    motion = standard("a821").deck_motion
    assert motion.period_range == (6.0, 15.0)
    assert "7.07 deg" in motion.condition.note  # sqrt(2) 5 deg, stated
    assert motion.band.value == 0.75 and "project's reading" in motion.band.note


def test_the_iso_rolling_clause_runs_its_own_motion_and_says_what_failed() -> None:
    # The small rotor on ISO 22090-1's Scorsby motion at 70 deg (exact model, 6 h): roll
    # at 15 s and pitch at 6 s rectify with different accelerations at the compass's
    # 2.27 m, a rolling error of about -28 deg that never settles into the 4.39 deg band.
    result = rolling_clause(at_rest(damped()), standard("iso22090"), Options(), None)
    assert result.verdict == "fail" and not math.isfinite(result.measured)
    assert "roll 5 deg at 15 s, pitch 5 deg at 6 s" in result.conditions
    assert "did not settle" in result.note and "ranged" in result.note
    assert result.band == pytest.approx(1.5 / math.cos(math.radians(70.0)), rel=1e-12)
    run = result.details["runs"][0] if result.details else {}
    assert run["height_m"] == pytest.approx(2.270, abs=1e-3)
    assert "project's reading" in result.conditions
