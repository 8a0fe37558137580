"""Numeric evaluators of the symbolic results of the successive approximations.

Each evaluator takes plain numbers and returns a flat tuple of floats (matrices row by
row).  By default they are the functions of :mod:`gyrocompass.analysis.approximation._generated`,
written ahead of time from the SymPy expressions by
:mod:`gyrocompass.analysis.approximation.symbolic.codegen`:
a run neither imports SymPy nor redoes the derivation, the expansion and the means.
:func:`~gyrocompass.analysis.approximation.symbolic.codegen.derivation_route` installs,
for the block it guards, the route the generated module replaces, lambdifying the
expressions derived in the process (for the tests, which compare the two, and for the
benchmark, which times both).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields
from functools import cache, partial
from typing import Any

Kernel = Callable[..., "tuple[float, ...] | list[float]"]


@dataclass(frozen=True)
class Kernels:
    """The evaluators; arguments and outputs are listed in
    :func:`gyrocompass.analysis.approximation.symbolic.codegen.specifications`."""

    zeroth: Kernel
    mass: Kernel
    velocity: Kernel
    stiffness: Kernel
    hessians: Kernel
    coefficients: Kernel
    characteristic: Kernel
    spun_up: Kernel
    spun_up_means: Kernel
    printed_coefficients: Kernel
    printed_example_coefficients: Kernel
    printed_16: Kernel
    printed_17: Kernel
    printed_24: Kernel
    printed_discriminant: Kernel
    cubic_discriminant: Kernel
    printed_drift: Kernel
    printed_drift_numeric: Kernel


@dataclass(frozen=True)
class Route:
    """Where the evaluators come from when they are not the generated module's: the
    lambdified derivation of :mod:`gyrocompass.analysis.approximation.symbolic.codegen`,
    which installs itself here (this module does not import the symbolic side)."""

    kernels: Callable[[], Kernels]
    jacobian: Callable[[Any], Callable[..., Any]]


_ROUTE: list[Route] = []


def install(route: Route | None) -> None:
    """Evaluate through ``route`` from now on, or through the generated module (``None``,
    the default); use :func:`~gyrocompass.analysis.approximation.symbolic.codegen.derivation_route`
    rather than calling this."""
    _ROUTE.clear()
    if route is not None:
        _ROUTE.append(route)
    kernels.cache_clear()
    jacobian.cache_clear()


@cache
def kernels() -> Kernels:
    """The evaluators of the route in use (built once per process and route)."""
    if _ROUTE:
        return _ROUTE[0].kernels()
    from gyrocompass.analysis.approximation import _generated

    return Kernels(**{f.name: partial(getattr(_generated, f.name), math) for f in fields(Kernels)})


@cache
def jacobian(namespace: Any) -> Callable[..., Any]:
    """:math:`\\partial f/\\partial(y, p)` of the equations of motion (4×13, row by row;
    arguments :data:`gyrocompass.analysis.approximation.symbolic.codegen.JACOBIAN_ARGUMENTS`),
    computing through ``namespace``'s ``sin``, ``cos`` and ``tan`` (e.g. one that takes dual
    numbers)."""
    if _ROUTE:
        return _ROUTE[0].jacobian(namespace)
    from gyrocompass.analysis.approximation import _generated

    return partial(_generated.vibration_jacobian, namespace)
