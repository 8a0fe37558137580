"""Text the user wrote (names, keys, file names) is never printed raw: a terminal
escape in it is refused (a name) or shown escaped (a key, a path)."""

from __future__ import annotations

from pathlib import Path

import pytest

from gyrocompass.cli.main import main
from gyrocompass.io import ScenarioError, load_scenario
from sweep_files import PAPER

RED = "\x1b[31m"


def test_a_sweep_name_with_terminal_escapes_is_refused_naming_the_key(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    sweep = tmp_path / "s.toml"
    sweep.write_text(
        f'name = "a\\u001b[31mred"\nscenario = {PAPER!r}\noutputs = ["modes"]\n'
        '[grid]\n"base.course" = ["0 deg"]\n',
        encoding="utf-8",
    )
    assert main(["sweep", str(sweep), "--serial", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err == (
        f"gyrocompass sweep: error: {sweep}: name: must not contain control characters "
        "(such as terminal escapes); got 'a\\x1b[31mred'\n"
    )
    assert not (tmp_path / "out").exists()  # refused before any work


def test_a_key_and_a_file_name_with_escapes_are_shown_escaped(tmp_path: Path) -> None:
    text = Path(PAPER).read_text(encoding="utf-8")
    path = tmp_path / f"x{RED}.toml"
    path.write_text(text.replace("[rotor]", '"\\u001b[31mkey" = 1\n[rotor]'), encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    message = str(info.value)
    assert RED not in message
    assert message == (
        f"{tmp_path}/x\\x1b[31m.toml: earth.\\x1b[31mkey: unknown key '\\x1b[31mkey'; "
        "expected one of: gravity, preset, radius, rate"
    )
