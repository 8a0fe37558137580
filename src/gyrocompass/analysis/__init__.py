"""Analysis of the equations of motion, one subpackage per subject:

* :mod:`~gyrocompass.analysis.steady` -- the steady position and the small oscillations
  about it (equilibrium, modes, the linearisation they share);
* :mod:`~gyrocompass.analysis.approximation` -- the paper's successive approximations in
  numbers (first and second order, roots, averaging, drift, the printed formulas' values),
  with the SymPy derivation they are generated from in its ``symbolic`` subpackage;
* :mod:`~gyrocompass.analysis.stability` -- Floquet stability on a vibrating base, its
  charts and the averaging predictions of its boundaries;
* :mod:`~gyrocompass.analysis.marine` -- the engineering of a marine gyrocompass:
  settling, Schuler tuning, speed error, rolling error, the standards' clauses.

Everything but the steady state is imported on first use, so that ``import gyrocompass``
stays light.
"""

from gyrocompass._lazy import lazy_exports
from gyrocompass.analysis.steady.equilibrium import Equilibrium, EquilibriumError, equilibrium
from gyrocompass.analysis.steady.modes import Modes, modes

_LAZY = {
    "first_approximation": "gyrocompass.analysis.approximation",
    "closed_form": "gyrocompass.analysis.approximation",
    "FirstApproximation": "gyrocompass.analysis.approximation",
    "ClosedForm": "gyrocompass.analysis.approximation",
    "second_approximation": "gyrocompass.analysis.approximation.averaging",
    "averaged_drift": "gyrocompass.analysis.approximation.averaging",
    "SecondApproximation": "gyrocompass.analysis.approximation.averaging",
    "AveragedDrift": "gyrocompass.analysis.approximation.averaging",
    "exact_drift": "gyrocompass.analysis.approximation.drift",
    "approximate_drift": "gyrocompass.analysis.approximation.drift",
    "DriftMeasurement": "gyrocompass.analysis.approximation.drift",
    "resonances": "gyrocompass.analysis.stability.bogolyubov",
    "vibration_analysis": "gyrocompass.analysis.stability.vibration",
    "VibrationAnalysis": "gyrocompass.analysis.stability.vibration",
    "predicted_boundaries": "gyrocompass.analysis.stability.vibration",
    "rectified_error": "gyrocompass.analysis.stability.vibration",
    "compare_with_exact": "gyrocompass.analysis.stability.vibration",
    "compare_averaged": "gyrocompass.analysis.marine.averaged_accuracy",
    "AveragedComparison": "gyrocompass.analysis.marine.averaged_accuracy",
}


__getattr__, __dir__ = lazy_exports(__name__, _LAZY)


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
