"""Small instruments with a real gyrocompass's slow motion and a slow nutation.

The rotor has J0 = Je = 1e-3 kg m^2 and spins at 10 rad/s: the nutation (H/Je = 10 rad/s,
period 0.6 s) stays 500 times faster than the 84-min north-seeking oscillation, so the
slow dynamics are those of a real instrument while an hour costs 6000 nutation periods
instead of the paper's rotor's two million.
"""

from __future__ import annotations

import math
from dataclasses import replace

from gyrocompass.analysis.marine.schuler import schuler_design
from gyrocompass.model import BaseMotion, Damping, Earth, Gyrocompass, Rotor, Scenario

EARTH = Earth.preset("wgs84")
LATITUDE = math.radians(45.0)
ROTOR = Rotor(1e-3, 1e-3, 10.0, mass=1.0)


def tuned() -> Gyrocompass:
    """Schuler-tuned at 45 deg, undamped."""
    return schuler_design(Gyrocompass(ROTOR, 1e-5), EARTH, LATITUDE).instrument


#: Viscous damping at the inner gimbal, N m s/rad, of examples/certify-small.toml: the
#: nutation damper.  Damping in tilt alone makes the nutation grow at the rate it damps
#: the slow mode (1.86e-4 1/s); with it the nutation decays at 0.025 1/s.
NUTATION_DAMPER = 5e-5


def damped(ratio: float = 0.0125, nutation_damper: float = NUTATION_DAMPER) -> Gyrocompass:
    """Tuned and damped in tilt with c_t = ratio * m l g (settles in about 4.4 h), with
    the nutation damper (``nutation_damper = 0``: damping in tilt alone, the nutation
    grows)."""
    inst = tuned()
    tilt = ratio * inst.pendulosity * EARTH.gravity
    return replace(inst, damping=Damping(tilt=tilt, inner_viscous=nutation_damper))


def untuned() -> Gyrocompass:
    """Undamped, with a quarter of the tuned pendulosity (period twice Schuler's)."""
    inst = tuned()
    return replace(inst, offset=inst.offset / 4.0)


def at_rest(instrument: Gyrocompass, latitude: float = LATITUDE, **base: float) -> Scenario:
    return Scenario(instrument, BaseMotion(latitude=latitude, **base), EARTH, name="small")
