"""Validation of physical inputs: each failure names the field, the rule and the value."""

from __future__ import annotations

import math
import warnings


class InputError(ValueError):
    """An input violates a physical rule; the message names the field, rule and value."""


class ComputationError(RuntimeError):
    """A computation found no result for an input that is valid (a root finder that
    did not converge); the message says what was sought and what was reached.  Not an
    :class:`InputError`: nothing the user typed broke a rule, and the command line exits
    with 1 (a computation failed), not 2."""


def finite(name: str, value: float) -> float:
    """``value`` as a float, or an :class:`InputError` if it is not a finite number."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a finite number; got {value!r}") from None
    if not math.isfinite(x):
        raise InputError(f"{name} must be a finite number; got {value!r}")
    return x


def positive(name: str, value: float, unit: str = "") -> float:
    x = finite(name, value)
    if x <= 0.0:
        raise InputError(f"{name} must be positive; got {x:g}{' ' + unit if unit else ''}")
    return x


def non_negative(name: str, value: float, unit: str = "") -> float:
    x = finite(name, value)
    if x < 0.0:
        raise InputError(f"{name} must not be negative; got {x:g}{' ' + unit if unit else ''}")
    return x


def physics_warning(message: str) -> None:
    """Warn about an input that is legal but physically doubtful."""
    warnings.warn(message, UserWarning, stacklevel=3)
