"""Physically valid limits are accepted: a free gyro (no pendulosity), a top-heavy rotor.

Each is checked against its analytic limit, not against a stored number.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from gyrocompass import modes
from gyrocompass.analysis.steady.linearise import Conditions
from gyrocompass.cli.main import main
from paper_variants import scenario

PAPER = Path(__file__).resolve().parents[3] / "examples" / "paper.toml"


def _free() -> tuple[object, Conditions]:
    sc = scenario(offset=0.0)
    free = replace(sc, earth=replace(sc.earth, gravity=0.0))
    return free, Conditions.of(free)


def test_a_free_gyro_rests_along_the_base_rate_and_circles_it_at_that_rate() -> None:
    # No moment acts: the axis keeps its direction in inertial space, so the only steady
    # position in the base frame is along the frame's rate omega_0, and a small tilt from
    # it turns about omega_0 at |omega_0| (seen from the base).  Rounding of the root
    # finder and the eigenvalues: ~1e-13; the J_e corrections vanish for this motion.
    free, cond = _free()
    mo = modes(free)  # type: ignore[arg-type]
    eq = mo.equilibrium
    norm = math.hypot(*cond.rates)
    axis = (
        -math.sin(eq.alpha) * math.cos(eq.beta),
        math.cos(eq.alpha) * math.cos(eq.beta),
        math.sin(eq.beta),
    )
    for u, w in zip(axis, cond.rates, strict=True):
        assert u == pytest.approx(w / norm, abs=1e-12)
    assert mo.slow_angular_frequency == pytest.approx(norm, rel=1e-10)
    assert mo.stable


def test_zero_pendulum_mass_is_a_zero_offset() -> None:
    free, _ = _free()
    massless = replace(free, instrument=replace(free.instrument, offset=1e-4, pendulum_mass=0.0))  # type: ignore[attr-defined]
    # The same state matrix, through LAPACK: equal to rounding of the nutation's scale.
    a, b = modes(massless).eigenvalues, modes(free).eigenvalues  # type: ignore[arg-type]
    scale = max(abs(z) for z in b)
    assert max(abs(x - y) for x, y in zip(a, b, strict=True)) <= 1e-13 * scale


def test_a_top_heavy_rotor_has_an_unstable_steady_position() -> None:
    # The pendulum's moment changes sign: the slow pair becomes real, +-r with
    # r^2 = omega_h (|m l| g - H omega_h)/H against omega_s^2 = omega_h (m l g +
    # H omega_h)/H for the bottom-heavy instrument (leading order in omega_0z/omega_h and
    # J_e omega/H, here ~1e-3 of the ratio).
    sc = scenario()
    top = scenario(offset=-sc.instrument.offset)
    normal, heavy = modes(sc), modes(top)
    assert not heavy.stable and normal.stable
    assert heavy.slow_angular_frequency == 0.0  # no oscillation: the slow pair is real
    assert abs(heavy.equilibrium.beta) < math.radians(10.0)
    cond = Conditions.of(sc)
    wh = math.hypot(cond.rates[0], cond.rates[1])
    mlg, hw = cond.ml * cond.g, cond.h * wh
    expected = math.sqrt((mlg - hw) / (mlg + hw))
    assert heavy.slow_growth / normal.slow_angular_frequency == pytest.approx(expected, rel=2e-3)


def test_equilibrium_and_modes_do_not_read_the_simulation_table(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = PAPER.read_text(encoding="utf-8").replace('duration = "1 s"', 'duration = "-1 s"')
    path = tmp_path / "bad_simulation.toml"
    path.write_text(text, encoding="utf-8")
    assert main(["equilibrium", str(path)]) == 0
    assert main(["modes", str(path)]) == 0
    assert main(["simulate", str(path), "--out", str(tmp_path)]) == 2  # it does integrate
    assert "simulation.duration" in capsys.readouterr().err
