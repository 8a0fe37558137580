"""``gyrocompass seaway``: the Monte Carlo table as JSON with a figure, a motion log, and
one-line errors before any work (the small instrument: short exact runs)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.cli.main import main

SMALL = Path(__file__).parents[2] / "examples" / "certify-small.toml"

SEA = """
lever_arm = ["0 m", "0 m", "10 m"]
speed = "5 m/s"
course = "45 deg"

[base.sea]
spectrum = "jonswap"
hs = "3 m"
tp = "9 s"
heading = "135 deg"
seed = 3
components = 4

[base.sea.rao.roll]
period = "12 s"
damping = 0.1
"""


def _scenario(tmp_path: Path, extra: str) -> Path:
    text = SMALL.read_text(encoding="utf-8")
    head, _, rest = text.partition("[base]\n")
    # The [base] table's own keys first, then the sea's table.
    base_keys, _, tail = rest.partition("\n[")
    path = tmp_path / "small-sea.toml"
    body = head + "[base]\n" + base_keys + "\n" + extra + ("\n[" + tail if tail else "")
    path.write_text(body, encoding="utf-8")
    return path


def test_monte_carlo_json_and_figure(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    png = tmp_path / "seaway.png"
    argv = ["seaway", str(_scenario(tmp_path, SEA)), "--duration", "11 min", "--seeds", "2"]
    argv += ["--courses", "0 45", "--run-in", "1 min", "--json", "--plot", str(png)]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    cells = out["cells"]
    assert [c["course_deg"] for c in cells] == [0.0, 45.0]
    assert all(c["seeds"] == 2 and c["models"] == ["exact"] for c in cells)
    assert all(np.isfinite(c["sine_equivalent_error_deg"]) for c in cells)
    assert out["run"]["run_in_s"] == 60.0
    assert png.stat().st_size > 10_000


def test_motion_log(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    t = np.arange(0.0, 700.0, 0.5)
    rows = np.c_[t, 2.0 * np.sin(2 * np.pi * t / 10.0), np.sin(2 * np.pi * t / 7.0)]
    log = tmp_path / "mru.csv"
    log.write_text(
        "time [s],roll [deg],pitch [deg]\n" + "\n".join(",".join(map(str, r)) for r in rows),
        encoding="utf-8",
    )
    scenario = _scenario(tmp_path, '[base.record]\nfile = "mru.csv"\n')
    assert main(["seaway", str(scenario), "--duration", "11 min"]) == 0
    text = capsys.readouterr().out
    assert "motion log (roll 100.0%, pitch 100.0% of its variance kept)" in text


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--seeds", "0"], "--seeds must be a positive integer"),
        (["--hs", "-1"], "--hs: must be positive"),
        (["--run-in", "-1 min"], "--run-in must not be negative"),
        (["--duration", "5 min"], "--duration must be at least --run-in plus the 10-min"),
        (["--courses", "north"], "--courses must be numbers"),
        (["--seeds", "2000"], "runs, more than 1000"),
    ],
)
def test_bad_options_are_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    argv = ["--duration", "11 min", *argv]  # the last --duration given counts
    assert main(["seaway", str(_scenario(tmp_path, SEA)), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and message in err


def test_no_sea_and_a_bad_log(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["seaway", str(SMALL)]) == 2
    assert "base.sea: the scenario has neither" in capsys.readouterr().err
    assert main(["seaway", str(_scenario(tmp_path, SEA))]) == 2
    assert "simulation.duration must be at least" in capsys.readouterr().err
    log = tmp_path / "mru.csv"
    log.write_text("time [s],roll [deg]\n0,1\n0.5,nan\n1,0\n1.5,1\n", encoding="utf-8")
    assert main(["seaway", str(_scenario(tmp_path, '[base.record]\nfile = "mru.csv"\n'))]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err
    assert "base.record.file" in err and "row 2 (line 3): roll: not a finite number" in err


def test_interrupted_keeps_the_rows_computed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import gyrocompass.analysis.marine.seaway as seaway

    real = seaway.seaway_errors
    calls = []

    def stop_on_the_second(*args: object, **kwargs: object) -> object:
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(seaway, "seaway_errors", stop_on_the_second)
    argv = ["seaway", str(_scenario(tmp_path, SEA)), "--duration", "10 min", "--courses", "0 45"]
    assert main([*argv, "--json"]) == 130
    captured = capsys.readouterr()
    out = json.loads(captured.out)
    assert out["interrupted"] is True and [c["course_deg"] for c in out["cells"]] == [0.0]
    assert captured.err.strip() == "gyrocompass seaway: interrupted"
