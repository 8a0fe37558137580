"""The heading the compass gives the bridge: true heading plus the compass error, and
the rate of turn, against the voyage plan and a numerical derivative."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.analysis.marine.bridge import compass_readings
from gyrocompass.io import load_scenario
from gyrocompass.model import Oscillation

VOYAGE = Path(__file__).resolve().parents[3] / "examples" / "voyage.toml"


def _states(t: np.ndarray, alpha: np.ndarray, course: np.ndarray) -> np.ndarray:
    states = np.zeros((len(t), 7))
    states[:, 0], states[:, 6] = alpha, course
    return states


def test_the_compass_reads_the_true_heading_plus_alpha() -> None:
    scenario = load_scenario(VOYAGE)
    t = np.linspace(0.0, 100.0, 11)
    alpha = np.radians(np.linspace(-2.0, 2.0, 11))  # positive west: the card reads high
    course = np.full_like(t, math.radians(359.5))
    r = compass_readings(scenario, t, _states(t, alpha, course))
    expected = np.mod(359.5 + np.degrees(alpha), 360.0)
    np.testing.assert_allclose(np.degrees(r.heading), expected, atol=1e-9)
    np.testing.assert_allclose(np.degrees(r.true_heading), 359.5, atol=1e-9)
    np.testing.assert_allclose(r.compass_error, -alpha)
    assert np.all((r.heading >= 0.0) & (r.heading < 2.0 * math.pi))


def test_the_rate_of_turn_and_the_manoeuvre_follow_the_voyage_plan() -> None:
    scenario = load_scenario(VOYAGE)  # 2 min steady, 30 s turn at 3 deg/s, 1 min, speed-up
    t = np.array([60.0, 130.0, 170.0, 200.0, 250.0])
    r = compass_readings(scenario, t, _states(t, np.zeros(5), np.zeros(5)))
    np.testing.assert_allclose(np.degrees(r.rate_of_turn), [0.0, 3.0, 0.0, 0.0, 0.0], atol=1e-12)
    assert r.manoeuvring.tolist() == [False, True, False, False, True]


def test_the_yaw_oscillation_enters_the_heading_and_its_rate() -> None:
    yaw = Oscillation("yaw", math.radians(4.0), 15.0, 0.3)
    base = replace(load_scenario(VOYAGE).base, legs=(), oscillations=(yaw,))
    scenario = replace(load_scenario(VOYAGE), base=base)
    t = np.linspace(0.0, 30.0, 30001)
    course = np.full_like(t, math.radians(30.0))
    r = compass_readings(scenario, t, _states(t, np.zeros_like(t), course))
    psi = np.unwrap(r.true_heading)
    np.testing.assert_allclose(
        psi, math.radians(30.0) + yaw.amplitude * np.sin(2 * math.pi * t / 15.0 + 0.3), atol=1e-12
    )
    # The rate against a central difference of the heading (error ~ h^2 psi''' / 6).
    central = np.gradient(psi, t)[1:-1]
    np.testing.assert_allclose(r.rate_of_turn[1:-1], central, atol=1e-7)


def test_samples_of_the_wrong_shape_are_refused() -> None:
    scenario = load_scenario(VOYAGE)
    with pytest.raises(ValueError, match="states must be"):
        compass_readings(scenario, np.zeros(3), np.zeros((3, 4)))
