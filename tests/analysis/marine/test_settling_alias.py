"""A swing whose period is near the 30-min reading interval cannot settle a run-up: the
certification judges the whole record between the three readings, and says so."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gyrocompass.analysis.marine.certification import Options, standard
from gyrocompass.analysis.marine.clauses import _run_up, _RunUp
from gyrocompass.analysis.marine.rolling_scan import (
    _failure,
    _RollingRun,
    _spread,
    compass_height,
    rolling_base,
)
from gyrocompass.analysis.marine.settling import settling_time
from small_instruments import at_rest, damped


def test_three_readings_of_a_32_min_swing_alias_into_the_band() -> None:
    # A +-2.4 deg swing of 32 min read every minute: three readings 30 min apart fall
    # within 0.7 deg (the phase moves by 2/32 of a turn between them; 0.18 deg apart at
    # a crest), while the record between them swings by 4.8 deg.
    t = np.arange(0.0, 6 * 3600.0 + 1.0, 60.0)
    x = np.radians(2.4) * np.sin(2 * math.pi * t / (32 * 60.0))
    literal = settling_time(t, x)
    assert literal.settled and literal.time < 2 * 3600.0
    assert not settling_time(t, x, whole_record=True).settled
    # A decaying swing settles under both rules, the whole-record one later.
    decaying = x * np.exp(-t / 3600.0)
    both = settling_time(t, decaying), settling_time(t, decaying, whole_record=True)
    assert both[0].settled and both[1].settled and both[1].time >= both[0].time


def test_the_rolling_run_up_no_longer_settles_on_an_alias() -> None:
    # The small rotor rolled at 6 s (exact model): its north-seeking swing, shortened to
    # about 34 min by the rectified stiffness, aliased with the 30-min readings and
    # "settled" it at 1.35 h while it swung by +-2.4 deg.  Judged on the whole record it
    # settles once the swing has decayed below the band.
    rolling = rolling_base(at_rest(damped()), math.radians(70.0), 6.0)
    run = _run_up(rolling, 6 * 3600.0, math.radians(5.0), None, "auto")
    assert run.settled_at / 3600.0 > 4.0  # the old rule: 1.35 h
    window = (run.t >= run.settled_at - 3600.0) & (run.t <= run.settled_at)
    assert np.ptp(run.error[window]) <= 0.7 + 1e-12  # the record within the 0.7 deg band
    details = run.readings_dict()
    assert len(details["settling_readings"]) == 3 and len(details["readings"]) == 10
    times = [r["time_h"] for r in details["readings"]]
    np.testing.assert_allclose(np.diff(times), 1 / 3, atol=1e-9)  # 20 min apart


def test_the_heights_of_the_compass_give_0_22_m_s2() -> None:
    motion = standard("a821").deck_motion
    # h = 0.22/(sqrt(2) 5 deg nu^2): closed form, four digits as docs/certification.md.
    assert compass_height(motion, 6.0) == pytest.approx(1.6256, abs=1e-4)
    assert compass_height(motion, 15.0) == pytest.approx(10.1598, abs=1e-4)


def test_a_failed_rolling_clause_names_the_reading_and_the_band() -> None:
    readings = np.array([1.8, 2.0, 3.35, 1.9, 1.7, 1.8, 1.9, 2.0, 1.8, 1.9])
    times = 4.8e3 + 1200.0 * np.arange(10)
    run = _RunUp(np.empty(0), np.empty(0), 4.8e3, readings, "averaged", times)
    text = _failure(_RollingRun(run, 6.0, 1.626, "6 s"), 2.19)
    assert text == (
        "at 6 s the ten readings after settling reached 3.35 deg (+3.35 deg at 2 h) "
        "against the 2.19-deg band"
    )


def test_a_range_below_the_printed_digits_is_printed_once() -> None:
    assert (
        _spread((1.78712, 1.78713), "error") == "error 1.79 deg at every period (within 1e-05 deg)"
    )
    assert _spread((0.129, 0.161), "swing") == "swing 0.129 to 0.161 deg"


def test_options_default_to_the_exact_corrector() -> None:
    assert Options().corrector == "exact"
