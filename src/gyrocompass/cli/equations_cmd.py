"""``gyrocompass equations``: the derived equations of motion, or their comparison with the
paper's printed eqs. (6) and (9)-(11)."""

from __future__ import annotations

import argparse
from typing import Any

from gyrocompass.cli import _common


def register(subparsers: Any) -> None:
    """Add the ``equations`` command."""
    parser = subparsers.add_parser(
        "equations",
        help="print the derived equations M(q) q'' = F, or compare them with the paper's",
        description=(
            "Print the mass matrix M(q) and the forcing F(q, q', t) of the equations of motion "
            "derived from the kinetic energy and the generalised forces; with "
            "--compare-paper, the term-by-term comparison with the paper's eqs. (6), (9)-(11)."
        ),
    )
    parser.add_argument(
        "--compare-paper",
        action="store_true",
        help="compare with the printed equations (6) and (9)-(11), term by term",
    )
    parser.add_argument("--latex", action="store_true", help="print LaTeX instead of text")
    parser.add_argument("--json", action="store_true", help="print a JSON object on stdout")
    parser.set_defaults(handler=run)


def _equations_dict(eom: Any) -> dict[str, Any]:
    import sympy as sp

    m, f = eom.mass_matrix, eom.forcing
    return {
        "coordinates": ["alpha", "beta"],
        "mass_matrix": [[str(m[i, j]) for j in range(2)] for i in range(2)],
        "forcing": [str(f[i]) for i in range(2)],
        "mass_matrix_latex": sp.latex(m),
        "forcing_latex": [sp.latex(f[i]) for i in range(2)],
    }


def _grouped(expr: Any, groups: list[Any]) -> list[str]:
    """``expr`` as lines ``+ G*( ... )`` per group symbol G, one term per line."""
    import sympy as sp

    lines: list[str] = []
    collected = sp.collect(sp.expand(expr), groups, evaluate=False)
    for key in [*groups, sp.S.One]:
        if key not in collected:
            continue
        terms = sp.Add.make_args(sp.expand(collected[key]))
        head = f"  + {key}*(" if key != 1 else "  + ("
        pad = " " * len(head)
        for i, term in enumerate(terms):
            text = sp.sstr(term)
            if i == 0:
                lines.append(f"{head}{text}")
            else:
                sign, body = ("- ", text[1:]) if text.startswith("-") else ("+ ", text)
                lines.append(f"{pad}{sign}{body}")
        lines[-1] += ")"
    return lines


def equations_text(eom: Any, latex: bool = False) -> str:
    """M(q) and F of the derived equations: text, one term per line, or LaTeX."""
    import sympy as sp

    from gyrocompass.equations import derivation as dv

    groups = [dv.H, dv.Je, dv.ml]
    lines = [
        "Equations of motion M(q) q'' = F(q, q', t), q = (alpha, beta);",
        "w0 = base angular velocity, dw0 its rate, a0 base acceleration (east, north, up),",
        "ml = pendulosity m*l.",
        "",
    ]
    if latex:
        lines += ["M(q) =", sp.latex(eom.mass_matrix), ""]
        for name, expr in zip(("F_alpha", "F_beta"), eom.forcing, strict=True):
            lines += [f"{name} =", sp.latex(sp.collect(expr, groups)), ""]
    else:
        lines += ["M(q) =", sp.pretty(eom.mass_matrix, use_unicode=False), ""]
        for name, expr in zip(("F_alpha", "F_beta"), eom.forcing, strict=True):
            lines += [f"{name} =", *_grouped(expr, groups), ""]
    return "\n".join(lines).rstrip() + "\n"


def comparison_text(pc: Any) -> str:
    """The comparison with the paper as a table, one block per printed equation."""
    lines = [
        "Derived equations (omega0 constant) against the paper's printed ones: coefficient "
        "of each term",
        "(printed residual scaled so that its second-derivative coefficient equals ours).",
        "Sizes in N m for the paper's example, largest over the states:",
    ]
    lines += [f"  - {s.name}" for s in pc.states]
    for eq in pc.equations:
        lines += [
            "",
            f"{eq.equation}  (printed x {eq.normalisation}; numeric check "
            f"{eq.numeric_mismatch:.1e}, |derived - printed| up to "
            f"{eq.numeric_difference:.2g} of the terms at random states)",
            f"  {'term':<52} {'derived':>8} {'printed':>8}  {'verdict':<11} "
            f"{'size N m':>10} {'relative':>9}",
        ]
        differ = {dif.term: dif for dif in eq.differences}
        for term, xd, xp in eq.terms:
            dif = differ.get(term)
            tail = (
                f"  {dif.kind:<11} {dif.size_at_example:>10.3g} {dif.relative_size:>9.2g}"
                if dif
                else "  agrees"
            )
            lines.append(f"  {term:<52} {xd!s:>8} {xp!s:>8}{tail}")
        if "remainder" in differ:
            dif = differ["remainder"]
            lines.append(f"  outside the basis: {dif.expression}")
    return "\n".join(lines) + "\n"


def run(args: argparse.Namespace) -> int:
    """Print the derived equations or the comparison."""
    if args.compare_paper:
        from gyrocompass.equations.paper import compare_with_paper

        pc = compare_with_paper()
        if args.json:
            _common.print_json(pc.to_dict())
        else:
            print(comparison_text(pc), end="")
        return 0

    from gyrocompass.equations import derivation

    eom = derivation.derive()
    if args.json:
        _common.print_json(_equations_dict(eom))
    else:
        print(equations_text(eom, latex=args.latex), end="")
    return 0
