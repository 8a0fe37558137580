"""Write the Sphinx inventories (``objects.inv``) of the outside objects that the
documentation links to: NumPy, SciPy, heyoka, pint, pandas, xarray, matplotlib and the
standard library.

The site is built without a network (the machines that build it reach the package
registries only), so Sphinx cannot download the projects' own inventories; these small
ones hold the objects our pages and docstrings name, each with its address on the
project's site, in the format of Sphinx's inventory version 2.  Run it after adding a
link to a new outside object::

    python3 tools/intersphinx_inventories.py     # writes docs/_intersphinx/*.inv

``tests/test_docs_site.py`` checks that the files are what this script writes.
"""

from __future__ import annotations

import sys
import zlib
from pathlib import Path

OUT = Path(__file__).resolve().parents[1] / "docs" / "_intersphinx"

#: Per project: its name, and its objects as (name, domain:role, page relative to the
#: project's site; a page ending in "#" gets the name as its anchor).
INVENTORIES: dict[str, tuple[str, list[tuple[str, str, str]]]] = {
    "python": (
        "Python",
        [
            *(
                (f"collections.abc.{n}", "py:class", "library/collections.abc.html#")
                for n in ("Callable", "Hashable", "Iterator", "Mapping", "Sequence")
            ),
            ("pathlib.Path", "py:class", "library/pathlib.html#"),
            ("os.replace", "py:function", "library/os.html#"),
            ("threading.Event", "py:class", "library/threading.html#"),
            ("typing.Any", "py:data", "library/typing.html#"),
            ("typing.Literal", "py:data", "library/typing.html#"),
            *((n, "py:class", "library/functions.html#") for n in ("float", "int", "bool")),
            *((n, "py:class", "library/stdtypes.html#") for n in ("str", "dict", "list", "tuple")),
            ("None", "py:data", "library/constants.html#"),
            *(
                (n, "py:exception", "library/exceptions.html#")
                for n in ("ValueError", "OSError", "KeyboardInterrupt", "RuntimeError")
            ),
        ],
    ),
    "numpy": (
        "NumPy",
        [
            ("numpy.ndarray", "py:class", "reference/generated/numpy.ndarray.html"),
            ("numpy.dtype", "py:class", "reference/generated/numpy.dtype.html"),
            *(
                (f"numpy.{n}", "py:class", "reference/arrays.scalars.html#")
                for n in ("float64", "complex128", "int64", "bool")
            ),
            ("numpy.typing.NDArray", "py:class", "reference/typing.html#"),
            ("numpy.typing.ArrayLike", "py:class", "reference/typing.html#"),
            ("numpy.random.Generator", "py:class", "reference/random/generator.html#"),
        ],
    ),
    "scipy": (
        "SciPy",
        [
            (f"scipy.integrate.{n}", "py:" + kind, f"reference/generated/scipy.integrate.{n}.html")
            for n, kind in (("solve_ivp", "function"), ("DOP853", "class"), ("Radau", "class"))
        ]
        + [("scipy.signal.welch", "py:function", "reference/generated/scipy.signal.welch.html")],
    ),
    "heyoka": (
        "heyoka.py",
        [
            (f"heyoka.{n}", "py:class", f"autosummary_generated/heyoka.{n}.html")
            for n in ("taylor_adaptive", "taylor_adaptive_batch")
        ],
    ),
    "pint": (
        "Pint",
        [(f"pint.{n}", "py:class", "api/base.html#") for n in ("UnitRegistry", "Quantity")],
    ),
    "pandas": (
        "pandas",
        [
            ("pandas.DataFrame", "py:class", "reference/api/pandas.DataFrame.html"),
            ("pandas.read_parquet", "py:function", "reference/api/pandas.read_parquet.html"),
        ],
    ),
    "xarray": ("xarray", [("xarray.Dataset", "py:class", "generated/xarray.Dataset.html")]),
    "matplotlib": (
        "Matplotlib",
        [
            (f"matplotlib.{n}", "py:class", f"api/_as_gen/matplotlib.{n}.html")
            for n in ("figure.Figure", "axes.Axes")
        ],
    ),
}


def inventory(project: str, objects: list[tuple[str, str, str]]) -> bytes:
    """The ``objects.inv`` bytes of ``objects``."""
    header = (
        "# Sphinx inventory version 2\n"
        f"# Project: {project}\n"
        "# Version: stable\n"
        "# The remainder of this file is compressed using zlib.\n"
    )
    lines = "".join(
        f"{name} {role} 1 {page + name if page.endswith('#') else page} -\n"
        for name, role, page in sorted(objects)
    )
    return header.encode() + zlib.compress(lines.encode(), 9)


def main() -> int:
    OUT.mkdir(parents=True, exist_ok=True)
    for key, (project, objects) in INVENTORIES.items():
        (OUT / f"{key}.inv").write_bytes(inventory(project, objects))
        print(f"{OUT.name}/{key}.inv: {len(objects)} objects")
    return 0


if __name__ == "__main__":
    sys.exit(main())
