"""Fixtures of the sweep tests."""

from __future__ import annotations

from pathlib import Path

import pytest

from sweep_files import GRID


@pytest.fixture
def grid_file(tmp_path: Path) -> Path:
    path = tmp_path / "grid.toml"
    path.write_text(GRID, encoding="utf-8")
    return path
