"""The import graph of the package, read from its sources with the standard library.

    python tools/import_graph.py [--package gyrocompass.analysis] [--edges]

Prints the number of modules and lines, the largest modules, the cycles (strongly connected
components of more than one module), the imports made by name through
``importlib.import_module`` (which import-linter does not see), and the imports that run
upward against the ``layers`` contracts of ``pyproject.toml``.  Every import counts,
including those inside functions, since a cycle closed at call time is still a cycle.
"""

from __future__ import annotations

import argparse
import ast
import sys
import tomllib
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ROOT / "src"


def module_name(path: Path) -> str:
    """The dotted name of the module at ``path`` under ``src/``."""
    parts = list(path.relative_to(SOURCES).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def resolve(name: str, modules: set[str]) -> str | None:
    """The longest prefix of ``name`` that is a module of the package."""
    while name and name not in modules:
        name = name.rpartition(".")[0]
    return name or None


def imports(path: Path, name: str, modules: set[str]) -> Iterable[tuple[str, bool]]:
    """The modules of the package that the module ``name`` imports, each with whether it
    is imported by name through ``import_module``."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield from _found(alias.name, modules, False)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, *([base] if base else [])])
            for alias in node.names:
                # ``from package import module`` imports the submodule.
                yield from _found(f"{base}.{alias.name}", modules, False)
        elif (
            isinstance(node, ast.Call)
            and getattr(node.func, "id", getattr(node.func, "attr", None)) == "import_module"
            and node.args
            and isinstance(node.args[0], ast.Constant)
            and isinstance(node.args[0].value, str)
        ):
            yield from _found(node.args[0].value, modules, True)


def _found(name: str, modules: set[str], dynamic: bool) -> Iterable[tuple[str, bool]]:
    target = resolve(name, modules)
    if target is not None:
        yield target, dynamic


def strongly_connected(graph: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's strongly connected components of ``graph`` (iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[list[str]] = []
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            for child in children:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph[child]))))
                    break
                if child in on_stack:
                    low[node] = min(low[node], index[child])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    components.append(sorted(component))
    return components


def layer_of(module: str, layers: list[list[str]]) -> int | None:
    """The index (0 = top) of the layer holding ``module``, if any."""
    for position, layer in enumerate(layers):
        if any(module == entry or module.startswith(entry + ".") for entry in layer):
            return position
    return None


@dataclass(frozen=True)
class Report:
    """The import graph of one package.

    Attributes
    ----------
    lines
        Lines of each module of the package.
    cycles
        The strongly connected components of more than one module, each sorted.
    edges
        The imports inside the package (importer -> imported modules).
    by_name
        The imports made through ``import_module`` (importer, imported).
    upward
        The imports against a ``layers`` contract (contract name, importer, imported).
    """

    lines: dict[str, int]
    cycles: list[list[str]]
    edges: dict[str, set[str]]
    by_name: list[tuple[str, str]]
    upward: list[tuple[str, str, str]]


def report(package: str = "gyrocompass") -> Report:
    """The import graph of ``package`` (a dotted name under ``src/``)."""
    paths = {module_name(p): p for p in sorted(SOURCES.rglob("*.py"))}
    modules = set(paths)
    graph: dict[str, set[str]] = {m: set() for m in modules}
    dynamic: list[tuple[str, str]] = []
    for name, path in paths.items():
        for target, by_name in imports(path, name, modules):
            if target != name:
                graph[name].add(target)
                if by_name:
                    dynamic.append((name, target))

    def inside(module: str) -> bool:
        return module == package or module.startswith(package + ".")

    chosen = sorted(m for m in modules if inside(m))
    lines = {m: len(paths[m].read_text(encoding="utf-8").splitlines()) for m in chosen}
    edges = {m: {t for t in graph[m] if inside(t)} for m in chosen}
    cycles = [c for c in strongly_connected(edges) if len(c) > 1]
    by_name = [(s, t) for s, t in dynamic if inside(s)]

    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    upward: list[tuple[str, str, str]] = []
    for contract in config["tool"]["importlinter"]["contracts"]:
        if contract["type"] != "layers":
            continue
        for container in contract.get("containers", [""]):
            prefix = f"{container}." if container else ""
            layers = [
                [prefix + entry.strip() for entry in layer.split("|")]
                for layer in contract["layers"]
            ]
            for source in chosen:
                for target in sorted(graph[source]):
                    low, high = layer_of(source, layers), layer_of(target, layers)
                    if low is not None and high is not None and high < low:
                        upward.append((contract["name"], source, target))
    return Report(lines, cycles, edges, by_name, upward)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--package", default="gyrocompass", help="subpackage to report on")
    parser.add_argument("--edges", action="store_true", help="list the edges in cycles")
    args = parser.parse_args(argv)
    found = report(args.package)
    lines = found.lines
    print(f"package {args.package}: {len(lines)} modules, {sum(lines.values())} lines")
    print("largest modules:")
    for module in sorted(lines, key=lambda m: -lines[m])[:5]:
        print(f"  {lines[module]:5d}  {module}")
    print(f"cycles (strongly connected components): {len(found.cycles)}")
    for component in found.cycles:
        print(f"  {len(component)} modules: {', '.join(component)}")
        if args.edges:
            for source in component:
                for target in sorted(found.edges[source] & set(component)):
                    print(f"    {source} -> {target}")
    print(f"imports by name (import_module): {len(found.by_name)}")
    for source, target in found.by_name:
        print(f"  {source} -> {target}")
    print(f"upward imports against the layers contracts: {len(found.upward)}")
    for contract_name, source, target in found.upward:
        print(f"  {source} -> {target}  ({contract_name})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
