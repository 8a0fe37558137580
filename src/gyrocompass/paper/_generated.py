"""The differences between the printed equations (6), (9)-(11) and the derived ones,
generated from :func:`gyrocompass.equations.paper.compare_with_paper`.

Do not edit: run ``python -m gyrocompass.paper.codegen``.  One row per term: the
equation, the term, its printed and derived coefficients, the kind of difference,
derived - printed at the example (N m) and that over the equation's largest term.
"""

# ruff: noqa
# fmt: off

EQUATION_DIFFERENCES = (
    ('(6) alpha', 'J_e*(b^2 - k^2)*sin(2 alpha)*cos(beta)^2', 0.5, -0.5, 'sign', 3.493494254208212e-14, 8.068153804687938e-12),
    ('(6) beta', 'J_e*c*(a + alpha_dot)*cos(2 beta)', 0.0, 1.0, 'dropped', 4.630228480340175e-11, 1.0691635609299855e-08),
    ('(9)-(10) alpha', 'J_e*(alpha_dot + a)*beta_dot*sin(2 beta)', 1.0, -1.0, 'sign', 2.3886137656477054e-09, 5.516454826861703e-07),
    ('(9)-(10) alpha', 'J_e*(b^2 - k^2)*sin(2 alpha)*cos(beta)^2', 0.5, -0.5, 'sign', 3.493494254208212e-14, 8.068153804687938e-12),
    ('(9),(11) beta', 'J_e*c*(a + alpha_dot)*cos(2 beta)', 0.0, 1.0, 'dropped', 4.630228480340175e-11, 1.0691635609299855e-08),
    ('(9),(11) beta', 'H*(a*cos(beta) - c*sin(beta))', 1.0, -1.0, 'sign', 5.812754798726643e-05, 1.26364234754927),
)
