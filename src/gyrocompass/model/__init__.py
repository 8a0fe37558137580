"""Instrument, Earth and base motion: frozen, validated dataclasses in SI units."""

from gyrocompass.model._checks import ComputationError, InputError
from gyrocompass.model.base import (
    BaseMotion,
    Harmonic,
    LatitudeExtreme,
    Leg,
    Oscillation,
    Segment,
)
from gyrocompass.model.damping import Damping, NeglectedParts
from gyrocompass.model.earth import Earth
from gyrocompass.model.rotor import Gyrocompass, Rotor
from gyrocompass.model.scenario import InitialState, Scenario, SimulationSettings

__all__ = [
    "BaseMotion",
    "ComputationError",
    "Damping",
    "Earth",
    "Gyrocompass",
    "Harmonic",
    "InitialState",
    "InputError",
    "LatitudeExtreme",
    "Leg",
    "NeglectedParts",
    "Oscillation",
    "Rotor",
    "Scenario",
    "Segment",
    "SimulationSettings",
]
