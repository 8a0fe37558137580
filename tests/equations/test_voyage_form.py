"""The voyage right-hand side (generated ``voyage_kinematics``, derived parameters)
against the earlier form built from the generated base kinematics in the speed v."""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from typing import Any

import numpy as np
import pytest

from gyrocompass.equations import _generated as gen
from gyrocompass.equations import system as s

LAYOUTS = [s.HarmonicLayout(), s.HarmonicLayout(0, 0, 1), s.HarmonicLayout(2, 1, 1)]


def reference_rhs(t: float, y: Sequence[float], p: Sequence[float], layout: Any) -> list[float]:
    """The voyage system as written before the derived parameters: the generated base
    rates, rate derivatives, track and Coriolis accelerations in v = (v/R) R."""
    P = s._P
    al, be, ald, bed, phi, v_over_r, K = y
    Omega, R = p[P["earth_rate"]], p[P["earth_radius"]]
    v = v_over_r * R
    v_dot, K_dot = p[P["speed_rate"]], p[P["course_rate"]]
    phi_dot = p[P["follow_latitude"]] * v * math.cos(K) / R
    w = gen.base_rates(math, phi, v, K, Omega, R)
    dw = gen.base_rate_derivatives(math, phi, v, K, phi_dot, v_dot, K_dot, Omega, R)
    a = s.base_acceleration(math, t, phi, v, K, phi_dot, p, layout)
    acc = gen.accelerations(
        math, al, be, ald, bed, *w, *dw, *a, p[P["Je"]], p[P["H"]], p[P["ml"]], p[P["g"]]
    )
    return [ald, bed, acc[0], acc[1], phi_dot, v_dot / R, K_dot]


def random_case(rng: random.Random, layout: s.HarmonicLayout) -> tuple[float, list, list]:
    """A state and parameter vector of plausible magnitudes, flags 0 or 1."""
    y = [
        rng.uniform(-math.pi, math.pi),
        rng.uniform(-0.5, 0.5),
        rng.uniform(-0.05, 0.05),
        rng.uniform(-0.05, 0.05),
        rng.uniform(-1.4, 1.4),
        rng.uniform(0.0, 20.0) / 6.4e6,
        rng.uniform(-math.pi, math.pi),
    ]
    base = [
        rng.uniform(1e-5, 1e-3),  # Je
        rng.uniform(1e-2, 1.0),  # H
        rng.uniform(1e-6, 1e-4),  # ml
        rng.uniform(9.7, 9.9),
        rng.uniform(7.0e-5, 7.5e-5),
        rng.uniform(6.3e6, 6.4e6),
        rng.uniform(-2.0, 2.0),  # speed rate
        rng.uniform(-0.1, 0.1),  # course rate
        float(rng.random() < 0.5),
        float(rng.random() < 0.5),
        *(rng.uniform(-2.0, 2.0) for _ in range(3)),
    ]
    n = layout.surge + layout.sway + layout.heave
    for _ in range(n):
        base += [rng.uniform(0.0, 2.0), rng.uniform(0.1, 10.0), rng.uniform(-3.0, 3.0)]
    return rng.uniform(0.0, 100.0), y, base + s.derived_parameters(base)


@pytest.mark.parametrize("layout", LAYOUTS)
def test_voyage_rhs_equals_previous_form(layout: s.HarmonicLayout) -> None:
    rng = random.Random(20261213)
    for _ in range(200):
        t, y, p = random_case(rng, layout)
        n = len(s.PARAMETERS) + 3 * (layout.surge + layout.sway + layout.heave)
        new = np.array(s.rhs(math, t, y, p, layout), dtype=float)
        old = np.array(reference_rhs(t, y, p[:n], layout), dtype=float)
        # Rounding differs (sums in another order): 1e-13, a few ulps after cancellation.
        np.testing.assert_allclose(new, old, rtol=1e-13, atol=0.0)


def test_voyage_kinematics_equal_generated_base_kinematics() -> None:
    """Each output of ``voyage_kinematics`` against the functions of v it replaces."""
    rng = random.Random(7)
    for _ in range(200):
        _, y, p = random_case(rng, s.HarmonicLayout())
        P = s._P
        phi, r, K = y[4], y[5], y[6]
        Omega, R = p[P["earth_rate"]], p[P["earth_radius"]]
        v_dot, K_dot, f, c = (
            p[P[k]] for k in ("speed_rate", "course_rate", "follow_latitude", "coriolis")
        )
        kin = gen.voyage_kinematics(
            math, phi, r, K, Omega, v_dot, K_dot, f, *p[len(s.PARAMETERS) :]
        )
        v = r * R
        phi_dot = f * v * math.cos(K) / R
        track = gen.track_acceleration(math, phi, v, K, phi_dot, v_dot, K_dot)
        cor = gen.coriolis_acceleration(math, phi, v, K, Omega, R)
        ref = [
            *gen.base_rates(math, phi, v, K, Omega, R),
            *gen.base_rate_derivatives(math, phi, v, K, phi_dot, v_dot, K_dot, Omega, R),
            *(track[i] + c * cor[i] for i in range(3)),
            phi_dot,
        ]
        np.testing.assert_allclose(kin, ref, rtol=1e-13, atol=1e-300)
