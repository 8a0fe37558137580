"""The documentation site's sources: the pages' Python examples run as doctests (so a
page cannot go stale), the cross-link inventories are what their script writes, the API
pages cover every public package, and the citation files agree with the project."""

from __future__ import annotations

import doctest
import importlib.util
import re
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _load(path: Path, name: str) -> object:
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


PAGES_WITH_EXAMPLES = sorted(p.name for p in DOCS.glob("*.md") if ">>> " in p.read_text("utf-8"))


def test_some_pages_have_python_examples() -> None:
    assert "choosing-a-model.md" in PAGES_WITH_EXAMPLES


@pytest.mark.parametrize("page", PAGES_WITH_EXAMPLES)
def test_the_python_examples_of_a_page_run_as_written(
    page: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(ROOT)  # the pages name the example files from the repository's root
    result = doctest.testfile(
        str(DOCS / page),
        module_relative=False,
        optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE,
        raise_on_error=False,
        verbose=False,
    )
    assert result.attempted > 0
    assert result.failed == 0, f"{page}: {result.failed} of {result.attempted} examples failed"


def test_the_inventories_are_what_their_script_writes() -> None:
    tool = _load(ROOT / "tools" / "intersphinx_inventories.py", "intersphinx_inventories")
    for key, (project, objects) in tool.INVENTORIES.items():  # type: ignore[attr-defined]
        written = (DOCS / "_intersphinx" / f"{key}.inv").read_bytes()
        assert written == tool.inventory(project, objects), key  # type: ignore[attr-defined]


def test_an_inventory_reads_back_with_sphinx() -> None:
    from sphinx.util.inventory import InventoryFile

    with open(DOCS / "_intersphinx" / "numpy.inv", "rb") as f:
        inv = InventoryFile.load(f, "https://numpy.org/doc/stable/", lambda base, uri: base + uri)
    item = inv["py:class"]["numpy.ndarray"]
    assert item.uri == "https://numpy.org/doc/stable/reference/generated/numpy.ndarray.html"
    assert inv["py:class"]["numpy.float64"].uri.endswith("arrays.scalars.html#numpy.float64")


def test_every_public_package_has_its_api_page() -> None:
    ext = _load(DOCS / "_ext" / "gyrocompass_docs.py", "gyrocompass_docs")
    index = (DOCS / "api" / "index.md").read_text("utf-8")
    for package in ext.PACKAGES:  # type: ignore[attr-defined]
        page = DOCS / "api" / f"{package}.rst"
        assert f".. api-package:: {package}" in page.read_text("utf-8")
        assert f"\n{package}\n" in index
    # Every subpackage users import (one holding an __init__ and public modules) is listed.
    packages = {
        ".".join(p.parent.relative_to(ROOT / "src").parts)
        for p in (ROOT / "src" / "gyrocompass").rglob("__init__.py")
    }
    inner = {"gyrocompass.cli", "gyrocompass.analysis.approximation.symbolic"}
    assert packages - inner == set(ext.PACKAGES)  # type: ignore[attr-defined]


def test_every_public_object_is_documented_once() -> None:
    ext = _load(DOCS / "_ext" / "gyrocompass_docs.py", "gyrocompass_docs")
    objects = ext._objects()  # type: ignore[attr-defined]
    assert "gyrocompass.solvers.simulate.simulate" in objects
    assert objects["gyrocompass.model.scenario.Scenario"].owner == "gyrocompass.model"
    # A constant is documented where it is assigned, not where it is imported.
    assert objects["gyrocompass.solvers.model_choice.MODELS"].owner == "gyrocompass.solvers"
    aliases = ext._aliases()  # type: ignore[attr-defined]
    assert aliases["gyrocompass.simulate"] == "gyrocompass.solvers.simulate.simulate"
    assert aliases["gyrocompass.Scenario"] == "gyrocompass.model.scenario.Scenario"


@pytest.mark.parametrize(
    ("text", "linked"),
    [
        ("from eq. (1), the rate", "from eq. :ref:`(1) <paper-eq-1>`, the rate"),
        (
            "eqs. (2), (3) and (5)",
            "eqs. :ref:`(2) <paper-eq-2>`, :ref:`(3) <paper-eq-3>` and :ref:`(5) <paper-eq-5>`",
        ),
        ("(15)–(17)", "(15)–(17)"),  # no "eq.": left as it stands
    ],
)
def test_equation_numbers_link_to_the_paper_page(text: str, linked: str) -> None:
    ext = _load(DOCS / "_ext" / "gyrocompass_docs.py", "gyrocompass_docs")
    assert ext._link_equations(text) == linked  # type: ignore[attr-defined]
    page = (DOCS / "paper-equations.md").read_text("utf-8")
    for number in re.findall(r"paper-eq-(\d+)", linked):
        assert f"(paper-eq-{number})=" in page


def test_the_citation_file_names_the_version_and_the_paper() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))["project"]
    citation = (ROOT / "CITATION.cff").read_text("utf-8")
    assert f'version: "{project["version"]}"' in citation
    assert f"license: {project['license']}" in citation
    assert "Deviation of a gyrocompass rotor on a moving base" in citation
