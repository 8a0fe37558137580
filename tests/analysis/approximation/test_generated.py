"""The generated module of the analysis is what the symbolic side produces today, and the
two routes (generated, lambdified in the process) give the same numbers."""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest

from gyrocompass.analysis.approximation import _kernels
from gyrocompass.analysis.approximation.symbolic import codegen

PAPER = Path(__file__).resolve().parents[3] / "examples" / "paper.toml"


def test_generated_module_is_up_to_date() -> None:
    committed = codegen.GENERATED.read_text(encoding="utf-8")
    assert committed == codegen.generate_source(), (
        "analysis/approximation/_generated.py is stale: run "
        "`python -m gyrocompass.analysis.approximation.symbolic.codegen`"
    )


@pytest.fixture(scope="module")
def routes() -> tuple[_kernels.Kernels, _kernels.Kernels]:
    with codegen.derivation_route():
        derived = _kernels.kernels()
    return _kernels.kernels(), derived


def test_routes_agree_at_random_points(routes: tuple[_kernels.Kernels, _kernels.Kernels]) -> None:
    generated, derived = routes
    assert generated is not derived
    specs = codegen.specifications()
    rng = np.random.default_rng(2012)
    for f in fields(_kernels.Kernels):
        n_args = len(specs[f.name][0])
        for _ in range(5):
            x = rng.uniform(0.3, 1.7, n_args) * rng.choice([-1.0, 1.0], n_args)
            a = np.asarray(getattr(generated, f.name)(*x), dtype=float)
            b = np.asarray(getattr(derived, f.name)(*x), dtype=float)
            # The generated form is expanded and shares subexpressions: it rounds
            # differently, by a few ulps of the largest terms (of order one here).
            scale = max(float(np.max(np.abs(b))), 1.0)
            assert a.shape == b.shape and np.all(np.isfinite(a)), f.name
            assert np.max(np.abs(a - b)) <= 1e-11 * scale, f.name


def test_a_run_does_not_import_sympy() -> None:
    import subprocess
    import sys

    probe = (
        "import sys\n"
        "from gyrocompass.analysis.approximation import averaging, printed_numbers\n"
        "from gyrocompass.io import load_scenario\n"
        f"sc = load_scenario({str(PAPER)!r})\n"
        "averaging.averaged_drift(sc); averaging.second_approximation(sc)\n"
        "printed_numbers.printed_characteristics(sc); printed_numbers.printed_drift(sc)\n"
        "print('sympy' in sys.modules)\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"


def test_vibration_jacobian_routes_agree_with_second_derivatives() -> None:
    """The generated Jacobian against the one lambdified from the derivation, in value and
    (at dual numbers) in its own derivatives, the second derivatives the vibration
    averaging uses."""
    from gyrocompass.analysis.steady.linearise import Dual, DualMath

    generated = _kernels.jacobian(DualMath)
    derived = codegen.lambdified_jacobian(DualMath)
    rng = np.random.default_rng(24)
    n = len(codegen.JACOBIAN_ARGUMENTS)
    for _ in range(5):
        x = rng.uniform(0.3, 1.7, n) * rng.choice([-1.0, 1.0], n)
        eye = np.eye(13)
        point = [Dual(v, eye[i].copy()) for i, v in enumerate(x[:13])]
        a, b = (fn(*point, *x[13:]) for fn in (generated, derived))
        for u, v in zip(a, b, strict=True):
            u, v = (Dual._lift(w, 13) for w in (u, v))
            # Different common subexpressions: a few ulps of terms of order one.
            assert abs(u.value - v.value) <= 1e-12 * max(abs(v.value), 1.0)
            assert np.max(np.abs(u.grad - v.grad)) <= 1e-11 * max(np.max(np.abs(v.grad)), 1.0)
