"""Generate :mod:`gyrocompass.paper._generated`: the terms in which the paper's printed
equations (6), (9)-(11) differ from the derived ones, as numbers, and the derived and
the printed (22)-(23) term by term, as functions of the parameters.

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
from gyrocompass.analysis.approximation.symbolic.expansion import PARAMETERS
from gyrocompass.equations.codegen import _function
from gyrocompass.equations.paper import compare_with_paper
from gyrocompass.paper.terms import (
    derived_terms,
    equation_24_is_16,
    printed_coefficient_symbols,
    printed_terms,
)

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
    terms = derived_terms()
    keys = "".join(f"    {(eq, side, mon)!r},\n" for eq, side, mon, _ in terms)
    function = _function(
        "second_order_terms",
        PARAMETERS,
        [cf for *_, cf in terms],
        "The derived coefficients of SECOND_ORDER_TERMS; arguments: "
        "analysis.approximation.symbolic.expansion.PARAMETERS.",
    )
    printed = printed_terms()
    printed_keys = "".join(f"    {(eq, side, mon)!r},\n" for eq, side, mon, _ in printed)
    printed_function = _function(
        "printed_second_order_terms",
        (*PARAMETERS, *printed_coefficient_symbols()),
        [cf for *_, cf in printed],
        "The printed coefficients of PRINTED_SECOND_ORDER_TERMS; arguments: "
        "analysis.approximation.symbolic.expansion.PARAMETERS, then the printed A1 ... B3.",
    )
    return (
        head
        + "EQUATION_DIFFERENCES = (\n"
        + body
        + ")\n\n# (24) - (16) simplifies to zero: the second approximation's operator.\n"
        + f"EQUATION_24_IS_16 = {equation_24_is_16()!r}\n"
        + "\n# The derived (22)-(23) term by term: (equation, side, monomial exponents).\n"
        + "SECOND_ORDER_TERMS = (\n"
        + keys
        + ")\n\n\n"
        + function.rstrip("\n")
        + "\n\n\n# The printed (22)-(23) term by term: (equation, side, monomial exponents).\n"
        + "PRINTED_SECOND_ORDER_TERMS = (\n"
        + printed_keys
        + ")\n\n\n"
        + printed_function.rstrip("\n")
        + "\n"
    )


def write(path: Path = GENERATED) -> None:
    """Write the generated module atomically."""
    atomic_write_text(path, generate_source())


if __name__ == "__main__":
    write()
    print(f"wrote {GENERATED}")
