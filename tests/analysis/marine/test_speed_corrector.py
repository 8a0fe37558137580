"""The speed corrector: the manufacturers' sine form against a printed table, the tangent
form beside it, and the residual clause's verdict, which depends on the corrector."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.analysis.marine.certification import Options, residual_clause, standard
from gyrocompass.analysis.marine.settling import (
    CORRECTOR_FORMULAS,
    CORRECTORS,
    speed_correction,
)
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario
from gyrocompass.model import Earth, InputError

KNOT = 1852.0 / 3600.0
EXAMPLES = Path(__file__).resolve().parents[3] / "examples"
EARTH = Earth.preset("wgs84")
SPEEDS_KN = np.arange(5.0, 55.0, 5.0)

# The north speed error of an uncorrected gyrocompass as C. Plath's NAVIGAT X MK 1 Mod. 10
# / SR-180 MK 1 Mod. 10 operator manual prints it (page A-07: "the correction which must
# be applied to the gyrocompass heading in order to obtain true heading"), deg, at
# 5, 10, ..., 50 kn, keyed by (latitude, compass heading).  The row at 81 deg, 30 deg is
# left out: three of its entries (5.7, 7.0 and 16.6 at 20, 25 and 45 kn) break the row's
# own progression by 1.3-1.8 deg (misprints), the other seven agree.
PRINTED = {
    (81, 0): [2.0, 4.1, 6.1, 8.1, 10.2, 12.2, 14.3, 16.4, 18.6, 20.7],
    (81, 45): [1.4, 2.9, 4.3, 5.7, 7.2, 8.6, 10.1, 11.5, 13.0, 14.5],
    (81, 60): [1.0, 2.0, 3.0, 4.1, 5.1, 6.1, 7.1, 8.1, 9.2, 10.2],
    (81, 70): [0.7, 1.4, 2.1, 2.8, 3.5, 4.2, 4.9, 5.6, 6.2, 6.9],
    (81, 80): [0.4, 0.7, 1.1, 1.4, 1.8, 2.1, 2.5, 2.8, 3.2, 3.5],
    (82, 0): [2.3, 4.6, 6.8, 9.1, 11.5, 13.8, 16.2, 18.5, 21.0, 23.4],
    (82, 30): [2.0, 3.9, 5.9, 7.9, 9.9, 11.9, 13.9, 16.0, 18.0, 20.1],
    (82, 45): [1.6, 3.2, 4.8, 6.5, 8.1, 9.7, 11.3, 13.0, 14.7, 16.3],
    (83, 0): [2.6, 5.2, 7.8, 10.5, 13.1, 15.8, 18.5, 21.3, 24.1, 27.0],
    (84, 0): [3.0, 6.1, 9.1, 12.2, 15.3, 18.5, 21.7, 25.0, 28.4, 31.9],
}


@pytest.mark.parametrize(("latitude", "heading"), sorted(PRINTED))
def test_the_manufacturer_corrector_reproduces_the_printed_table(
    latitude: int, heading: int
) -> None:
    delta = speed_correction(
        SPEEDS_KN * KNOT, math.radians(heading), math.radians(latitude), EARTH, "manufacturer"
    )
    # The table is printed to 0.1 deg: 0.05 of rounding, and the manual's Earth radius and
    # rate are not stated (a radius 0.1 % off moves 31.9 deg by 0.03 deg).
    np.testing.assert_allclose(np.degrees(delta), PRINTED[latitude, heading], atol=0.1)


def test_the_tangent_form_differs_from_the_table_read_at_the_true_course() -> None:
    lat = math.radians(81.0)
    tangent = speed_correction(50 * KNOT, 0.0, lat, EARTH, "exact")
    # 19.49 deg against the table's 20.7 at heading 0 (2 decimals of a closed form).
    assert math.degrees(float(tangent)) == pytest.approx(19.49, abs=0.01)
    course = math.radians(30.0)
    sine = speed_correction(50 * KNOT, course, lat, EARTH, "manufacturer-course")
    tangent = speed_correction(50 * KNOT, course, lat, EARTH, "exact")
    assert math.degrees(float(sine - tangent)) == pytest.approx(3.25, abs=0.01)


def test_the_sine_at_the_compass_heading_is_the_tangent_at_the_course() -> None:
    # R W cos(phi) sin(d) = v cos(K + d) is the tangent form rearranged: read at the
    # heading of a compass that shows the speed error, the table is exact.
    rng = np.random.default_rng(3)
    v = rng.uniform(0.0, 40.0, 50)
    k = rng.uniform(0.0, 2 * math.pi, 50)
    phi = rng.uniform(-1.3, 1.3, 50)
    tangent = speed_correction(v, k, phi, EARTH, "exact")
    sine = speed_correction(v, k, phi, EARTH, "manufacturer", alpha=tangent)
    np.testing.assert_allclose(sine, tangent, atol=1e-12)  # closed forms, rounding only
    assert np.all(speed_correction(v, k, phi, EARTH, "none") == 0.0)


@pytest.mark.parametrize(
    ("corrector", "measured", "verdict"),
    [
        ("exact", 0.1644, "pass"),
        ("manufacturer", 0.0876, "pass"),
        ("manufacturer-course", 0.4609, "fail"),
        ("none", 6.2553, "fail"),
    ],
)
def test_the_corrector_sets_the_residual_verdict_at_45_deg_and_70_kn(
    corrector: str, measured: float, verdict: str
) -> None:
    # The residual after correction, A.821(19) 4.2.3: limit 0.25 sec(45 deg) = 0.354 deg.
    scenario = load_scenario(EXAMPLES / "certify.toml")
    result = residual_clause(scenario, standard("a821"), math.radians(45.0), corrector)
    # Values from the exact equilibrium (a root finder): 4 decimals, 1e-4 deg.
    assert result.measured == pytest.approx(measured, abs=1e-4)
    assert result.limit == pytest.approx(0.25 * math.sqrt(2.0), rel=1e-12)
    assert result.verdict == verdict
    assert CORRECTOR_FORMULAS[corrector] in result.conditions  # the corrector is stated


def test_a_bad_corrector_is_one_line_naming_the_option(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert set(CORRECTORS) == {"exact", "manufacturer", "manufacturer-course", "none"}
    with pytest.raises(InputError, match="--corrector must be one of"):
        Options(corrector="sine")  # type: ignore[arg-type]
    code = main(["certify", str(EXAMPLES / "certify.toml"), "--corrector", "sine"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "--corrector" in err and "'sine'" in err
