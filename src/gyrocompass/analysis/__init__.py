"""Analysis of the equations of motion: steady position, small oscillations, the paper's
successive approximations and averaging, drift measured on the exact solution, and the
nutation-averaged model against the exact solution's nutation mean.

The successive approximations derive their expansions with SymPy; they are imported on
first use, so that ``import gyrocompass`` stays light.
"""

from importlib import import_module
from typing import Any

from gyrocompass.analysis.equilibrium import Equilibrium, EquilibriumError, equilibrium
from gyrocompass.analysis.modes import Modes, modes

_LAZY = {
    "first_approximation": "gyrocompass.analysis.approximation",
    "closed_form": "gyrocompass.analysis.approximation",
    "FirstApproximation": "gyrocompass.analysis.approximation",
    "ClosedForm": "gyrocompass.analysis.approximation",
    "second_approximation": "gyrocompass.analysis.averaging",
    "averaged_drift": "gyrocompass.analysis.averaging",
    "SecondApproximation": "gyrocompass.analysis.averaging",
    "AveragedDrift": "gyrocompass.analysis.averaging",
    "exact_drift": "gyrocompass.analysis.drift",
    "approximate_drift": "gyrocompass.analysis.drift",
    "DriftMeasurement": "gyrocompass.analysis.drift",
    "resonances": "gyrocompass.analysis.bogolyubov",
    "vibration_analysis": "gyrocompass.analysis.vibration",
    "VibrationAnalysis": "gyrocompass.analysis.vibration",
    "predicted_boundaries": "gyrocompass.analysis.vibration",
    "rectified_error": "gyrocompass.analysis.vibration",
    "compare_with_exact": "gyrocompass.analysis.vibration",
    "compare_averaged": "gyrocompass.analysis.averaged_accuracy",
    "AveragedComparison": "gyrocompass.analysis.averaged_accuracy",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'gyrocompass.analysis' has no attribute {name!r}")


__all__ = [
    "AveragedComparison",
    "AveragedDrift",
    "ClosedForm",
    "DriftMeasurement",
    "Equilibrium",
    "EquilibriumError",
    "FirstApproximation",
    "Modes",
    "SecondApproximation",
    "VibrationAnalysis",
    "approximate_drift",
    "averaged_drift",
    "closed_form",
    "compare_averaged",
    "compare_with_exact",
    "equilibrium",
    "exact_drift",
    "first_approximation",
    "modes",
    "predicted_boundaries",
    "rectified_error",
    "resonances",
    "second_approximation",
    "vibration_analysis",
]
