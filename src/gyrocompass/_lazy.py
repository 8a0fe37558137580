"""Package exports imported on first use (PEP 562), so that importing a package loads
only what is asked of it."""

from __future__ import annotations

import sys
from collections.abc import Callable, Mapping
from importlib import import_module
from typing import Any


def lazy_exports(
    package: str, names: Mapping[str, str]
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """The module ``__getattr__`` and ``__dir__`` of ``package``, whose ``names`` (name ->
    the module defining it) are imported on first use and then kept in the package's
    namespace."""
    namespace = vars(sys.modules[package])

    def exported(name: str) -> Any:
        if name in names:
            value = getattr(import_module(names[name]), name)
            namespace[name] = value
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def listed() -> list[str]:
        return sorted([*namespace, *names])

    return exported, listed
