"""The symbolic side of the successive approximations (SymPy): the expansion derived
from the equations of motion, the paper's printed expressions, and the generator of
:mod:`gyrocompass.analysis.approximation._generated`, through which the numeric side
evaluates them without SymPy."""
