"""``certify --report``: the report is staged and moved into place whole, replacing an
earlier one entirely; an interrupted or failed write leaves the directory as it was."""

from __future__ import annotations

import errno
import json
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

from full_disk import NO_SPACE, temporaries
from gyrocompass.cli.main import main
from gyrocompass.plots.certification import ReportFiles

ROOT = Path(__file__).resolve().parents[2]
SMALL = ROOT / "examples" / "certify-small.toml"
EARLIER = {"report.md": "old", "report.html": "old", "settling.png": "old", "rolling.png": "old"}


@pytest.fixture
def report(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A report directory holding an earlier instrument's report (a rolling figure this
    one does not draw), and a certification that passes at once."""
    import gyrocompass.analysis.marine.certification as certification
    import gyrocompass.analysis.marine.envelope as envelope

    done = SimpleNamespace(
        stopped=None, passed=True, wall_time=1.0, stability=(), clauses=(),
        to_dict=lambda: {"passed": True},
    )  # fmt: skip
    monkeypatch.setattr(certification, "certify", lambda *a, **k: done)
    monkeypatch.setattr(envelope, "certify_envelope", lambda *a, **k: done)
    directory = tmp_path / "r"
    directory.mkdir()
    for name, text in EARLIER.items():
        (directory / name).write_text(text)
    return directory


def _writer(monkeypatch: pytest.MonkeyPatch, failure: BaseException | None) -> None:
    """A report writer that draws the settling figure, then fails with ``failure`` (an
    interruption, a full disk) or writes the pages."""
    import gyrocompass.plots.certification as figures

    def write_report(cert: Any, directory: Any) -> ReportFiles:
        d = Path(directory)
        (d / "settling.png").write_text("new")
        if failure is not None:
            raise failure
        (d / "report.md").write_text("new")
        (d / "report.html").write_text("new")
        return ReportFiles(d / "report.md", d / "report.html", (d / "settling.png",))

    monkeypatch.setattr(figures, "write_report", write_report)


def _contents(directory: Path) -> dict[str, str]:
    return {p.name: p.read_text() for p in directory.iterdir() if not p.name.startswith(".")}


def test_a_report_replaces_the_earlier_one_whole(
    report: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    _writer(monkeypatch, None)
    assert main(["certify", str(SMALL), "--report", str(report), "--json"]) == 0
    # The earlier instrument's rolling figure is not left beside this report.
    assert _contents(report) == {"report.md": "new", "report.html": "new", "settling.png": "new"}
    assert temporaries(report) == []
    assert "removed rolling.png of an earlier report" in capsys.readouterr().err


def test_an_interrupted_report_leaves_the_directory_as_it_was(
    report: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    _writer(monkeypatch, KeyboardInterrupt())
    assert main(["certify", str(SMALL), "--report", str(report)]) == 130
    assert _contents(report) == EARLIER  # not a new figure beside the old pages
    assert temporaries(report) == []


def test_a_report_on_a_full_disk_leaves_the_directory_as_it_was(
    report: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    _writer(monkeypatch, OSError(errno.ENOSPC, NO_SPACE))
    assert main(["certify", str(SMALL), "--report", str(report), "--json"]) == 1
    out, err = capsys.readouterr()
    assert json.loads(out) == {"passed": True}  # the results are printed all the same
    assert err.splitlines() == [
        f"gyrocompass certify: the report could not be written into {report} ({NO_SPACE}); "
        "the results follow on stdout"
    ]
    assert _contents(report) == EARLIER
    assert temporaries(report) == []  # no temporary figure left on the full disk


def test_a_signal_while_the_report_moves_into_place_waits_for_it(
    report: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import os
    import signal

    import gyrocompass.cli.certify as command

    _writer(monkeypatch, None)
    real = os.replace
    sent = []

    def replace(src: Any, dst: Any) -> None:
        if not sent:  # SIGTERM as the first file moves
            sent.append(True)
            os.kill(os.getpid(), signal.SIGTERM)
        real(src, dst)

    monkeypatch.setattr(command.os, "replace", replace)
    assert main(["certify", str(SMALL), "--report", str(report)]) == 130
    # Every file of the report was moved, none of the earlier one is left beside it.
    assert _contents(report) == {"report.md": "new", "report.html": "new", "settling.png": "new"}
    assert "SIGTERM received while moving the report into place" in capsys.readouterr().err
