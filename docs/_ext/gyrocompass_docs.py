"""The site's own Sphinx directives and hooks.

* ``api-package``: the API page of one public package: every public name it owns, each
  documented once, from its numpydoc docstring, under the module that defines it (the
  names it re-exports from elsewhere are a table of links).
* ``cli-help``: every command's ``--help``, as the installed script prints it.
* The paper's equation numbers in docstrings ("eq. (15)", "eqs. (2), (3) and (5)") link
  to the page of the paper's equations.
"""

from __future__ import annotations

import functools
import importlib
import inspect
import os
import pkgutil
import re
import sys
from types import ModuleType
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.util.docutils import SphinxDirective

#: The packages whose public names (``__all__``) make the API reference, in the order of
#: its pages; each object is documented on the page of the deepest of them that holds
#: its defining module.
PACKAGES = (
    "gyrocompass",
    "gyrocompass.model",
    "gyrocompass.equations",
    "gyrocompass.solvers",
    "gyrocompass.analysis",
    "gyrocompass.analysis.steady",
    "gyrocompass.analysis.approximation",
    "gyrocompass.analysis.stability",
    "gyrocompass.analysis.marine",
    "gyrocompass.io",
    "gyrocompass.plots",
    "gyrocompass.sweep",
    "gyrocompass.paper",
)


def public_names(package: str) -> list[str]:
    """The public names of ``package``: its ``__all__`` (without ``__version__``)."""
    module = importlib.import_module(package)
    return [n for n in getattr(module, "__all__", ()) if not n.startswith("__")]


def _defining_module(package: ModuleType, name: str, obj: Any) -> str:
    """The module that defines ``obj``: its ``__module__``, or for a constant the deepest
    loaded module of the project that binds ``name`` to it."""
    module = getattr(obj, "__module__", None)
    if isinstance(module, str) and module.startswith("gyrocompass") and _is_described(obj):
        return module
    lazy = getattr(package, "_LAZY", {}).get(name)  # a lazy package names the module
    if lazy is not None and lazy != package.__name__:
        return _defining_module(importlib.import_module(lazy), name, obj)
    holders = [
        m.__name__
        for m_name, m in list(sys.modules.items())
        if m_name.startswith("gyrocompass") and vars(m).get(name) is obj
    ]
    assigned = re.compile(rf"^{re.escape(name)}\s*[:=]", re.M)  # where it is bound, not imported
    defining = [h for h in holders if assigned.search(_source(h))]
    return min(defining or holders or [package.__name__], key=len)


def _source(module: str) -> str:
    try:
        return inspect.getsource(sys.modules[module])
    except (OSError, TypeError):
        return ""


class PublicObject:
    """One public object: where it is defined and under which name it is documented."""

    def __init__(self, package: str, name: str) -> None:
        module = importlib.import_module(package)
        self.obj = getattr(module, name)
        self.name = name
        self.module = _defining_module(module, name, self.obj)
        qualname = getattr(self.obj, "__qualname__", name) if _is_described(self.obj) else name
        self.target = f"{self.module}.{qualname}"
        self.owner = max((p for p in PACKAGES if _within(self.module, p)), key=len)

    @property
    def directive(self) -> str:
        if isinstance(self.obj, type):
            return "autoexception" if issubclass(self.obj, BaseException) else "autoclass"
        if _is_described(self.obj):
            return "autofunction"
        return "autodata"

    @property
    def role(self) -> str:
        return {"autoclass": "class", "autoexception": "exc", "autofunction": "func"}.get(
            self.directive, "data"
        )


def _skip_data_member(
    app: Sphinx, what: str, name: str, obj: Any, skip: bool, options: Any
) -> bool | None:
    """A class's data (a dataclass's fields, a class constant) is documented by its
    docstring's Attributes section, once; autodoc adds its methods and properties."""
    if what == "class" and not (
        inspect.isroutine(obj) or isinstance(obj, property | type) or inspect.isdatadescriptor(obj)
    ):
        return True
    return None


def _is_described(obj: Any) -> bool:
    """A class or a function (documented by its own name), not a constant or an alias."""
    return isinstance(obj, type) or inspect.isfunction(obj)


def _within(module: str, package: str) -> bool:
    return module == package or module.startswith(package + ".")


@functools.cache
def _objects() -> dict[str, PublicObject]:
    """Every public object of :data:`PACKAGES`, by its documented (target) name."""
    found: dict[str, PublicObject] = {}
    for package in PACKAGES:
        for name in public_names(package):
            item = PublicObject(package, name)
            found.setdefault(item.target, item)
    return found


def _submodules(package: str) -> list[str]:
    """The public modules of a package without ``__all__`` (a package of subjects, each
    module's public names its own)."""
    module = importlib.import_module(package)
    return [
        f"{package}.{info.name}"
        for info in pkgutil.iter_modules(module.__path__)
        if not info.name.startswith("_")
    ]


class ApiPackage(SphinxDirective):
    """``.. api-package:: gyrocompass.model``: the objects the package owns, then a
    table of the names it re-exports from the others.  A package without ``__all__``
    is documented module by module."""

    required_arguments = 1

    def run(self) -> list[nodes.Node]:
        package = self.arguments[0]
        if not hasattr(importlib.import_module(package), "__all__"):
            lines = [f".. automodule:: {package}", "   :no-members:", ""]
            for name in _submodules(package):
                # Each module's own definitions: a name it re-exports is documented once,
                # where it is defined.
                lines += [f".. automodule:: {name}", "   :members:", "   :ignore-module-all:", ""]
            return self.parse_text_to_nodes("\n".join(lines))
        objects = _objects()
        owned = [o for o in objects.values() if o.owner == package]
        listed = [PublicObject(package, n) for n in public_names(package)]
        elsewhere = [o for o in listed if o.owner != package]
        lines: list[str] = [f".. automodule:: {package}", "   :no-members:", ""]
        if elsewhere:
            lines += [
                ".. list-table:: Re-exported here from the packages that define them",
                "   :header-rows: 1",
                "",
                "   * - name",
                "     - defined in",
            ]
            for o in elsewhere:
                lines += [
                    f"   * - :py:{o.role}:`{package}.{o.name} <{o.target}>`",
                    f"     - :py:mod:`{o.owner}`",
                ]
            lines.append("")
        for o in owned:
            lines.append(f".. {o.directive}:: {o.target}")
            if o.directive == "autoclass":
                lines.append("   :members:")
            elif o.directive == "autodata":
                lines.append("   :no-value:")  # the comment above it says what it holds
            lines.append("")
        return self.parse_text_to_nodes("\n".join(lines))


class CliHelp(SphinxDirective):
    """``.. cli-help::``: the ``--help`` of ``gyrocompass`` and of every command."""

    def run(self) -> list[nodes.Node]:
        os.environ["COLUMNS"] = "92"  # argparse wraps to the width of the page
        from gyrocompass.cli.main import COMMANDS, build_parser

        parser = build_parser()
        out: list[nodes.Node] = []
        sections = [("gyrocompass", parser.format_help())]
        for commands in COMMANDS.values():
            for name in commands:
                sections.append((f"gyrocompass {name}", parser.commands[name].format_help()))
        for title, text in sections:
            section = nodes.section(ids=[nodes.make_id(title)])
            section += nodes.title(text=title)
            section += nodes.literal_block(text, text, language="text")
            out.append(section)
        return out


_EQUATIONS = re.compile(r"\b(eqs?\.)\s+((?:\(\d+\)(?:,\s*|\s+and\s+|\s*[–-]\s*)?)+)")
_NUMBER = re.compile(r"\((\d+)\)")


def _link_equations(text: str) -> str:
    """``eq. (15)`` -> ``eq.`` and a link to equation (15) of the paper's page."""

    def numbers(match: re.Match[str]) -> str:
        linked = _NUMBER.sub(lambda m: f":ref:`({m[1]}) <paper-eq-{m[1]}>`", match[2])
        return f"{match[1]} {linked}"

    return _EQUATIONS.sub(numbers, text)


def _process_docstring(
    app: Sphinx, what: str, name: str, obj: Any, options: Any, lines: list[str]
) -> None:
    in_math = False
    for i, line in enumerate(lines):
        stripped = line.strip()
        if stripped.startswith(".. math::"):
            in_math = True
            continue
        if in_math and stripped and not line.startswith(" "):
            in_math = False
        if not in_math and "eq" in line:
            lines[i] = _link_equations(line)


def _aliases() -> dict[str, str]:
    """Each public name (``gyrocompass.simulate``, ``gyrocompass.model.Scenario``) and the
    name under which its object is documented."""
    names: dict[str, str] = {}
    for package in PACKAGES:
        for name in public_names(package):
            names[f"{package}.{name}"] = PublicObject(package, name).target
    return names


def _resolve_alias(app: Sphinx, env: Any, node: Any, contnode: Any) -> Any:
    """A reference to a public name resolves to the object it names, documented under
    its defining module."""
    if node.get("refdomain") != "py":
        return None
    aliases = app.env.gyrocompass_aliases if hasattr(app.env, "gyrocompass_aliases") else None
    if aliases is None:
        aliases = app.env.gyrocompass_aliases = _aliases()  # type: ignore[attr-defined]
    target = node.get("reftarget", "")
    module = node.get("py:module") or ""
    for candidate in (target, f"{module}.{target}" if module else target):
        if candidate in aliases:
            py = env.get_domain("py")
            kind, doc = node["reftype"], node["refdoc"]
            return py.resolve_xref(env, doc, app.builder, kind, aliases[candidate], node, contnode)
    return None


def setup(app: Sphinx) -> dict[str, Any]:
    app.add_directive("api-package", ApiPackage)
    app.add_directive("cli-help", CliHelp)
    app.connect("autodoc-process-docstring", _process_docstring)
    app.connect("missing-reference", _resolve_alias)
    app.connect("autodoc-skip-member", _skip_data_member)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
