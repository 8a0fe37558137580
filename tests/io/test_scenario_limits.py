"""Hostile scenario files: each gets one short line, never a traceback or a screenful."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from gyrocompass.io import ScenarioError, load_scenario, parse_scenario
from gyrocompass.io.scenario import MAX_FILE_BYTES

PAPER = (Path(__file__).resolve().parents[2] / "examples" / "paper.toml").read_text("utf-8")


def error(text: str) -> str:
    with pytest.raises(ScenarioError) as info:
        parse_scenario(text, source="f.toml")
    message = str(info.value)
    assert "\n" not in message
    return message


def test_a_huge_file_is_not_read_whole(tmp_path: Path) -> None:
    big = tmp_path / "big.toml"
    big.write_bytes(b"# " + b"x" * MAX_FILE_BYTES)
    with pytest.raises(ScenarioError, match=r"larger than the 1,000,000 bytes"):
        load_scenario(big)
    with pytest.raises(ScenarioError, match=r"^/dev/zero: cannot read the file: not a regular"):
        load_scenario("/dev/zero")  # endless: refused before reading


def test_a_fifo_is_refused_without_waiting_for_a_writer(tmp_path: Path) -> None:
    # Opening a FIFO for reading blocks until a writer comes; nothing ever writes here.
    fifo = tmp_path / "f.toml"
    os.mkfifo(fifo)
    with pytest.raises(ScenarioError) as info:
        load_scenario(fifo)
    assert str(info.value) == (
        f"{fifo}: cannot read the file: not a regular file (a FIFO); give the path of a "
        "scenario file"
    )
    with pytest.raises(ScenarioError, match=r"not a regular file \(a directory\)"):
        load_scenario(tmp_path)


def test_deep_nesting() -> None:
    deep = "x = " + "[" * 5000 + "]" * 5000 + "\n"
    assert error(deep + PAPER) == "f.toml: malformed TOML: arrays or tables nested too deeply"
    # Nested deep enough to be parsed, then quoted: cut at three levels.
    nested = PAPER.replace('name = "paper"', "name = " + "[" * 200 + "]" * 200)
    assert error(nested) == "f.toml: name: expected a string; got [[[[...]]]]"


def test_quoted_values_are_cut() -> None:
    huge = "rotor = [" + ", ".join(["1"] * 200_000) + "]\n" + PAPER.replace("[rotor]", "[rotor2]")
    message = error(huge)
    assert message.startswith(
        "f.toml: rotor: expected a table [rotor]; got [1, 1, 1, 1, 1, 1, ...]"
    )
    assert len(message) < 100
    long_unit = PAPER.replace('spin = "20000 rpm"', 'spin = "' + "9" * 100_000 + ' rpm x"')
    message = error(long_unit)  # refused before the unit parser sees it
    assert message.startswith(
        "f.toml: rotor.spin: expected a quantity of at most 200 characters; got 100,006: '9999"
    )
    assert len(message) < 200
    # A long message of any origin is cut to one readable line.
    assert len(str(ScenarioError("x" * 10_000, key="k"))) == len("k: ") + ScenarioError.MAX_DETAIL


def test_control_characters_in_the_name_are_refused() -> None:
    message = error(PAPER.replace('name = "paper"', 'name = "\\u001b[31mred"'))
    assert message == (
        "f.toml: name: must not contain control characters (such as terminal escapes); "
        "got '\\x1b[31mred'"
    )
    assert "\x1b" not in message  # quoted escaped, never sent to the terminal
