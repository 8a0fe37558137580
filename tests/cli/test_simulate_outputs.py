"""``gyrocompass simulate`` and ``paper --report``: limits before the run, output
directories checked, locked and cleaned, write failures that keep the rest."""

from __future__ import annotations

import contextlib
import errno
import json
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from gyrocompass._files import DirectoryLock
from gyrocompass.cli import paper as paper_cmd
from gyrocompass.cli.main import main
from gyrocompass.io import export
from gyrocompass.plots.data import DriftCase
from gyrocompass.solvers import estimate

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "examples" / "paper.toml"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def scenario(tmp_path: Path, old: str, new: str) -> str:
    text = PAPER.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "s.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return str(path)


def one_error_line(err: str) -> str:
    assert err.count("\n") == 1, err
    assert err.startswith("gyrocompass simulate: error: ")
    return err


def test_too_many_samples_are_refused_before_anything(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "o"
    code, stdout, err = run(
        capsys, "simulate", str(PAPER), "--output-step", "1e-9 s", "--out", str(out)
    )
    assert code == 2 and stdout == ""
    assert "--output-step: 1e-09 s over 1 s gives 1,000,000,001 samples (~200 GB of CSV)" in (
        one_error_line(err)
    )
    assert "more than --max-samples 10,000,000" in err
    assert not out.exists()
    # The limit is an option: 101 samples against 100, then 101.
    args = ("simulate", str(PAPER), "--duration", "10 ms", "--out", str(out), "--no-plots")
    assert run(capsys, *args, "--max-samples", "100")[0] == 2
    assert run(capsys, *args, "--max-samples", "101")[0] == 0


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ('spin = "20000 rpm"', 'spin = "1e30 rpm"', "rotor.spin"),
        ('offset = "0.1 mm"', 'offset = "1e300 m"', "pendulum.offset"),
        (
            "coriolis = false",
            'coriolis = false\n[[base.harmonics]]\naxis = "heave"\n'
            'amplitude = "1e30 m/s^2"\nperiod = "1 s"',
            "base.harmonics[0].amplitude",
        ),
        (
            "coriolis = false",
            'coriolis = false\n[damping]\ninner_viscous = "1e30 N*m*s/rad"',
            "damping.inner_viscous",
        ),
        (
            "coriolis = false",
            'coriolis = false\n[damping]\nballistic = "1e-4 N*m/rad"\nballistic_lag = "1e-12 s"',
            "damping.ballistic_lag",
        ),
        (
            "coriolis = false",
            'coriolis = false\n[[base.oscillations]]\naxis = "roll"\namplitude = "5 deg"\n'
            'period = "1e-12 s"',
            "base.oscillations[0].period",
        ),
    ],
    ids=["spin", "offset", "amplitude", "viscous", "fluid-lag", "deck"],
)
def test_absurd_values_are_refused_naming_the_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], old: str, new: str, key: str
) -> None:
    path = scenario(tmp_path, old, new)
    code, _, err = run(capsys, "simulate", path, "--out", str(tmp_path / "o"))
    assert code == 2
    assert f"error: {path}: {key}: the run is estimated to take " in one_error_line(err)
    assert "more than --max-run-time 24 h" in err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("slowdown", [0.05, 20.0])
def test_the_refusal_is_the_same_on_a_fast_and_a_slow_machine(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    slowdown: float,
) -> None:
    """The clock scaled as on a machine 20 times faster or slower: the 1e30 m/s^2 heave
    is refused all the same (on a busy machine it used to be estimated at 17.6 h and
    run for hours), and an hour of the paper's example is judged on the same 32 s at
    the reference speed (1.07e7 Taylor steps of 3 µs) against a limit of 10 s."""
    real = estimate.perf_counter
    origin = real()
    monkeypatch.setattr(estimate, "perf_counter", lambda: origin + (real() - origin) * slowdown)
    heave = scenario(
        tmp_path,
        "coriolis = false",
        'coriolis = false\n[[base.harmonics]]\naxis = "heave"\n'
        'amplitude = "1e30 m/s^2"\nperiod = "1 s"',
    )
    code, _, err = run(capsys, "simulate", heave, "--out", str(tmp_path / "o"))
    assert code == 2
    assert "base.harmonics[0].amplitude: the run is estimated to take " in one_error_line(err)
    assert " years at the reference 3 µs a step" in err
    code, _, err = run(
        capsys, "simulate", str(PAPER), "--duration", "1 h", "--max-run-time", "10 s",
        "--out", str(tmp_path / "o"),
    )  # fmt: skip
    assert code == 2
    assert "error: --duration: the run is estimated to take 3" in one_error_line(err)
    assert "s at the reference 3 µs a step" in err
    assert not (tmp_path / "o").exists()


def test_a_run_too_long_blames_the_duration(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """1e12 s of the paper's example (5.1 Taylor steps a nutation period, so about
    3e15 steps, 280 years at the reference 3 µs a step): nothing wrong with the
    gyrocompass, the duration is refused."""
    code, _, err = run(
        capsys, "simulate", str(PAPER), "--duration", "1e12 s", "--out", str(tmp_path / "o")
    )
    assert code == 2
    assert "error: --duration: the run is estimated to take " in one_error_line(err)
    assert " years at the reference 3 µs a step (nutation at 3.65e+03 rad/s" in err


def test_a_thousand_harmonics_are_refused_before_compiling(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    harmonic = '\n[[base.harmonics]]\naxis = "heave"\namplitude = "0.1 m/s^2"\nperiod = "1 s"'
    path = scenario(tmp_path, "coriolis = false", "coriolis = false" + harmonic * 1000)
    code, _, err = run(capsys, "simulate", path, "--out", str(tmp_path / "o"))
    assert code == 2
    assert f"{path}: base.harmonics: 1000 harmonics would take about " in one_error_line(err)
    assert "--solver dop853" in err


def test_a_directory_in_the_way_is_refused_before_the_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "trajectory.csv").mkdir()
    code, _, err = run(capsys, "simulate", str(PAPER), "--out", str(tmp_path))
    assert code == 2
    assert "--out must not hold a directory named 'trajectory.csv'" in one_error_line(err)
    file = tmp_path / "file"
    file.write_text("x")
    code, _, err = run(capsys, "simulate", str(PAPER), "--out", str(file / "sub"))
    assert code == 2 and "--out must be a directory that can be created" in one_error_line(err)


def test_the_default_directory_is_named_as_such(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "out").write_text("a file where the directory would go")
    code, _, err = run(capsys, "simulate", str(PAPER), "--duration", "1 ms")
    assert code == 2
    assert "error: the default output directory (from the scenario's name; choose one with " in (
        one_error_line(err)
    )


def test_a_long_name_makes_a_short_directory(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    path = scenario(tmp_path, 'name = "paper"', f'name = "{"x" * 10_000}"')
    code, _, err = run(capsys, "simulate", path, "--duration", "1 ms", "--no-plots")
    assert code == 0, err
    assert (tmp_path / "out" / ("x" * 80) / "trajectory.csv").is_file()


def test_a_second_run_into_a_locked_directory_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    with DirectoryLock(tmp_path):  # another run holds the directory
        code, _, err = run(
            capsys, "simulate", str(PAPER), "--duration", "1 ms", "--out", str(tmp_path)
        )
    assert code == 2
    assert "--out is in use by another gyrocompass run (locked by process " in one_error_line(err)
    assert not (tmp_path / "trajectory.csv").exists()
    # Released: the directory takes a run again.
    assert (
        run(
            capsys,
            "simulate",
            str(PAPER),
            "--duration",
            "1 ms",
            "--out",
            str(tmp_path),
            "--no-plots",
        )[0]
        == 0
    )


def test_outputs_of_an_earlier_run_are_removed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ("simulate", str(PAPER), "--duration", "2 ms", "--out", str(tmp_path))
    assert run(capsys, *args)[0] == 0
    assert (tmp_path / "trajectory.png").is_file()
    code, _, err = run(capsys, *args, "--no-plots")
    assert code == 0
    assert not (tmp_path / "trajectory.png").exists()
    assert f"removed trajectory.png of an earlier run from {tmp_path}" in err


def test_a_csv_that_cannot_be_written_stops_the_run_and_keeps_the_summary(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    real = export.CsvStream.__call__

    def full_disk(self: Any, t: Any, states: Any) -> None:
        if self.rows:  # the first chunk fits, the second does not
            raise OSError(errno.ENOSPC, "No space left on device")
        real(self, t, states)

    monkeypatch.setattr(importlib_simulate(), "CHUNK", 100)
    monkeypatch.setattr(export.CsvStream, "__call__", full_disk)
    code, stdout, err = run(
        capsys, "simulate", str(PAPER), "--duration", "0.1 s", "--out", str(tmp_path), "--json",
        "--no-plots",
    )  # fmt: skip
    assert code == 1
    summary = json.loads(stdout)
    assert summary["status"] == "failed"
    assert summary["message"].startswith(
        "stopped: trajectory.csv could not be written (No space left on device)"
    )
    assert summary["t_reached_s"] < 0.1  # stopped at once, not after the whole run
    assert summary["lost"] == [
        "trajectory.csv (No space left on device after t = 0.0099 s; the run was stopped)"
    ]
    assert json.loads((tmp_path / "summary.json").read_text()) == summary
    assert not (tmp_path / "trajectory.csv").exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []
    assert "not written: trajectory.csv" in err


def test_a_plot_that_cannot_be_written_keeps_the_rest(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from gyrocompass import plots

    def read_only(*args: Any, **kwargs: Any) -> Path:
        raise OSError(errno.EROFS, "Read-only file system")

    monkeypatch.setattr(plots, "plot_trajectory", read_only)
    code, stdout, err = run(
        capsys, "simulate", str(PAPER), "--duration", "2 ms", "--out", str(tmp_path), "--json"
    )
    assert code == 1
    summary = json.loads(stdout)
    assert summary["status"] == "completed"
    assert summary["lost"] == ["trajectory.png (Read-only file system)"]
    assert (tmp_path / "trajectory.csv").is_file() and (tmp_path / "summary.json").is_file()
    assert "not written: trajectory.png (Read-only file system)" in err


def importlib_simulate() -> Any:
    import importlib

    return importlib.import_module("gyrocompass.solvers.simulate")


# ------------------------------------------------------------------ paper --report


class _Rows:
    def to_list(self) -> list[dict[str, object]]:
        return []


def _figure(plot: str, name: str, *args: Any) -> Any:
    from gyrocompass.paper import ReportFigure

    return ReportFigure(name, name, plot, args, {})


def _without_analyses(monkeypatch: pytest.MonkeyPatch) -> None:
    """``paper`` with an empty reproduction and no claims: its report machinery alone."""
    import gyrocompass.paper as paper_pkg

    @contextlib.contextmanager
    def no_claims(scenario: Any) -> Iterator[Callable[[Any], list[Any]]]:
        yield lambda rep: []

    monkeypatch.setattr(paper_pkg, "reproduce_paper", lambda scenario: _Rows())
    monkeypatch.setattr(paper_pkg, "started_conclusions", no_claims)


# A figure drawn in no time by the report's drawing process: one drift case.
_NO_FIGURE = _figure("plot_drifts", "drift.png", [DriftCase("case", 1e-3, 1e-5, {})])


def test_report_directory_is_checked_before_the_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    file = tmp_path / "hostname"
    file.write_text("a file, not a directory")
    code = main(["paper", "--report", str(file)])  # would take minutes: refused at once
    err = capsys.readouterr().err
    assert code == 2
    assert err == (
        "gyrocompass paper: error: --report must be a directory that can be created "
        f"(File exists); got {str(file)!r}\n"
    )


@pytest.mark.parametrize("failure", [KeyboardInterrupt, OSError])
def test_a_report_is_written_whole_or_not_at_all(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    failure: type[BaseException],
) -> None:
    import gyrocompass.paper as paper_pkg

    (tmp_path / "report.md").write_text("the previous report")

    def half_written(rep: Any, directory: Path, claims: Any, **figures: Any) -> Any:
        (directory / "report.md").write_text("half of a new report")
        raise failure(errno.ENOSPC, "No space left on device") if failure is OSError else failure

    _without_analyses(monkeypatch)
    monkeypatch.setattr(paper_pkg, "approximation_figures", lambda scenario: ())
    monkeypatch.setattr(paper_pkg, "drift_figure", lambda rep: _NO_FIGURE)
    monkeypatch.setattr(paper_pkg, "write_report", half_written)
    code = main(["paper", "--report", str(tmp_path), "--json"])
    out, err = capsys.readouterr()
    assert (tmp_path / "report.md").read_text() == "the previous report"
    assert sorted(p.name for p in tmp_path.iterdir()) == [".gyrocompass.lock", "report.md"]
    if failure is OSError:
        assert code == 1 and json.loads(out) == {"rows": [], "claims": []}  # still printed
        assert f"could not be written into {tmp_path} (No space left on device)" in err
    else:
        assert code == 130
        assert "interrupted; the report in" in err and "not written" in err


def test_report_files_are_those_written() -> None:
    assert paper_cmd.REPORT_FILES[0] == "report.md"


def test_a_signal_while_writing_lets_the_files_finish(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import signal

    from gyrocompass import plots

    real = plots.plot_trajectory

    def interrupted_plot(*args: Any, **kwargs: Any) -> Path:
        signal.raise_signal(signal.SIGTERM)  # arrives while the plot is being drawn
        return real(*args, **kwargs)

    monkeypatch.setattr(plots, "plot_trajectory", interrupted_plot)
    code, stdout, err = run(
        capsys, "simulate", str(PAPER), "--duration", "2 ms", "--out", str(tmp_path), "--json"
    )
    assert code == 130
    assert json.loads(stdout)["status"] == "completed"
    assert "SIGTERM received while writing the results: finishing that first" in err
    for name in ("trajectory.csv", "trajectory.png", "summary.json"):
        assert (tmp_path / name).is_file()
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL  # put back


def test_ctrl_c_while_starting_is_one_line(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import importlib

    from gyrocompass.cli import main as main_module

    def interrupted(name: str) -> Any:
        raise KeyboardInterrupt

    monkeypatch.setattr(importlib, "import_module", interrupted)
    assert main_module.main(["simulate", str(PAPER)]) == 130
    assert capsys.readouterr().err == "gyrocompass: interrupted\n"


def test_a_figure_that_fails_leaves_the_report_unwritten_and_the_table_printed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # The figures are drawn by a process of their own: one that fails there ends the
    # run with one line and exit status 1, the directory as it was, the rest printed.
    import gyrocompass.paper as paper_pkg

    _without_analyses(monkeypatch)
    monkeypatch.setattr(paper_pkg, "approximation_figures", lambda scenario: (_NO_FIGURE,))
    monkeypatch.setattr(paper_pkg, "drift_figure", lambda rep: _figure("no_such_plot", "x.png"))
    code = main(["paper", "--report", str(tmp_path), "--json"])
    out, err = capsys.readouterr()
    assert code == 1 and json.loads(out) == {"rows": [], "claims": []}
    (line,) = [x for x in err.splitlines() if x]
    assert line.startswith(f"gyrocompass paper: the report could not be written into {tmp_path}")
    assert "no_such_plot: AttributeError" in line
    assert sorted(p.name for p in tmp_path.iterdir()) == [".gyrocompass.lock"]


def test_a_figure_process_that_cannot_start_leaves_the_table_printed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import sys

    _without_analyses(monkeypatch)
    monkeypatch.setattr(sys, "executable", str(tmp_path / "no-python"))
    code = main(["paper", "--report", str(tmp_path / "r"), "--json"])
    out, err = capsys.readouterr()
    assert code == 1 and json.loads(out) == {"rows": [], "claims": []}
    assert "the report could not be written" in err and "cannot start the figure process" in err
