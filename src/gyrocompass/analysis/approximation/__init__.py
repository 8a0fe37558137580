"""The first approximation of the paper's successive approximations (eqs. 12–21).

The reduced equations of motion :math:`r(q, \\dot q, \\ddot q) = M(q)\\ddot q - F(q,
\\dot q) = 0` of :func:`gyrocompass.equations.derivation.derive` (steady base,
:math:`\\dot{\\boldsymbol\\omega}_0 = 0`) are expanded about a *reference motion*
:math:`q = q_0 + \\dot q_r t`, :math:`q_0 = (\\alpha_0, \\beta_0)`, as in the paper's
eqs. (12)–(14):

.. math::

    \\alpha = \\alpha_0 + \\dot\\alpha_r t + \\alpha_1 + \\alpha_2 + \\dots,\\qquad
    \\beta = \\beta_0 + \\dot\\beta_r t + \\beta_1 + \\beta_2 + \\dots

Collecting powers of the small quantities :math:`y = (\\alpha_1, \\beta_1,
\\dot\\alpha_1, \\dot\\beta_1, \\ddot\\alpha_1, \\ddot\\beta_1)` gives

.. math::

    r = r_0 + \\underbrace{M_0\\ddot q_1 + C\\dot q_1 + K q_1}_{\\text{eq. (15)}}
        + N_2(y) + O(y^3),

with the zeroth-order residual :math:`r_0` (a constant torque), the linear operator of
the first approximation (15) and the quadratic terms :math:`N_2` that drive the second
approximation (22)–(23) (:mod:`gyrocompass.analysis.approximation.averaging`).

Two expansions are offered:

* ``corrected=False`` -- the paper's: about rest, :math:`\\dot q_r = 0`, and the
  zeroth-order torque :math:`r_0` left out, so that (15) is homogeneous.  At an initial
  state that is not an equilibrium :math:`r_0` is not small: it makes the spin axis
  precess at :math:`\\dot q \\approx -C^{-1} r_0` (for the paper's example about
  :math:`3.9\\cdot10^{-5}` rad/s in azimuth), which the homogeneous (15) misses.
* ``corrected=True`` -- about the steady precession :math:`\\dot q_r` that balances
  :math:`r_0` exactly, :math:`r(q_0, \\dot q_r, 0) = 0`.  The precession is the
  particular solution of the constant torque, and expanding about it also puts the
  precession rates into the coefficients, where they are of the same order as the base
  rates the paper keeps.

The method is split by concern:

* :mod:`~gyrocompass.analysis.approximation.symbolic` -- everything symbolic, derived from
  the equations of motion, never typed in (SymPy), and the paper's printed expressions;
  this package does not import it;
* :mod:`~gyrocompass.analysis.approximation.first_order` -- the first approximation, in
  numbers (evaluated by the module generated from the expansion: no SymPy at run time),
  with its parts: :mod:`~gyrocompass.analysis.approximation.linear_operator` (the
  conditions, the linear operator, the steady precession),
  :mod:`~gyrocompass.analysis.approximation.motion` (a sampled motion and its
  propagation) and :mod:`~gyrocompass.analysis.approximation.closed_form` (the closed
  form); their names are importable from here;
* :mod:`~gyrocompass.analysis.approximation.roots` -- the characteristic polynomials and
  their roots (importable from here);
* :mod:`~gyrocompass.analysis.approximation.averaging` -- the averaged drift, on the
  averaging over the nutation (:mod:`~gyrocompass.analysis.approximation.averager`), and
  the second approximation
  (:mod:`~gyrocompass.analysis.approximation.second_approximation`);
  :mod:`~gyrocompass.analysis.approximation.drift` -- the drift measured on the exact
  solution; :mod:`~gyrocompass.analysis.approximation.printed_numbers` -- the
  printed formulas' numbers for a scenario.
"""

from __future__ import annotations

from gyrocompass.analysis.approximation.first_order import (
    COEFFICIENT_NAMES,
    SMALL_NAMES,
    ApproximateMotion,
    ClosedForm,
    Coefficients,
    Conditions,
    FirstApproximation,
    Linearisation,
    ModalSplit,
    Shorthand,
    closed_form,
    first_approximation,
    precession_rates,
    propagate,
    times,
)
from gyrocompass.analysis.approximation.roots import (
    Characteristic,
    RootKind,
    classify_root,
    determinant_coefficients,
    polynomial_roots,
    quadratic_eigenvalues,
)

__all__ = [
    "COEFFICIENT_NAMES",
    "SMALL_NAMES",
    "ApproximateMotion",
    "Characteristic",
    "ClosedForm",
    "Coefficients",
    "Conditions",
    "FirstApproximation",
    "Linearisation",
    "ModalSplit",
    "RootKind",
    "Shorthand",
    "classify_root",
    "closed_form",
    "determinant_coefficients",
    "first_approximation",
    "polynomial_roots",
    "precession_rates",
    "propagate",
    "quadratic_eigenvalues",
    "times",
]
