"""``certify`` and ``gyrocompass certify``: a design that meets the limits passes, one
that does not fails; the report; one clear line for bad input."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from gyrocompass._files import DirectoryLock
from gyrocompass.analysis.marine.certification import (
    STANDARDS,
    Options,
    certify,
    residual_clause,
    standard,
)
from gyrocompass.cli.main import main
from gyrocompass.model import InputError
from gyrocompass.plots.certification import write_report
from small_instruments import at_rest, damped, tuned, untuned

TOML = """
name = "small"
[rotor]
axial_inertia = "1e-3 kg*m^2"
equatorial_inertia = "1e-3 kg*m^2"
spin = "10 rad/s"
mass = "1 kg"
[pendulum]
offset = "{offset}"
[damping]
tilt = "{tilt}"
[base]
latitude = "45 deg"
"""


def _file(tmp_path: Path, offset: str, tilt: str = "0 N*m/rad") -> Path:
    path = tmp_path / "small.toml"
    path.write_text(TOML.format(offset=offset, tilt=tilt), encoding="utf-8")
    return path


# The limits as the standards' texts give them (docs/certification.md's table): value
# (h for the settling clauses, deg otherwise), times sec(latitude) or not, clause, and
# whether the text was read.
LIMITS = {
    "a821": {
        "settling": (6.0, False, "4.1.1", True),
        "settle_point": (0.75, True, "4.1.2", True),
        "settle_rms": (0.25, True, "4.1.2", True),
        "repeatability": (0.25, True, "4.1.3", True),
        "speed_change": (2.0, False, "4.2.3", True),
        "course_change": (3.0, False, "4.2.3", True),
        "residual": (0.25, True, "4.2.3", True),
        "rolling": (6.0, False, "4.2.1", True),
    },
    "a424": {
        "settling": (6.0, False, "3.1", False),
        "settle_point": (0.75, True, "3.2", False),
        "settle_rms": (0.25, True, "3.", False),
        "repeatability": (0.25, True, "3.", False),
        "speed_change": (2.0, False, "3.", False),
        "course_change": (3.0, False, "3.", False),
        "residual": (0.25, True, "3.", False),
        "rolling": (6.0, False, "3.", False),
    },
    "iso22090": {
        "settling": (6.0, False, "5.2", False),
        "settle_point": (0.75, True, "5.2", False),
        "settle_rms": (0.25, True, "5.2", False),
        "repeatability": (0.35, True, "6.4", True),
        "speed_change": (3.0, False, "5.3.3", True),
        "course_change": (4.5, False, "5.3.3", True),
        "residual": (0.35, True, "5.3.3", True),
        "rolling": (6.0, False, "5.3.1", True),
    },
}


def test_every_standard_names_its_sources() -> None:
    assert set(STANDARDS) == set(LIMITS)
    for key, std in STANDARDS.items():
        assert std.key == key
        limits = std.limits()
        assert set(limits) == set(LIMITS[key])
        for name, (value, secant, clause, confirmed) in LIMITS[key].items():
            limit = limits[name]
            scale = 3600.0 if name in ("settling", "rolling") else 1.0
            assert (limit.value, limit.secant) == (value * scale, secant), (key, name)
            assert limit.clause.startswith(clause) and limit.confirmed == confirmed, (key, name)
            # A text that was read says where; one that was not says so.
            assert limit.note.startswith("read in") == confirmed, (key, name, limit.note)
    # The manoeuvres: 70 kn and 20 deg/s, 20 kn and 3 deg/s, 20 kn and 20 deg/s.
    manoeuvres = {
        k: (s.speed * 3600 / 1852, math.degrees(s.turn_rate)) for k, s in STANDARDS.items()
    }
    assert manoeuvres == {
        "a821": (pytest.approx(70.0), pytest.approx(20.0)),
        "a424": (pytest.approx(20.0), pytest.approx(3.0)),
        "iso22090": (pytest.approx(20.0), pytest.approx(20.0)),
    }
    # A.821(19) was read clause by clause; A.424(XI)'s limits were not all confirmed.
    assert STANDARDS["a821"].speed_change.confirmed
    assert not STANDARDS["a424"].residual.confirmed
    assert STANDARDS["a821"].settle_point.at(math.radians(60.0)) == pytest.approx(1.5)


def test_unknown_standard_is_one_line() -> None:
    with pytest.raises(InputError, match="--standard must be one of a424, a821, iso22090"):
        standard("a999")


@pytest.mark.slow
def test_suite_passes_a_tuned_damped_design_and_fails_an_untuned_undamped_one(
    tmp_path: Path,
) -> None:
    # The tuned instrument damped in tilt (ratio 1.25 % of m l g) settles in ~4.4 h at
    # 70 deg and is deflected to its new settle point by a manoeuvre; the untuned,
    # undamped one never settles and swings by most of the speed error's change.
    good = certify(at_rest(damped()), "a821")
    verdicts = {c.key: c.verdict for c in good.clauses}
    assert all(v == "pass" for v in verdicts.values()), verdicts
    # Rolling at 6-15 s is 0.04-0.1 of this rotor's 10 rad/s nutation: outside the
    # averaged model's rule, so auto runs the exact model there and says so.  Judged on
    # the whole record between the three readings (not a 30-min sampling of the 84-min
    # swing, which settled it at 1.35 h), it settles once the swing has decayed and its
    # ten readings stay in the band.
    rolling = next(c for c in good.clauses if c.key == "rolling")
    assert rolling.verdict == "pass" and rolling.model == "exact"
    assert 4.0 < rolling.measured < 6.0
    assert good.passed
    # At rest the fastest rate is the precession's (well inside the rule); a 20 deg/s
    # turn is 0.035 of the nutation (outside it).
    models = {c.key: c.model for c in good.clauses}
    assert models["settling"] == "averaged" and models["course_change"] == "exact"
    assert models["residual"] == "equilibrium"
    settle = next(c for c in good.clauses if c.key == "settling")
    # Settled at 4.43 h (docs/certification.md, both example rotors): readings are a minute
    # apart, so a reading that falls the other way on another processor moves it by
    # 0.017 h; three readings' worth.
    assert settle.measured == pytest.approx(4.43, abs=0.05)
    assert settle.margin == pytest.approx(6.0 - settle.measured)
    bad = certify(at_rest(untuned()), "a821")
    failed = {c.key for c in bad.clauses if c.verdict == "fail"}
    assert {"settling", "speed_change", "course_change"} <= failed
    files = write_report(good, tmp_path / "report")
    text = files.markdown.read_text(encoding="utf-8")
    assert "| settling time (static) | IMO A.821(19) 4.1.1 |" in text
    assert "![settling time (static)](settling.png)" in text
    assert "data:image/png;base64," in files.html.read_text(encoding="utf-8")
    assert {p.name for p in files.figures} >= {"settling.png", "speed_change.png"}


def test_dynamic_clauses_fail_an_untuned_instrument_on_a_fast_craft() -> None:
    # Quick form of the suite's verdicts: the manoeuvre clauses alone (minutes of voyage).
    from gyrocompass.analysis.marine.certification import _dynamic_clauses

    def quiet(_key: str) -> None:
        return None

    std = standard("a821")
    good = {c.key: c for c in _dynamic_clauses(at_rest(tuned()), std, Options(), quiet)}
    bad = {c.key: c for c in _dynamic_clauses(at_rest(untuned()), std, Options(), quiet)}
    for key in ("speed_change", "course_change", "residual"):
        assert good[key].verdict == "pass", (key, good[key].measured)
    assert bad["speed_change"].verdict == "fail"
    assert bad["course_change"].verdict == "fail"
    # An untuned instrument swings by ~3/4 of the 70-kn stop's speed-error change
    # (delta = v/(R w cos 45) = 6.3 deg); a tuned one stays within a fraction of a degree.
    assert bad["speed_change"].measured > 3.0
    assert good["speed_change"].measured < 0.5


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--standard", "a999"], "--standard must be one of a424, a821, iso22090; got 'a999'"),
        (["--run-up-error", "5 kg"], "--run-up-error"),
        (["--run-up-error", "0 deg"], "--run-up-error must satisfy 0 < |error| < 80 deg"),
        (["--latitude", "north"], "--latitude"),
        (["--latitude", "95 deg"], "--latitude must satisfy |latitude| < 89 deg; got 95"),
    ],
)
def test_bad_certify_options_give_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    path = _file(tmp_path, "0.03 mm")
    assert main(["certify", str(path), *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("gyrocompass certify: error: ")
    assert message in err[0]


def test_certify_refuses_a_free_gyroscope(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["certify", str(_file(tmp_path, "0 mm"))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "pendulum.offset > 0" in err[0]


def test_certify_reports_a_bad_damping_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["certify", str(_file(tmp_path, "0.03 mm", "0.1 kg"))]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "damping.tilt" in err[0]


def test_design_command(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _file(tmp_path, "0.01 mm")
    assert main(["design", str(path), "--schuler-latitude", "45deg", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["schuler_period_min"] == pytest.approx(84.4, abs=0.01)
    assert out["offset_m"] == pytest.approx(tuned().offset, rel=1e-9)
    assert main(["design", str(path), "--schuler-latitude", "95 deg"]) == 2
    assert "--schuler-latitude" in capsys.readouterr().err


def test_errors_command_json_and_plot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _file(tmp_path, "0.03 mm")
    png = tmp_path / "speed.png"
    argv = ["errors", str(path), "--latitudes", "0 60", "--speeds", "10 20", "--courses", "0"]
    assert main([*argv, "--json", "--plot", str(png)]) == 0
    rows = json.loads(capsys.readouterr().out)["speed_error"]
    assert len(rows) == 4 and png.stat().st_size > 1000
    # 20 kn north at 60 deg: tan(delta) = v/(R w cos 60), WGS-84 R and w: 2.536 deg.
    r = next(r for r in rows if r["latitude_deg"] > 59.0 and r["speed_kn"] > 19.0)
    v, rw = 20 * 1852 / 3600, 6371008.7714 * 7.292115e-5
    assert r["classical_deg"] == pytest.approx(math.degrees(math.atan(v / (rw * 0.5))), rel=1e-12)
    assert r["exact_deg"] == pytest.approx(r["classical_deg"], abs=0.05)
    assert main([*argv[:2], "--speeds", "ten"]) == 2


@pytest.mark.parametrize(("ratio", "verdict"), [(0.0125, "pass"), (0.03, "fail")])
def test_residual_error_of_damping_in_tilt_grows_with_the_damping(
    ratio: float, verdict: str
) -> None:
    # At 70 kn the Coriolis acceleration 2 w sin(phi) v tilts the apparent vertical by
    # 2 w sin(phi) v / g; damping in tilt turns that tilt into a deviation, which on a
    # Schuler-tuned compass (m l g / H = g / (R w_h)) is the latitude error
    # (c_t/mlg) tan(phi) times 2 v / (R w cos(phi)) = 0.219, and the classical corrector
    # removes none of it.  Measured: 0.2302 of the latitude error at both dampings (linear
    # in c_t), 0.165 deg and 0.396 deg against 0.25 deg sec 45 = 0.354 deg; the 5 % over
    # 0.219 is the speed's change of w_0z/w_h (0.0077 of the latitude error measured
    # without the Coriolis term).
    sc = at_rest(damped(ratio))
    std = standard("a821")
    res = residual_clause(sc, std, math.radians(45.0))
    assert res.verdict == verdict, res.measured
    latitude_error = math.degrees(ratio)  # (c_t/mlg) tan 45 deg, in degrees
    coriolis = 2 * std.speed / (sc.earth.radius * sc.earth.rate * math.cos(math.radians(45.0)))
    assert res.measured / latitude_error == pytest.approx(coriolis, rel=0.08)
    assert res.measured / latitude_error == pytest.approx(0.2302, rel=2e-3)


@pytest.mark.slow
def test_an_interrupted_suite_keeps_the_clauses_done() -> None:
    # Ctrl-C during the speed-change run: simulate() stops and reports it; the run-up
    # clauses before it are kept, and the certification says where it stopped.
    def progress(key: str):  # type: ignore[no-untyped-def]
        def callback(t: float, t_end: float) -> None:
            if key == "speed_change":
                raise KeyboardInterrupt

        return callback

    cert = certify(at_rest(damped()), "a821", progress=progress)
    assert not cert.passed
    assert "interrupted" in cert.stopped and "settling" in cert.stopped
    assert [c.key for c in cert.clauses] == [
        "settling",
        "settle_point",
        "settle_rms",
        "repeatability",
        "rolling",
    ]


MODELS = ("exact", "averaged")


@pytest.mark.slow
def test_averaged_and_exact_models_agree_on_settling_while_rolling() -> None:
    # examples/certify-small.toml's rotor at the same angular momentum (so the same
    # north-seeking motion) spun at 100 rad/s instead of 10: its nutation (100 rad/s) is
    # then 240 times the 15-s roll, inside the averaged model's rule (at most 1/100);
    # at 10 rad/s it is not (0.04), and the two models differ by degrees.
    from gyrocompass.analysis.marine.clauses import _run_up
    from gyrocompass.analysis.marine.rolling_scan import rolling_base
    from gyrocompass.io import load_scenario
    from gyrocompass.solvers.averaged import choose_model

    small = load_scenario(Path(__file__).parents[3] / "examples" / "certify-small.toml")
    rotor = small.instrument.rotor
    rotor = replace(rotor, axial_inertia=1e-4, equatorial_inertia=1e-4, spin_rate=100.0)
    fast = replace(small, instrument=replace(small.instrument, rotor=rotor))
    rolling = rolling_base(fast, math.radians(70.0), 15.0)
    assert choose_model(rolling).valid
    runs = {m: _run_up(rolling, 6 * 3600.0, math.radians(5.0), None, m) for m in MODELS}
    exact, averaged = runs["exact"], runs["averaged"]
    # Settled at the same reading (the record is sampled each minute).
    assert averaged.settled_at == pytest.approx(exact.settled_at, abs=60.0)
    assert exact.settled_at < 6 * 3600.0
    # The settle point (mean of the ten readings) agrees within 1e-3 deg: measured
    # 1.809129 deg exact, 1.809113 deg averaged (2e-5 deg).  The nutation damper of
    # examples/certify-small.toml decays the nutation the roll excites (at 0.25 1/s on
    # this rotor); without it the exact run's nutation grew (tilt damping is
    # circulatory) and the two differed by 0.09 deg.
    assert np.mean(averaged.readings) == pytest.approx(np.mean(exact.readings), abs=1e-3)


def test_the_static_and_manoeuvre_bases_leave_out_the_scenarios_own_motion() -> None:
    # "On a level base at rest": a scenario that rolls (or heaves) is certified as the
    # instrument, its own deck oscillations dropped like its harmonics; the rolling clause
    # puts its own in.
    from gyrocompass.analysis.marine.clauses import _at_rest
    from gyrocompass.analysis.marine.rolling_scan import rolling_base
    from gyrocompass.model import Harmonic, Oscillation

    sc = at_rest(damped())
    moving = replace(
        sc,
        base=replace(
            sc.base,
            speed=5.0,
            harmonics=(Harmonic("heave", 1.0, 8.0),),
            oscillations=(Oscillation("roll", 0.1, 10.0),),
            lever_arm=(0.0, 0.0, 2.0),
        ),
    )
    rest = _at_rest(moving, 1.0).base
    assert (rest.speed, rest.harmonics, rest.oscillations, rest.latitude) == (0.0, (), (), 1.0)
    rolling = rolling_base(moving, 1.0, 6.0).base
    assert [o.axis for o in rolling.oscillations] == ["roll", "pitch"]
    assert rolling.harmonics == ()


def test_rolling_scan_covers_the_range_and_predicts_the_settled_reading() -> None:
    # The rolling clause's conditions (roll and pitch in phase, 5 deg, 0.22 m/s^2, heading
    # 45 deg, 70 deg) on examples/certify-small.toml, every 0.25 s from 6 to 15 s.
    from gyrocompass.analysis.marine.certification import rolling_scan
    from gyrocompass.analysis.marine.rolling import RollingMotion, classical_rolling_error
    from gyrocompass.io import load_scenario

    small = load_scenario(Path(__file__).parents[3] / "examples" / "certify-small.toml")
    phi = math.radians(70.0)
    scan = rolling_scan(small, phi)
    assert scan.periods == tuple(6.0 + 0.25 * i for i in range(37))
    assert scan.worst_period in scan.periods
    # At a fixed acceleration h nu^2 is fixed: the settled error hardly depends on the
    # period (the swing does, 0.15 to 0.18 deg).  No resonance in 6-15 s.  Without
    # viscous damping it is constant to 1e-7 relative (the paper's rotor: 9.8e-8); the
    # nutation damper's torque on the roll-forced gimbal rates adds a period-dependent
    # part, measured 4.9e-6 relative over the range; 1e-5 bounds it.
    err = np.asarray(scan.heading_error)
    np.testing.assert_allclose(err, err[0], rtol=1e-5)
    # The settled reading (the damping's latitude error undone by the rolling, 1.79 deg)
    # stays inside the 2.19-deg settle-point limit, swing included: the clause's failure
    # at 6 s is the north-seeking swing still decaying after the ISO settling time.
    assert 1.7 < err[0] < 1.9
    assert np.all(np.abs(err) + np.asarray(scan.swing) < 0.75 / math.cos(phi))
    # The classical second-order formula, the latitude correction added back: O(A^2) of
    # the sqrt(2) * 5 deg tilt, 1.5 %, measured 1.9 %; 3 % bounds it.
    motion = RollingMotion.with_acceleration(6.0, math.radians(5), math.radians(5), 0.0, 0.22)
    inst = small.instrument
    latitude_error = -inst.damping.tilt / (inst.pendulosity * small.earth.gravity) * math.tan(phi)
    rest = replace(small, base=replace(small.base, latitude=phi))
    from gyrocompass.analysis.steady.equilibrium import equilibrium

    settle = equilibrium(rest).alpha
    classical = classical_rolling_error(rest, motion, math.radians(45.0))
    assert math.degrees(settle + classical - latitude_error) == pytest.approx(err[0], rel=3e-2)


def test_certify_checks_the_report_directory_before_the_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # A file where the report directory should be: refused in one line before the
    # suite's minutes of simulation (it was a traceback after them).
    path = _file(tmp_path, "0.03 mm")
    taken = tmp_path / "hostname"
    taken.write_text("a file, not a directory")
    assert main(["certify", str(path), "--report", str(taken)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("gyrocompass certify: error: --report must be")
    (tmp_path / "busy" / "report.md").mkdir(parents=True)  # a directory in a file's way
    assert main(["certify", str(path), "--report", str(tmp_path / "busy")]) == 2
    assert "must not hold a directory named 'report.md'" in capsys.readouterr().err


def test_certify_prints_its_results_when_the_report_cannot_be_written(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import errno
    from types import SimpleNamespace

    import gyrocompass.analysis.marine.certification as certification
    import gyrocompass.plots.certification as figures

    done = SimpleNamespace(
        stopped=None, passed=True, wall_time=1.0, stability=(), clauses=(),
        to_dict=lambda: {"passed": True},
    )  # fmt: skip

    def full_disk(cert: object, directory: object) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(certification, "certify", lambda *a, **k: done)
    monkeypatch.setattr(figures, "write_report", full_disk)
    path = _file(tmp_path, "0.03 mm")
    code = main(["certify", str(path), "--quick", "--report", str(tmp_path / "r"), "--json"])
    out, err = capsys.readouterr()
    assert code == 1 and json.loads(out) == {"passed": True}
    assert "the report could not be written into" in err and "No space left on device" in err
    DirectoryLock(tmp_path / "r").acquire().release()  # the run let its lock go
