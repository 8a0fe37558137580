"""Schuler tuning where it is undefined (no gravity, no Earth rate, a top-heavy pendulum
kept) is refused in one line saying why; a retrograde Earth tunes as a prograde one."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from gyrocompass import InputError
from gyrocompass.analysis.marine.schuler import schuler_design, undamped_period
from gyrocompass.cli.main import main
from gyrocompass.io import load_scenario

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"
LAT = math.radians(45.0)


@pytest.mark.parametrize(
    ("earth", "keep", "message"),
    [
        ({"rate": 0.0}, "spin", "Schuler tuning needs earth.rate other than 0"),
        ({"rate": 0.0}, "pendulosity", "Schuler tuning needs earth.rate other than 0"),
        ({"gravity": 0.0}, "spin", "Schuler tuning needs earth.gravity > 0"),
        ({"gravity": 0.0}, "pendulosity", "Schuler tuning needs earth.gravity > 0"),
        # The horizontal Earth rate alone (1e10 cos 45 deg rad/s, or 5.2e-5 rad/s under
        # 1e-30 m/s^2 of gravity) is faster than sqrt(g/R): no design reaches T_S.
        ({"rate": 1e10}, "spin", "Schuler tuning needs the Earth's horizontal rate"),
        ({"gravity": 1e-30}, "pendulosity", "Schuler tuning needs the Earth's horizontal rate"),
        # Just below it (9.2e-4 against 1.25e-3 rad/s) the exact period never comes down
        # to T_S for any pendulosity: said so, not a root finder's traceback.
        ({"rate": 1.3e-3}, "spin", "no pendulosity found within a factor"),
    ],
)
def test_no_earth_rate_or_no_gravity_has_no_period_to_tune(
    earth: dict[str, float], keep: str, message: str
) -> None:
    sc = load_scenario(EXAMPLES / "paper.toml")
    with pytest.raises(InputError, match=f"^{message}"):
        schuler_design(sc.instrument, replace(sc.earth, **earth), LAT, keep=keep)  # type: ignore[arg-type]


def test_a_top_heavy_pendulum_kept_is_refused_and_the_cli_says_so_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = (EXAMPLES / "certify-small.toml").read_text(encoding="utf-8")
    top_heavy = tmp_path / "top.toml"
    top_heavy.write_text(text.replace('offset = "3.0', 'offset = "-3.0'), encoding="utf-8")
    argv = ["design", str(top_heavy), "--schuler-latitude", "45deg", "--keep", "pendulosity"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(
        "gyrocompass design: error: keep='pendulosity' needs pendulum.offset > 0: a top-heavy "
        "pendulum has no north-seeking period at any spin"
    )
    assert len(err.splitlines()) == 1
    # Keeping the spin instead chooses a bottom-heavy offset, tuned to Schuler's period
    # (the root is found to 1e-13 in log(ml); the period to 1e-9 relative).
    d = schuler_design(load_scenario(top_heavy).instrument, load_scenario(top_heavy).earth, LAT)
    assert d.offset > 0.0
    period = undamped_period(d.instrument, load_scenario(top_heavy).earth, LAT)
    assert period == pytest.approx(d.schuler_period, rel=1e-9)


def test_a_retrograde_earth_tunes_as_a_prograde_one() -> None:
    sc = load_scenario(EXAMPLES / "paper.toml")
    ahead = schuler_design(sc.instrument, sc.earth, LAT)
    behind = schuler_design(sc.instrument, replace(sc.earth, rate=-sc.earth.rate), LAT)
    # The same root to Brent's tolerance 1e-13 in log(ml) (both found from one bracket).
    assert behind.pendulosity == pytest.approx(ahead.pendulosity, rel=1e-11)
    assert behind.classical_pendulosity == pytest.approx(ahead.classical_pendulosity, rel=1e-15)
