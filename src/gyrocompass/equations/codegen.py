"""Generate :mod:`gyrocompass.equations._generated` from the symbolic derivation.

The generated functions take a *math namespace* ``m`` first (anything with ``sin``,
``cos`` and ``tan``: :mod:`numpy`, :mod:`math`, or heyoka's expression functions), so
that one generated text builds the heyoka expression graph and evaluates the same
equations numerically for SciPy.  Common subexpressions are shared (``sympy.cse``) and
each angle's sine and cosine is computed once.  The accelerations, which every
integration step evaluates, are written in a chosen form (Euler's equations of the
Resal trihedron, :func:`resal_form`) that costs a third of the expanded one in a
Taylor step; generation stops unless that form is identically the derived one.

Run ``python -m gyrocompass.equations.codegen`` to rewrite the module; the test suite
regenerates it in memory and compares it with the committed file.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.pycode import PythonCodePrinter

from gyrocompass._files import atomic_write_text
from gyrocompass.equations import derivation as d
from gyrocompass.equations.forms import (
    BALLISTIC,
    BASE,
    DAMPING,
    EARTH,
    KIN_RATES,
    KIN_STATE,
    KIN_TRIG,
    PARAMS,
    PARTS,
    STATE,
    TRIG_NAMES,
    VOYAGE_ARGS,
    ballistic_form,
    check_identity,
    check_kinematics,
    friction_gain,
    mass_diagonal,
    resal_form,
    voyage_kinematics_form,
)

GENERATED = Path(__file__).with_name("_generated.py")


class _Printer(PythonCodePrinter):
    """Print through the namespace ``m``; squares as products (cheaper, exact)."""

    def _print_Function(self, expr: sp.Function) -> str:
        name = type(expr).__name__
        if name in {"sin", "cos", "tan", "tanh"}:
            return f"m.{name}({self._print(expr.args[0])})"
        raise ValueError(f"codegen: no mapping for function {name!r}")

    _print_sin = _print_cos = _print_tan = _print_tanh = _print_Function

    def _print_Add(self, expr: sp.Add, order: str | None = None) -> str:
        # Start with a positive term: Python reads "-a*x" as (-a)*x, and heyoka turns
        # -a of a parameter a into a Taylor series, making a*x a series product.
        terms = list(self._as_ordered_terms(expr, order=order))
        positive = [t for t in terms if not _is_negative(t)]
        if not positive:
            return f"-({self._print(-expr)})"
        first = positive[0]
        rest = sp.Add(*(t for t in terms if t is not first), evaluate=False)
        body = self._print(rest)
        sign = " - " if body.startswith("-") else " + "
        return f"{self._print(first)}{sign}{body.lstrip('-')}"

    def parenthesize(self, item: sp.Basic, level: int, strict: bool = False) -> str:
        # A square prints as a product, so inside a product or quotient it needs
        # parentheses: x/y**2 must not become x/y*y.
        if isinstance(item, sp.Pow) and item.exp == 2:
            return f"({self._print(item)})"
        return str(super().parenthesize(item, level, strict))

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        base, exp = expr.args
        if exp == 2:
            b = self.parenthesize(base, PRECEDENCE["Mul"])
            return f"{b}*{b}"
        if exp == -1:
            return f"1.0/{self.parenthesize(base, PRECEDENCE['Pow'])}"
        if exp == -2:
            b = self.parenthesize(base, PRECEDENCE["Mul"])
            return f"1.0/({b}*{b})"
        return str(super()._print_Pow(expr, rational=rational))


def _is_negative(term: sp.Expr) -> bool:
    return bool(term.as_coeff_Mul()[0] < 0)


def _name(sym: sp.Symbol) -> str:
    return str(sym).replace("_", "").lower() if str(sym) in {"J_e", "J_0"} else str(sym)


def _structured_function(
    name: str,
    args: Sequence[sp.Symbol],
    assignments: Sequence[tuple[sp.Symbol, sp.Expr]],
    outputs: Sequence[sp.Expr],
    doc: str,
    trig: dict[sp.Expr, sp.Symbol] = TRIG_NAMES,
) -> str:
    """Source of a function written as the given sequence of assignments."""
    printer = _Printer({"fully_qualified_modules": False})
    arglist = ", ".join(["m", *(_name(a) for a in args)])
    rename = {a: sp.Symbol(_name(a)) for a in args}
    lines = [f"def {name}({arglist}):  # noqa: PLR0913", f'    """{doc}"""']
    for expr, sym in trig.items():
        lines.append(f"    {sym} = {printer.doprint(expr.subs(rename))}")
    for sym, expr in assignments:
        lines.append(f"    {sym} = {printer.doprint(expr.subs(rename))}")
    rendered = ", ".join(printer.doprint(e.subs(rename)) for e in outputs)
    lines.append(f"    return ({rendered},)")
    return "\n".join(lines)


def _function(
    name: str,
    args: Sequence[sp.Symbol],
    outputs: Sequence[sp.Expr],
    doc: str,
) -> str:
    """Source of one function returning a tuple of ``outputs``, with CSE."""
    outs = [sp.expand(sp.expand_trig(sp.sympify(e))) for e in outputs]
    # Sine and cosine of each angle once: name them before CSE sees them.
    trig: dict[sp.Expr, sp.Symbol] = {}
    for arg in args:
        for fn in (sp.sin, sp.cos, sp.tan):
            if any(e.has(fn(arg)) for e in outs):
                trig[fn(arg)] = sp.Symbol(f"{fn.__name__}_{_name(arg)}")
    outs = [e.subs(trig) for e in outs]
    replacements, reduced = sp.cse(outs, symbols=sp.numbered_symbols("x"), optimizations="basic")
    return _structured_function(name, args, replacements, reduced, doc, trig)


@dataclass(frozen=True)
class _Form:
    """A structured form: named intermediate assignments, then the outputs."""

    assignments: list[tuple[sp.Symbol, sp.Expr]]
    outputs: list[sp.Expr]


@dataclass(frozen=True)
class _Derived:
    """The derivation's equations and the structured forms the generated module
    writes, each form checked identical to the equations it rewrites."""

    eom: d.EquationsOfMotion
    kin: d.BaseKinematicsExpressions
    inst: d.EquationsOfMotion
    resal: _Form
    damped: _Form
    ballistic: _Form
    voyage: _Form


def _derive_checked() -> _Derived:
    """Derive the equations and their structured forms, and check each form."""
    eom = d.derive()
    kin = d.derive_base_kinematics()
    resal = _Form(*resal_form())
    check_identity(resal.assignments, resal.outputs, list(eom.accelerations()))
    voyage = _Form(*voyage_kinematics_form())
    check_kinematics(voyage.assignments, voyage.outputs)
    inst = d.derive_instrument()
    damped = _Form(*resal_form(damped=True))
    no_parts = dict.fromkeys(PARTS, 0)
    check_identity(
        damped.assignments,
        damped.outputs,
        [e.subs(no_parts) for e in inst.accelerations()],
    )
    ballistic = _Form(*ballistic_form())
    check_identity(
        ballistic.assignments, ballistic.outputs, [*d.ballistic_forces(), d.liquid_rate()]
    )
    return _Derived(eom, kin, inst, resal, damped, ballistic, voyage)


def _instrument_blocks(eq: _Derived) -> list[str]:
    """The instrument's functions: accelerations, forces, mass matrix, residuals and
    the Jacobi integral."""
    state_doc = "state (alpha, beta, alpha_dot, beta_dot)"
    base_doc = "base rates w0, their derivatives dw0, base acceleration a0 (geographic E, N, Up)"
    return [
        _structured_function(
            "accelerations",
            STATE + BASE + PARAMS,
            eq.resal.assignments,
            eq.resal.outputs,
            f"(alpha_ddot, beta_ddot) = M^-1 F; arguments: {state_doc}, {base_doc}, "
            "then Je, H, ml, g.  Written as Euler's equations of the Resal trihedron "
            "(omega_x, omega_y, omega_z: its angular velocity in its own axes).",
        ),
        _structured_function(
            "damped_accelerations",
            STATE + BASE + PARAMS + DAMPING,
            eq.damped.assignments,
            eq.damped.outputs,
            "accelerations() with the damping and friction torques of "
            "derivation.damping_forces; after Je, H, ml, g: c_tilt, c_outer, c_inner, "
            "f_outer, f_inner, k_f = 1/q_f.",
        ),
        _function(
            "instrument_accelerations",
            STATE + BASE + PARAMS + DAMPING + PARTS,
            [e.subs(d.friction_rate, 1 / friction_gain) for e in eq.inst.accelerations()],
            "(alpha_ddot, beta_ddot) of derivation.derive_instrument: damped_accelerations' "
            "arguments, then the inertias J_x, J_y, J_z of the inner frame (gimbal and "
            "pendulum) and J_o of the outer gimbal about the vertical.",
        ),
        _structured_function(
            "ballistic",
            (*STATE[:2], *BASE[6:], d.g, d.liquid, *BALLISTIC),
            eq.ballistic.assignments,
            eq.ballistic.outputs,
            "(Q_alpha, Q_beta, x_dot) of the liquid ballistic (derivation.ballistic_forces, "
            "derivation.liquid_rate) from alpha, beta, the base acceleration a0, g, the "
            "imbalance x_b and ml_b = k_b/g, ml_be = epsilon*k_b/g, lag_gain = 1/(g*tau).",
        ),
        _function(
            "mass_diagonal",
            (d.beta, d.Je, *PARTS),
            mass_diagonal(eq.inst),
            "(M_alpha_alpha, M_beta_beta) of derivation.derive_instrument (the mass matrix "
            "is diagonal): a generalised force Q_i adds Q_i/M_ii to q_i's acceleration.",
        ),
        _function(
            "residuals",
            (*STATE, d.alpha_ddot, d.beta_ddot, *BASE, *PARAMS),
            list(eq.eom.residuals),
            "M q_ddot - F for the alpha and beta equations (zero on a solution).",
        ),
        _function(
            "jacobi_integral",
            STATE + BASE[:3] + BASE[6:] + PARAMS,
            [eq.eom.jacobi_integral()],
            "Jacobi integral h (conserved for constant w0 and a0); arguments: state, w0, a0, "
            "Je, H, ml, g.",
        ),
    ]


def _kinematics_blocks(eq: _Derived) -> list[str]:
    """The base's functions: its rates, their derivatives and its accelerations."""
    return [
        _function(
            "base_rates",
            KIN_STATE + EARTH,
            list(eq.kin.rates),
            "w0 of eq. (1) from latitude phi, speed v, course K, Earth rate Omega, radius R.",
        ),
        _function(
            "base_rate_derivatives",
            KIN_STATE + KIN_RATES + EARTH,
            list(eq.kin.rate_derivatives),
            "d(w0)/dt from phi, v, K and their rates phi_dot, v_dot, K_dot.",
        ),
        _function(
            "track_acceleration",
            KIN_STATE + KIN_RATES,
            list(eq.kin.track_acceleration),
            "(dv/dt) in geographic axes from a speed change v_dot and a turn K_dot.",
        ),
        _function(
            "coriolis_acceleration",
            KIN_STATE + EARTH,
            list(eq.kin.coriolis_acceleration),
            "(w0 + Omega) x v: Coriolis and transport acceleration of the moving base.",
        ),
        _structured_function(
            "voyage_kinematics",
            VOYAGE_ARGS,
            eq.voyage.assignments,
            eq.voyage.outputs,
            "(w0, dw0, a0 without its constant and harmonic parts, phi_dot) of the voyage "
            "system from phi, r = v/R, K, Omega, v_dot, K_dot, the follow-latitude flag and "
            "the parameter products follow*Omega, v_dot/R, R*K_dot, coriolis*R, "
            "2*coriolis*Omega*R.",
            KIN_TRIG,
        ),
    ]


_HEAD = (
    '"""Equations of motion generated from :mod:`gyrocompass.equations.derivation`.\n\n'
    "Do not edit: run ``python -m gyrocompass.equations.codegen``.  Each function takes\n"
    "a math namespace ``m`` (numpy, math, or heyoka) first.\n"
    '"""\n\n'
    "# ruff: noqa\n# fmt: off\n"
)


def generate_source() -> str:
    """The full text of ``_generated.py``."""
    eq = _derive_checked()
    blocks = [*_instrument_blocks(eq), *_kinematics_blocks(eq)]
    return _HEAD + "\n\n" + "\n\n\n".join(blocks) + "\n"


def write(path: Path = GENERATED) -> None:
    """Write the generated module atomically."""
    atomic_write_text(path, generate_source())


if __name__ == "__main__":
    write()
    print(f"wrote {GENERATED}")
