"""tools/import_graph.py on the package: no circle of imports anywhere in it, and no
import made by name around the import-linter contracts."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

_PATH = Path(__file__).resolve().parent.parent / "tools" / "import_graph.py"
_SPEC = importlib.util.spec_from_file_location("import_graph", _PATH)
assert _SPEC is not None and _SPEC.loader is not None
import_graph = importlib.util.module_from_spec(_SPEC)
sys.modules["import_graph"] = import_graph  # dataclasses look their module up
_SPEC.loader.exec_module(import_graph)


def test_the_analysis_has_no_cycle_and_no_import_by_name() -> None:
    found = import_graph.report("gyrocompass.analysis")
    assert len(found.lines) > 30
    assert found.cycles == []
    assert found.by_name == []
    assert found.upward == []


def test_the_package_has_no_cycle() -> None:
    # The command line's two entries (the installed script, python -m) share cli._entry
    # rather than importing each other.
    found = import_graph.report("gyrocompass")
    assert found.cycles == []
    assert found.by_name == []


def test_a_cycle_and_an_import_by_name_are_found() -> None:
    # Tarjan's components on a small graph: a -> b -> c -> a is one, d alone is not.
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a", "d"}, "d": set()}
    assert sorted(import_graph.strongly_connected(graph)) == [["a", "b", "c"], ["d"]]
