"""Generate :mod:`gyrocompass.analysis.approximation._generated` from the symbolic side of the
method.

The successive approximations need, for each scenario, numbers of expressions that do
not depend on the scenario: the expansion of the equations of motion (:math:`r_0, M_0,
C, K` and the Hessians of :math:`N_2`), the coefficients and determinants of (16) and
(17), the means over the spun-up nutation behind the paper's averaging rule, the
paper's printed formulas, and the Jacobian of the equations of motion in the state and
the base quantities that the vibration averaging differentiates once more.  Deriving them
takes SymPy seconds in every process; they are written here once, as plain functions
(common subexpressions shared, by the printer of :mod:`gyrocompass.equations.codegen`),
and evaluated through :mod:`gyrocompass.analysis.approximation._kernels`.

Run ``python -m gyrocompass.analysis.approximation.symbolic.codegen`` to rewrite the module; the
test suite
regenerates it in memory and compares it with the committed file, and evaluates both
routes (generated and lambdified) at random points.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import fields
from pathlib import Path
from typing import Any

import sympy as sp

from gyrocompass._files import atomic_write_text
from gyrocompass.analysis.approximation import _kernels
from gyrocompass.analysis.approximation._kernels import Kernels
from gyrocompass.analysis.approximation.first_order import COEFFICIENT_NAMES
from gyrocompass.analysis.approximation.symbolic import expansion as ex
from gyrocompass.analysis.approximation.symbolic import printed_expressions as pe
from gyrocompass.equations import _generated as eq_generated
from gyrocompass.equations import derivation as dv
from gyrocompass.equations.codegen import _function, _structured_function

GENERATED = Path(__file__).parent.parent / "_generated.py"

Spec = tuple[tuple[sp.Symbol, ...], list[sp.Expr], str]


def _coefficients(poly: sp.Expr) -> list[sp.Expr]:
    """The five coefficients of a quartic in
    :data:`~gyrocompass.analysis.approximation.symbolic.expansion.lam`,
    highest power first."""
    cs = sp.Poly(sp.expand(poly), ex.lam).all_coeffs()
    return [sp.Integer(0)] * (5 - len(cs)) + cs


def specifications() -> dict[str, Spec]:
    """For each evaluator of :class:`~gyrocompass.analysis.approximation._kernels.Kernels`: its
    arguments, its outputs (flat, matrices row by row) and a line of documentation."""
    expn = ex.expansion()
    fa = ex.first_approximation_expressions()
    q_alpha, q_beta = expn.hessians()
    params = ex.PARAMETERS
    printed = pe.SYMBOLS
    coeffs = (pe.A1s, pe.A2s, pe.A3s, pe.B1s, pe.B2s, pe.B3s)
    cubic = sp.Poly(sp.cancel(pe.EQUATION_17 / ex.lam), ex.lam)
    doc = "arguments: expansion.PARAMETERS"
    return {
        "zeroth": (params, list(expn.zeroth), f"r0 (alpha, beta rows); {doc}."),
        "mass": (params, list(expn.mass), f"M0 (2x2, row by row); {doc}."),
        "velocity": (params, list(expn.velocity), f"C (2x2, row by row); {doc}."),
        "stiffness": (params, list(expn.stiffness), f"K (2x2, row by row); {doc}."),
        "hessians": (
            params,
            [*q_alpha, *q_beta],
            f"Hessians of N2 (2x6x6, row by row) in the small quantities; {doc}.",
        ),
        "coefficients": (
            params,
            [fa.coefficients[n] for n in COEFFICIENT_NAMES],
            f"A1, A2, A3, B1, B2, B3 of (16) at rest; {doc} (reference rates unused).",
        ),
        "characteristic": (
            params,
            _coefficients(fa.characteristic.as_expr()),
            f"Coefficients of (16) as derived, highest power first; {doc}.",
        ),
        "spun_up": (
            params,
            _coefficients(fa.spun_up.as_expr()),
            f"Coefficients of (17) as derived, highest power first; {doc}.",
        ),
        "spun_up_means": (
            (dv.Je, ex.h, ex.beta_0, ex.alpha_rate_0, ex.beta_rate_0),
            list(ex.mean_product_expressions().matrix),
            "Means <y_i y_j> (6x6, row by row) of the spun-up nutation; arguments: Je, "
            "h = H cos(beta0) - B1, beta0 and the initial rates.",
        ),
        "printed_coefficients": (
            printed,
            [pe.COEFFICIENTS[n] for n in COEFFICIENT_NAMES],
            "A1 ... B3 by the printed expressions; arguments: printed_expressions.SYMBOLS.",
        ),
        "printed_example_coefficients": (
            (ex.alpha_0, ex.beta_0),
            [pe.PRINTED_COEFFICIENTS[n] for n in COEFFICIENT_NAMES],
            "The printed numerical A1 ... B3 of the example at (alpha0, beta0).",
        ),
        "printed_16": (
            (*printed, *coeffs),
            _coefficients(pe.DETERMINANT_16.det()),
            "The printed determinant (16); arguments: SYMBOLS, then A1 ... B3.",
        ),
        "printed_17": (
            printed,
            _coefficients(pe.EQUATION_17),
            "The printed (17); arguments: SYMBOLS.",
        ),
        "printed_24": (
            (*printed, *coeffs),
            _coefficients(pe.DETERMINANT_24.det()),
            "The printed determinant (24); arguments: SYMBOLS, then A1 ... B3.",
        ),
        "printed_discriminant": (
            printed,
            [pe.DISCRIMINANT_17],
            "The printed discriminant of (17)/lambda; arguments: SYMBOLS.",
        ),
        "cubic_discriminant": (
            printed,
            [sp.discriminant(cubic, ex.lam)],
            "The discriminant of the printed cubic (17)/lambda; arguments: SYMBOLS.",
        ),
        "printed_drift": (
            (*printed, pe.B1s),
            [pe.DRIFT_ALPHA, pe.DRIFT_BETA],
            "The printed averaged drift (alpha, beta); arguments: SYMBOLS, then B1.",
        ),
        "printed_drift_numeric": (
            printed,
            [pe.PRINTED_DRIFT_ALPHA, pe.PRINTED_DRIFT_BETA],
            "The printed numerical drift formulas of the example; arguments: SYMBOLS.",
        ),
    }


#: The arguments of :func:`vibration_jacobian_expressions`: the state, the base
#: quantities of :data:`gyrocompass.analysis.stability.vibration.BASE_QUANTITIES`, the constants.
JACOBIAN_ARGUMENTS = sp.symbols(
    "alpha beta alpha_dot beta_dot w0x w0y w0z dw0x dw0y dw0z a0x a0y a0z Je H ml g", real=True
)


def vibration_jacobian_expressions() -> list[sp.Expr]:
    """:math:`\\partial f/\\partial(y, p)` (4×13, row by row) of
    :math:`f = (\\dot\\alpha, \\dot\\beta, \\ddot\\alpha, \\ddot\\beta)`, the generated
    accelerations of :mod:`gyrocompass.equations._generated` evaluated symbolically (so
    it is exactly what the integrators run), in :data:`JACOBIAN_ARGUMENTS`."""
    y, p = JACOBIAN_ARGUMENTS[:4], JACOBIAN_ARGUMENTS[4:13]
    acc = eq_generated.accelerations(sp, *JACOBIAN_ARGUMENTS)
    f = sp.Matrix([y[2], y[3], acc[0], acc[1]])
    return list(f.jacobian(sp.Matrix([*y, *p])))


def _jacobian_source() -> str:
    """The generated Jacobian, not expanded: common subexpressions of the nested form
    (expanding the quotients of the accelerations would multiply its size)."""
    alpha, beta = JACOBIAN_ARGUMENTS[:2]
    trig = {
        fn(x): sp.Symbol(f"{fn.__name__}_{x}") for x in (alpha, beta) for fn in (sp.sin, sp.cos)
    }
    outputs = [e.subs(trig) for e in vibration_jacobian_expressions()]
    replacements, reduced = sp.cse(outputs, symbols=sp.numbered_symbols("x"), optimizations="basic")
    return _structured_function(
        "vibration_jacobian",
        JACOBIAN_ARGUMENTS,
        replacements,
        reduced,
        "df/d(y, p) (4x13, row by row); arguments: codegen.JACOBIAN_ARGUMENTS.",
        trig,
    )


def lambdified_jacobian(namespace: Any) -> Any:
    """The Jacobian lambdified from the expressions derived in this process (the route
    the generated function replaces), calling ``sin``/``cos``/``tan`` of ``namespace``."""
    functions = {name: getattr(namespace, name) for name in ("sin", "cos", "tan")}
    return sp.lambdify(
        JACOBIAN_ARGUMENTS, vibration_jacobian_expressions(), modules=[functions], cse=True
    )


def _checked(specs: dict[str, Spec]) -> dict[str, Spec]:
    names = [f.name for f in fields(Kernels)]
    if list(specs) != names:
        raise RuntimeError(f"codegen: specifications {list(specs)} are not the kernels {names}")
    return specs


def generate_source() -> str:
    """The full text of ``_generated.py``."""
    blocks = [
        _function(name, args, outputs, doc)
        for name, (args, outputs, doc) in _checked(specifications()).items()
    ]
    head = (
        '"""Numbers of the successive approximations, generated from\n'
        ":mod:`gyrocompass.analysis.approximation.symbolic.expansion` and\n"
        ":mod:`gyrocompass.analysis.approximation.symbolic.printed_expressions`.\n\n"
        "Do not edit: run ``python -m gyrocompass.analysis.approximation.symbolic.codegen``.\n"
        "Each function takes a math namespace ``m`` first and returns a flat tuple.\n"
        '"""\n\n'
        "# ruff: noqa\n# fmt: off\n"
    )
    blocks.append(_jacobian_source())
    return head + "\n\n" + "\n\n\n".join(blocks) + "\n"


def lambdified() -> Kernels:
    """The evaluators lambdified from the expressions derived in this process (the route
    the generated module replaces)."""

    def f(args: Sequence[sp.Symbol], outputs: list[sp.Expr]) -> Any:
        return sp.lambdify(args, outputs, modules="math")

    specs = _checked(specifications())
    return Kernels(**{name: f(args, outputs) for name, (args, outputs, _) in specs.items()})


@contextmanager
def derivation_route() -> Iterator[None]:
    """Evaluate the kernels by lambdifying the SymPy derivation in this process while the
    block runs (the route the generated module replaces), and by the generated module
    again after it."""
    _kernels.install(_kernels.Route(kernels=lambdified, jacobian=lambdified_jacobian))
    try:
        yield
    finally:
        _kernels.install(None)


def write(path: Path = GENERATED) -> None:
    """Write the generated module atomically."""
    atomic_write_text(path, generate_source())


if __name__ == "__main__":
    write()
    print(f"wrote {GENERATED}")
