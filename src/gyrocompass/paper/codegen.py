"""Generate :mod:`gyrocompass.paper._generated`: the terms in which the paper's printed
equations (6), (9)-(11) differ from the derived ones, as numbers.

:func:`gyrocompass.equations.paper.compare_with_paper` finds them symbolically (the
derivation, the decomposition into structures and a numerical second route take SymPy
seconds); the reproduction of the paper needs only their coefficients and sizes at the
example, which do not depend on the scenario.  They are written here once.

Run ``python -m gyrocompass.paper.codegen`` to rewrite the module; the test suite
regenerates it in memory and compares it with the committed file.
"""

from __future__ import annotations

from pathlib import Path

from gyrocompass._files import atomic_write_text
from gyrocompass.equations.paper import compare_with_paper

GENERATED = Path(__file__).with_name("_generated.py")


def generate_source() -> str:
    """The full text of ``_generated.py``."""
    rows = [
        (
            dif.equation,
            dif.term,
            float(dif.printed_coefficient),
            float(dif.derived_coefficient),
            dif.kind,
            dif.size_at_example,
            dif.relative_size,
        )
        for dif in compare_with_paper().differences
    ]
    head = (
        '"""The differences between the printed equations (6), (9)-(11) and the derived '
        "ones,\ngenerated from :func:`gyrocompass.equations.paper.compare_with_paper`.\n\n"
        "Do not edit: run ``python -m gyrocompass.paper.codegen``.  One row per term: the\n"
        "equation, the term, its printed and derived coefficients, the kind of difference,\n"
        "derived - printed at the example (N m) and that over the equation's largest term.\n"
        '"""\n\n'
        "# ruff: noqa\n# fmt: off\n\n"
    )
    body = "".join(f"    {row!r},\n" for row in rows)
    return head + "EQUATION_DIFFERENCES = (\n" + body + ")\n"


def write(path: Path = GENERATED) -> None:
    """Write the generated module atomically."""
    atomic_write_text(path, generate_source())


if __name__ == "__main__":
    write()
    print(f"wrote {GENERATED}")
