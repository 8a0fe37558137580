"""The floquet, settling and certify outputs: each row is one call of the analysis for
the scenario of its point (exact equality), and a scenario an analysis does not apply
to is a row with its error."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Any

import pytest

from gyrocompass.analysis import modes
from gyrocompass.analysis.marine.certification import HOUR, STANDARDS, certify
from gyrocompass.analysis.marine.settling import settle_point, simulated_settling
from gyrocompass.analysis.stability import largest_floquet_exponent
from gyrocompass.io import load_scenario
from gyrocompass.sweep import OUTPUTS, evaluate_point, parse_sweep, read_sweep, sweep
from sweep_files import EXAMPLES, PAPER

SMALL = tomllib.loads((EXAMPLES / "certify-small.toml").read_text(encoding="utf-8"))


def _rows(spec: dict[str, Any], out: Path) -> Any:
    run = sweep(parse_sweep(spec), out, serial=True)
    assert run.status == "completed"
    return read_sweep(out).frame


def test_floquet_rows_are_the_largest_exponent_of_each_point(tmp_path: Path) -> None:
    # Heave of the paper's example at 2 wn (the principal nutation tongue) and at
    # 1.37 wn (stable), through the whole sweep: Parquet and back, bit for bit.
    base = tomllib.loads(Path(PAPER).read_text(encoding="utf-8"))
    base["base"]["harmonics"] = [{"axis": "heave", "amplitude": "5 m/s^2", "period": "1 s"}]
    wn = modes(load_scenario(PAPER)).nutation_angular_frequency
    periods = [f"{2.0 * math.pi / (k * wn)!r} s" for k in (2.0, 1.37)]
    spec = {
        "scenario": base,
        "outputs": ["floquet"],
        "grid": {"base.harmonics[0].period": periods},
    }
    frame = _rows(spec, tmp_path / "out")
    sw = parse_sweep(spec)
    for _, row in frame.iterrows():
        res = largest_floquet_exponent(sw.scenario(int(row["index"])))
        assert row["floquet.largest_exponent"] == res.exponent
        assert row["floquet.error"] == res.error
        assert row["floquet.period"] == res.period
        assert (row["floquet.method"], row["floquet.verdict"]) == (res.method, res.verdict)
        assert row["floquet.stable"] == res.stable
    assert frame["floquet.verdict"].tolist() == ["unstable", "stable"]
    assert frame["error"].isna().all()


def test_a_quiet_base_has_no_floquet_exponent_and_keeps_its_other_outputs(
    tmp_path: Path,
) -> None:
    spec = {"scenario": PAPER, "outputs": ["floquet", "modes.stable"]}
    spec["grid"] = {"base.latitude": ["30 deg", "60 deg"]}
    frame = _rows(spec, tmp_path / "out")
    assert frame["floquet.largest_exponent"].isna().all()
    assert frame["error"].str.startswith("floquet: no periodic excitation").all()
    assert frame["modes.stable"].notna().all()


def _small(**tables: dict[str, Any]) -> dict[str, Any]:
    base = {k: dict(v) if isinstance(v, dict) else v for k, v in SMALL.items()}
    for name, values in tables.items():
        base[name] = {**base.get(name, {}), **values}
    return base


def test_settling_rows_are_the_settle_point_and_the_runs_settling(tmp_path: Path) -> None:
    # The small damped instrument from 5 deg settles in about 4 h; without damping it
    # swings by its 5 deg for ever and never settles within the 6 h run.
    spec = {
        "scenario": _small(initial={"alpha": "5 deg"}, simulation={"duration": "6 h"}),
        "outputs": ["settling"],
        "grid": {"damping.tilt": ["3.736182001375444e-06 N*m/rad", "0 N*m/rad"]},
    }
    frame = _rows(spec, tmp_path / "out")
    sw = parse_sweep(spec)
    for _, row in frame.iterrows():
        sc = sw.scenario(int(row["index"]))
        point, run = settle_point(sc), simulated_settling(sc)
        assert row["settling.time"] == run.settling.time
        assert row["settling.settled"] == run.settling.settled
        assert row["settling.model"] == run.trajectory.model
        for name in ("alpha", "beta", "latitude_error", "decay_rate", "damped_period"):
            assert row[f"settling.{name}"] == getattr(point, name)
        assert row["settling.damping_ratio"] == point.damping_ratio
    damped, undamped = frame.iloc[0], frame.iloc[1]
    assert damped["settling.settled"] and 3 * HOUR < damped["settling.time"] < 5 * HOUR
    assert not undamped["settling.settled"] and undamped["settling.time"] == math.inf
    # Without damping in tilt only the nutation damper of certify-small.toml (viscous
    # damping at the inner gimbal) acts on the slow mode: 1.28e-7 1/s, e-fold in 90 days.
    assert 0.0 < undamped["settling.decay_rate"] < 2e-7


def test_a_run_too_short_to_settle_is_a_row_with_its_error() -> None:
    spec = {"scenario": _small(simulation={"duration": "50 min"}), "outputs": ["settling"]}
    spec["grid"] = {"base.latitude": ["45 deg"]}
    row = evaluate_point(parse_sweep(spec), 0)
    assert row["error"] == (
        "settling: settling needs simulation.duration of at least 1 h "
        "(3 readings 30 min apart); got 3000 s"
    )
    assert row["settling.time"] is None


def test_certify_outputs_have_a_value_margin_and_verdict_per_clause() -> None:
    for key, std in STANDARDS.items():
        out = OUTPUTS[f"certify_{key}"]
        assert out.columns[0].name == "passed"
        for clause, limit in std.limits().items():
            unit = {"h": "s", "deg": "rad"}[limit.unit]
            assert out.column(f"{clause}_value").unit == unit
            assert out.column(f"{clause}_margin").unit == unit
            assert out.column(f"{clause}_pass").dtype == "bool"
        # Every column named once, in the clauses' order: no clause left out or doubled.
        names = [c.name for c in out.columns]
        clauses = ["settling", "settle_point", "settle_rms", "repeatability", "speed_change"]
        clauses += ["course_change", "residual", "rolling"]
        assert list(std.limits()) == clauses
        expected = [f"{c}_{part}" for c in clauses for part in ("value", "margin", "pass")]
        assert names == ["passed", *expected]


def test_certify_of_a_free_gyroscope_is_a_row_with_its_error() -> None:
    spec = {"scenario": _small(), "outputs": ["certify_a821"]}
    spec["grid"] = {"pendulum.offset": ["0 m"]}
    row = evaluate_point(parse_sweep(spec), 0)
    assert str(row["error"]).startswith("certify_a821: certify needs a pendulous instrument")
    assert row["certify_a821.passed"] is None


@pytest.mark.slow
def test_certify_rows_are_the_suite_of_the_point(tmp_path: Path) -> None:
    # examples/certify-small.toml's instrument with the same angular momentum at 3 rad/s
    # (the same north-seeking motion, a slower nutation, so that the exact rolling runs
    # take half the time): the whole A.821(19) suite in a sweep and directly; and the
    # settling output of the static clause's own run-up (at rest at 70 deg from 5 deg,
    # 6 h), which the suite integrates an hour at a time: the same settling time, to the
    # one-minute reading step.
    inertia = f"{1e-2 / 3.0!r} kg*m^2"
    spec = {
        "scenario": _small(
            rotor={"axial_inertia": inertia, "equatorial_inertia": inertia, "spin": "3 rad/s"},
            base={"latitude": "70 deg"},
            initial={"alpha": "5 deg"},
            simulation={"duration": "6 h"},
        ),
        "outputs": ["certify_a821", "settling.time"],
        "grid": {"base.course": ["0 deg"]},
    }
    row = _rows(spec, tmp_path / "out").iloc[0]
    cert = certify(parse_sweep(spec).scenario(0), "a821")
    assert row["certify_a821.passed"] == cert.passed
    for c in cert.clauses:
        assert row[f"certify_a821.{c.key}_value"] == (
            c.measured * HOUR if c.unit == "h" else math.radians(c.measured)
        )
        assert row[f"certify_a821.{c.key}_margin"] == (
            c.margin * HOUR if c.unit == "h" else math.radians(c.margin)
        )
        assert row[f"certify_a821.{c.key}_pass"] == (c.verdict == "pass")
    settling = next(c for c in cert.clauses if c.key == "settling")
    assert abs(row["settling.time"] - settling.measured * HOUR) <= 60.0
