"""Motion logs and RAO tables: a recorded sine is the oscillation, bad files are one line
naming the row; the sea's keys in a scenario file and their round trip."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from gyrocompass.equations.deck import harmonic_parameters
from gyrocompass.io import ScenarioError, load_scenario, parse_scenario
from gyrocompass.io.scenario import scenario_to_toml
from gyrocompass.io.sea_files import read_motion_log, read_rao_table
from gyrocompass.model import Harmonic, Oscillation

EXAMPLES = Path(__file__).parents[2] / "examples"

SCENARIO = """
name = "log"
[rotor]
radius = "3 cm"
height = "2 cm"
mass = "0.46 kg"
spin = "20000 rpm"
[pendulum]
offset = "2.8640188 mm"
[base]
latitude = "45 deg"
[base.record]
file = "{file}"
"""


def _csv(path: Path, header: str, rows: np.ndarray) -> Path:
    lines = [header] + [",".join(repr(float(x)) for x in row) for row in rows]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _sine_log(tmp_path: Path, jitter: float = 0.0) -> Path:
    rng = np.random.default_rng(0)
    t = np.arange(0.0, 600.0, 0.1)  # 60 roll periods, 75 heave periods
    t = t + jitter * rng.uniform(-1.0, 1.0, len(t))
    roll = 3.0 * np.sin(2.0 * math.pi * t / 10.0 + 0.4)
    heave = 0.5 * np.sin(2.0 * math.pi * t / 8.0)
    return _csv(tmp_path / "mru.csv", "time [s],roll [deg],heave [m]", np.c_[t, roll, heave])


def _scenario(tmp_path: Path, file: Path) -> Path:
    path = tmp_path / "log.toml"
    path.write_text(SCENARIO.format(file=file.name), encoding="utf-8")
    return path


def test_a_recorded_sine_is_the_oscillation(tmp_path: Path) -> None:
    scenario = load_scenario(_scenario(tmp_path, _sine_log(tmp_path)))
    (roll,) = scenario.base.oscillations
    assert len(scenario.base.harmonics) == 1
    # Whole periods of a sine sampled exactly: one FFT line, to the rounding of an FFT
    # of 6000 samples (measured 3e-12 rad in the phase).
    assert roll.source == "record"
    assert roll.amplitude == pytest.approx(math.radians(3.0), rel=1e-10)
    assert roll.period == pytest.approx(10.0, rel=1e-10)
    assert roll.phase == pytest.approx(0.4, abs=1e-10)
    by_hand = replace(
        scenario.base,
        record=None,
        oscillations=(Oscillation("roll", math.radians(3.0), 10.0, 0.4),),
        harmonics=(Harmonic("heave", 0.5 * (2 * math.pi / 8.0) ** 2, 8.0, math.pi),),
    )
    # The deck-motion parameters the equations read (a heave displacement becomes its
    # acceleration -w^2 x; the phase pi and -pi are one).
    got, want = harmonic_parameters(scenario.base), harmonic_parameters(by_hand)
    got[2], want[2] = abs(got[2]), abs(want[2])
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-13)
    assert dict(scenario.base.record.kept) == pytest.approx({"roll": 1.0, "heave": 1.0})  # type: ignore[union-attr]


def test_a_jittered_log_is_resampled_smoothly(tmp_path: Path) -> None:
    # An MRU's time stamps jitter by a millisecond at 10 Hz: the cubic spline onto the
    # median step keeps the roll's amplitude to 1e-4 (its error ~ (w dt)^4 and the
    # jitter's phase noise, measured 2e-5).
    log = read_motion_log(str(_sine_log(tmp_path, jitter=1e-3)))
    step = float(log.t[1] - log.t[0])
    assert np.allclose(np.diff(log.t), step)
    assert np.max(np.abs(log.channels["roll"])) == pytest.approx(math.radians(3.0), rel=1e-4)


def test_parquet_log(tmp_path: Path) -> None:
    t = np.arange(0.0, 100.0, 0.5)
    table = pa.table({"time [s]": t, "pitch [rad]": 0.02 * np.sin(2 * math.pi * t / 5.0)})
    pq.write_table(table, tmp_path / "mru.parquet")
    scenario = load_scenario(_scenario(tmp_path, tmp_path / "mru.parquet"))
    (pitch,) = scenario.base.oscillations
    assert pitch.amplitude == pytest.approx(0.02, rel=1e-12)


def _repeat_time(r: np.ndarray) -> None:
    r[5, 0] = r[4, 0]


def _nan(r: np.ndarray) -> None:
    r[5, 1] = np.nan


def _gap(r: np.ndarray) -> None:
    r[7:, 0] += 5.0


def _none(r: np.ndarray) -> None:
    return None


@pytest.mark.parametrize(
    ("header", "edit", "message"),
    [
        ("time [s],roll [deg]", _repeat_time, "row 6 (line 7): time"),
        ("time [s],roll [deg]", _nan, "row 6 (line 7): roll: not a finite"),
        ("time [s],roll [deg]", _gap, "row 8 (line 9): a gap"),
        ("time [s],roll [m]", _none, "column 'roll': unit [m] is not an angle"),
        ("time [s],roll", _none, "column 'roll' has no unit"),
        ("time [h],roll [deg],heel [deg]", _none, "unknown column 'heel'"),
    ],
)
def test_bad_logs_are_one_line_naming_the_row(
    tmp_path: Path, header: str, edit: Callable[[np.ndarray], None], message: str
) -> None:
    rows = np.c_[np.arange(20) * 0.1, np.sin(np.arange(20.0))]
    if header.count(",") == 2:
        rows = np.c_[rows, rows[:, 1]]
    edit(rows)
    log = _csv(tmp_path / "bad.csv", header, rows)
    with pytest.raises(ScenarioError) as err:
        load_scenario(_scenario(tmp_path, log))
    text = str(err.value)
    assert "\n" not in text
    assert message in text
    assert "base.record.file" in text and "bad.csv" in text


def test_rao_table_with_headings_in_the_hydrodynamics_axes(tmp_path: Path) -> None:
    table = read_rao_table(str(EXAMPLES / "seaway-rao.csv"))
    assert set(table.values) == {"roll", "pitch", "heave"}
    assert len(table.headings) == 3
    # capytaine's pitch is bow down: this package's pitch is its negative.
    rows = np.genfromtxt(EXAMPLES / "seaway-rao.csv", delimiter=",", names=True)
    first = rows[rows["heading_deg"] == 180.0][0]  # head seas, the lowest frequency
    pitch = table.values["pitch"][2][0]
    assert abs(pitch) == pytest.approx(math.radians(first["pitch_amplitude_degm"]), rel=1e-12)
    assert math.degrees(math.atan2(-pitch.imag, -pitch.real)) == pytest.approx(
        first["pitch_phase_deg"], abs=1e-9
    )


def test_seaway_scenario_round_trip() -> None:
    scenario = load_scenario(EXAMPLES / "seaway.toml")
    assert scenario.base.sea is not None
    assert len(scenario.base.oscillations) == 3 * scenario.base.sea.components
    assert parse_scenario(scenario_to_toml(scenario)) == scenario


def test_table_scenario_round_trip() -> None:
    scenario = load_scenario(EXAMPLES / "seaway-table.toml")
    assert parse_scenario(scenario_to_toml(scenario)) == scenario
    assert {o.axis for o in scenario.base.oscillations} == {"roll", "pitch"}
    assert {h.axis for h in scenario.base.harmonics} == {"heave"}


def test_sea_key_errors_name_the_key() -> None:
    text = (EXAMPLES / "seaway.toml").read_text(encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"base\.sea\.hs: .*positive"):
        parse_scenario(text.replace('hs = "3 m"', 'hs = "-3 m"'))
    with pytest.raises(ScenarioError, match=r"base\.sea\.rao\.roll\.period"):
        parse_scenario(text.replace('period = "12 s"', 'period = "12 m"'))
    with pytest.raises(ScenarioError, match=r"base\.sea\.height: unknown key"):
        parse_scenario(text.replace('hs = "3 m"', 'hs = "3 m"\nheight = "3 m"'))


def test_blank_lines_at_the_end_are_no_rows(tmp_path: Path) -> None:
    log = _sine_log(tmp_path)
    log.write_text(log.read_text(encoding="utf-8") + "\n\n  \n", encoding="utf-8")
    assert len(read_motion_log(str(log)).t) == 6000


def test_a_whole_float_seed_is_a_seed() -> None:
    text = (EXAMPLES / "seaway.toml").read_text(encoding="utf-8")
    scenario = parse_scenario(text.replace("seed = 1", "seed = 4.0"))
    assert scenario.base.sea is not None and scenario.base.sea.seed == 4
    with pytest.raises(ScenarioError, match=r"base\.sea\.seed: expected an integer; got 4\.5"):
        parse_scenario(text.replace("seed = 1", "seed = 4.5"))
