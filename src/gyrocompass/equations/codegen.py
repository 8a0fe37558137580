"""Generate :mod:`gyrocompass.equations._generated` from the symbolic derivation.

The generated functions take a *math namespace* ``m`` first (anything with ``sin``,
``cos`` and ``tan``: :mod:`numpy`, :mod:`math`, or heyoka's expression functions), so
that one generated text builds the heyoka expression graph and evaluates the same
equations numerically for SciPy.  Common subexpressions are shared (``sympy.cse``) and
each angle's sine and cosine is computed once.

Run ``python -m gyrocompass.equations.codegen`` to rewrite the module; the test suite
regenerates it in memory and compares it with the committed file.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from gyrocompass.equations import derivation as d

GENERATED = Path(__file__).with_name("_generated.py")

STATE = (d.alpha, d.beta, d.alpha_dot, d.beta_dot)
BASE = (d.w0x, d.w0y, d.w0z, d.dw0x, d.dw0y, d.dw0z, d.a0x, d.a0y, d.a0z)
PARAMS = (d.Je, d.H, d.ml, d.g)
KIN_STATE = (d.phi, d.speed, d.course)
KIN_RATES = (d.phi_dot, d.speed_dot, d.course_dot)
EARTH = (d.earth_rate, d.earth_radius)


class _Printer(PythonCodePrinter):
    """Print through the namespace ``m``; squares as products (cheaper, exact)."""

    def _print_Function(self, expr: sp.Function) -> str:
        name = type(expr).__name__
        if name in {"sin", "cos", "tan"}:
            return f"m.{name}({self._print(expr.args[0])})"
        raise ValueError(f"codegen: no mapping for function {name!r}")

    _print_sin = _print_cos = _print_tan = _print_Function

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        base, exp = expr.args
        if exp == 2:
            b = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"])
            return f"{b}*{b}"
        if exp == -1:
            return f"1.0/{self.parenthesize(base, sp.printing.precedence.PRECEDENCE['Pow'])}"
        if exp == -2:
            b = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"])
            return f"1.0/({b}*{b})"
        return super()._print_Pow(expr, rational=rational)


def _name(sym: sp.Symbol) -> str:
    return str(sym).replace("_", "").lower() if str(sym) in {"J_e", "J_0"} else str(sym)


# Combinations of the base rates that the gimbal equations are written in (the paper's
# d and -c, and the absolute azimuth rate): they make the generated code several times
# shorter than the expanded polynomial in sin/cos.
_U, _S, _W = sp.symbols("u s w")
_COMPACT = (
    (_U, d.w0x * sp.cos(d.alpha) + d.w0y * sp.sin(d.alpha)),
    (_S, d.w0x * sp.sin(d.alpha) - d.w0y * sp.cos(d.alpha)),
    (_W, d.w0z + d.alpha_dot),
)


def _compact(expr: sp.Expr) -> sp.Expr:
    """Rewrite ``expr`` in u, s, w and sin/cos of alpha and beta (an identity)."""
    sa, ca, sb, cb = (sp.Symbol(n) for n in ("sa", "ca", "sb", "cb"))
    e = sp.expand(sp.expand_trig(expr)).subs(
        {sp.sin(d.alpha): sa, sp.cos(d.alpha): ca, sp.sin(d.beta): sb, sp.cos(d.beta): cb}
    )
    e = e.subs({d.w0x: _U * ca + _S * sa, d.w0y: _U * sa - _S * ca, d.alpha_dot: _W - d.w0z})
    e = sp.expand(sp.expand(e).subs(sa**2, 1 - ca**2)).subs(sb**2, 1 - cb**2)
    e = sp.collect(sp.expand(e), [d.Je, d.H, d.ml])
    return e.subs(
        {sa: sp.sin(d.alpha), ca: sp.cos(d.alpha), sb: sp.sin(d.beta), cb: sp.cos(d.beta)}
    )


def _function(
    name: str,
    args: Sequence[sp.Symbol],
    outputs: Sequence[sp.Expr],
    doc: str,
    compact: bool = False,
) -> str:
    """Source of one function returning a tuple of ``outputs``, with CSE."""
    outs = [_compact(e) if compact else sp.expand(sp.expand_trig(sp.sympify(e))) for e in outputs]
    # Sine and cosine of each angle once: name them before CSE sees them.
    trig: dict[sp.Expr, sp.Symbol] = {}
    for arg in args:
        for fn in (sp.sin, sp.cos, sp.tan):
            if any(e.has(fn(arg)) for e in outs) or (compact and arg == d.alpha and fn != sp.tan):
                trig[fn(arg)] = sp.Symbol(f"{fn.__name__}_{_name(arg)}")
    outs = [e.subs(trig) for e in outs]
    replacements, reduced = sp.cse(outs, symbols=sp.numbered_symbols("x"), optimizations="basic")
    printer = _Printer({"fully_qualified_modules": False})
    arglist = ", ".join(["m", *(_name(a) for a in args)])
    rename = {a: sp.Symbol(_name(a)) for a in args}
    lines = [f"def {name}({arglist}):  # noqa: PLR0913", f'    """{doc}"""']
    for expr, sym in trig.items():
        lines.append(f"    {sym} = {printer.doprint(expr.subs(rename))}")
    if compact:
        for sym, expr in _COMPACT:
            lines.append(f"    {sym} = {printer.doprint(expr.subs(trig).subs(rename))}")
    for sym, expr in replacements:
        lines.append(f"    {sym} = {printer.doprint(expr.subs(rename))}")
    rendered = ", ".join(printer.doprint(e.subs(rename)) for e in reduced)
    lines.append(f"    return ({rendered},)")
    return "\n".join(lines)


def generate_source() -> str:
    """The full text of ``_generated.py``."""
    eom = d.derive()
    kin = d.derive_base_kinematics()
    acc = eom.accelerations()
    state_doc = "state (alpha, beta, alpha_dot, beta_dot)"
    base_doc = "base rates w0, their derivatives dw0, base acceleration a0 (geographic E, N, Up)"
    blocks = [
        _function(
            "accelerations",
            STATE + BASE + PARAMS,
            list(acc),
            f"(alpha_ddot, beta_ddot) = M^-1 F; arguments: {state_doc}, {base_doc}, "
            "then Je, H, ml, g.",
            compact=True,
        ),
        _function(
            "residuals",
            (*STATE, d.alpha_ddot, d.beta_ddot, *BASE, *PARAMS),
            list(eom.residuals),
            "M q_ddot - F for the alpha and beta equations (zero on a solution).",
        ),
        _function(
            "jacobi_integral",
            STATE + BASE[:3] + BASE[6:] + PARAMS,
            [eom.jacobi_integral()],
            "Jacobi integral h (conserved for constant w0 and a0); arguments: state, w0, a0, "
            "Je, H, ml, g.",
        ),
        _function(
            "base_rates",
            KIN_STATE + EARTH,
            list(kin.rates),
            "w0 of eq. (1) from latitude phi, speed v, course K, Earth rate Omega, radius R.",
        ),
        _function(
            "base_rate_derivatives",
            KIN_STATE + KIN_RATES + EARTH,
            list(kin.rate_derivatives),
            "d(w0)/dt from phi, v, K and their rates phi_dot, v_dot, K_dot.",
        ),
        _function(
            "track_acceleration",
            KIN_STATE + KIN_RATES,
            list(kin.track_acceleration),
            "(dv/dt) in geographic axes from a speed change v_dot and a turn K_dot.",
        ),
        _function(
            "coriolis_acceleration",
            KIN_STATE + EARTH,
            list(kin.coriolis_acceleration),
            "(w0 + Omega) x v: Coriolis and transport acceleration of the moving base.",
        ),
    ]
    head = (
        '"""Equations of motion generated from :mod:`gyrocompass.equations.derivation`.\n\n'
        "Do not edit: run ``python -m gyrocompass.equations.codegen``.  Each function takes\n"
        "a math namespace ``m`` (numpy, math, or heyoka) first.\n"
        '"""\n\n'
        "# ruff: noqa\n# fmt: off\n"
    )
    return head + "\n\n" + "\n\n\n".join(blocks) + "\n"


def write(path: Path = GENERATED) -> None:
    """Write the generated module atomically."""
    text = generate_source()
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".gen-", suffix=".py")
    with os.fdopen(fd, "w", encoding="utf-8") as fh:
        fh.write(text)
    os.replace(tmp, path)


if __name__ == "__main__":
    write()
    print(f"wrote {GENERATED}")
