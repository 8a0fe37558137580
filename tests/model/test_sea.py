"""The sea state: spectra's moments, the synthesised series' spectrum and variance, a
single-frequency sea against the sine-wave oscillation it stands for."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.signal import welch

from gyrocompass import simulate
from gyrocompass.equations.deck import harmonic_parameters
from gyrocompass.model import BaseMotion, InputError, Oscillation
from gyrocompass.model.sea import (
    GRAVITY,
    TAIL,
    ParametricRao,
    Response,
    SeaState,
    Spectrum,
    sea_components,
)
from small_instruments import at_rest, damped

ROLL = Response((("roll", ParametricRao(12.0, 0.1)),))


@pytest.mark.parametrize(
    ("spectrum", "hs_rel"),
    [
        (Spectrum("jonswap", 3.0, tp=10.0), 1e-4),
        (Spectrum("jonswap", 2.0, tp=7.0, gamma=1.0), 1e-4),
        (Spectrum("pierson-moskowitz", 4.0), 1e-4),
        # ITTC as published: m0 = 173/(4*691) Hs^2 = 0.06259 Hs^2, Hs = 4 sqrt(m0) 0.07 % high.
        (Spectrum("ittc", 3.0, t1=8.0), 1.2e-3),
    ],
)
def test_significant_height_is_four_root_m0(spectrum: Spectrum, hs_rel: float) -> None:
    # The moments are quadratures on 80 001 points; JONSWAP and PM are scaled to Hs
    # on the same kind of grid, so 1e-4 is the quadrature's and the tail's error.
    assert 4.0 * math.sqrt(spectrum.moment(0)) == pytest.approx(spectrum.hs, rel=hs_rel)


def test_pierson_moskowitz_peak_and_ittc_mean_period() -> None:
    pm = Spectrum("pierson-moskowitz", 4.0)
    # omega_p = 0.4012 sqrt(g/Hs) (Hs = 0.21 U^2/g, omega_p = 0.877 g/U: 0.4019).
    assert pm.peak_frequency == pytest.approx(0.4012 * math.sqrt(GRAVITY / 4.0), rel=1e-3)
    ittc = Spectrum("ittc", 3.0, t1=8.0)
    # T1 = 2 pi m0/m1 is the ITTC spectrum's own parameter (the w^-5 tail beyond
    # 20 omega_p, left out of m1, is 2e-5 of it).
    assert 2.0 * math.pi * ittc.moment(0) / ittc.moment(1) == pytest.approx(8.0, rel=1e-3)


def _heave_sea(seed: int) -> SeaState:
    # A heave that follows the surface (natural period far below the waves': |H| = 1
    # to 1e-5), so the heave is the wave elevation met by the ship.
    follow = Response((("heave", ParametricRao(0.01, 0.7)),))
    return SeaState(Spectrum("jonswap", 3.0, tp=10.0), math.pi, follow, seed=seed, components=200)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_significant_height_of_the_series(seed: int) -> None:
    comp = sea_components(_heave_sea(seed), 0.0)
    t = np.arange(0.0, 6 * 3600.0, 0.5)
    heave = comp.series("heave", t)
    band = 1.0 - 2.0 * TAIL
    # The components' variance is a Riemann sum (at random points in 200 bins of equal
    # energy) of the spectrum over its band: within 2.5 % of m0 (1 - 2 TAIL) (measured
    # -0.6 % to +0.9 % over seeds 0-9).
    assert comp.variance("heave") == pytest.approx(band * comp_m0(), rel=0.025)
    # Six hours hold ~2000 wave periods: the sample variance of the incommensurate sum
    # is within 1 % of the components' (measured 0.3-0.4 % over seeds 0-2).
    assert 4.0 * np.std(heave) == pytest.approx(4.0 * math.sqrt(comp.variance("heave")), rel=0.01)
    assert 4.0 * np.std(heave) == pytest.approx(3.0, rel=0.02)  # half of the 2.5 %


def comp_m0() -> float:
    return Spectrum("jonswap", 3.0, tp=10.0).moment(0)


def _target_per_hz(sea: SeaState, speed: float, f: np.ndarray) -> np.ndarray:
    """The roll's one-sided spectrum per Hz at encounter frequencies 2 pi f: S(w)|H|^2
    over |d w_e/d w| (head seas: w_e(w) increases)."""
    we = 2.0 * math.pi * f
    k = speed * math.cos(sea.heading) / GRAVITY
    w = we if k == 0.0 else (1.0 - np.sqrt(1.0 - 4.0 * k * we)) / (2.0 * k)
    beta = np.full_like(w, sea.heading)
    rao = sea.response.transfer("roll", w, we, beta)
    return np.asarray(
        sea.spectrum.density(w) * np.abs(rao) ** 2 / np.abs(1.0 - 2.0 * k * w) * 2.0 * math.pi
    )


@pytest.mark.parametrize(("speed", "heading_deg", "seed"), [(0.0, 120.0, 0), (6.0, 150.0, 1)])
def test_welch_spectrum_matches_target_times_rao_squared(
    speed: float, heading_deg: float, seed: int
) -> None:
    sea = SeaState(
        Spectrum("jonswap", 3.0, tp=10.0),
        math.radians(heading_deg),
        ROLL,
        seed=seed,
        components=200,
    )
    comp = sea_components(sea, speed)
    fs = 2.0
    t = np.arange(0.0, 6 * 3600.0, 1.0 / fs)
    f, p = welch(comp.series("roll", t), fs=fs, nperseg=4096)
    target = _target_per_hz(sea, speed, f)
    df = float(f[1] - f[0])
    # The spectral distribution functions (cumulative variance against frequency)
    # agree within 6 % of the variance at every frequency: single bins scatter (the
    # components sit at random points of 200 bins and Welch's estimate has ~10
    # segments), the distribution does not (measured 0.6-1.9 % over seeds 0-2).
    cum_p = np.cumsum(p) / np.sum(target)
    cum_t = np.cumsum(target) / np.sum(target)
    assert np.max(np.abs(cum_p - cum_t)) < 0.06
    # The variance against the response spectrum's zeroth moment: within 3 %
    # (measured 0.3-2.0 %).
    assert np.var(comp.series("roll", t)) == pytest.approx(np.sum(target) * df, rel=0.03)


def test_encounter_frequency_head_and_following_seas() -> None:
    regular = Spectrum("regular", 2.0, tp=8.0)
    w = 2.0 * math.pi / 8.0
    for beta, sign in ((math.pi, 1.0), (0.0, -1.0)):
        sea = SeaState(regular, beta, Response((("heave", ParametricRao(1.0, 0.5)),)), components=1)
        comp = sea_components(sea, 10.0)
        assert comp.encounter[0] == pytest.approx(w + sign * w * w * 10.0 / GRAVITY, rel=1e-12)


def test_single_frequency_sea_is_the_sine_wave_oscillation() -> None:
    """A regular beam sea on a parametric roll is one roll oscillation: the amplitude
    a k |H| at the wave's period, the phase of H plus 90 deg (cos into sin)."""
    rao = ParametricRao(10.0, 0.2)
    sea = SeaState(
        Spectrum("regular", 1.0, tp=8.0), math.pi / 2, Response((("roll", rao),)), components=1
    )
    w = 2.0 * math.pi / 8.0
    r = 10.0 / 8.0  # omega / omega_n = T_n / T
    h = 1.0 / (1.0 - r * r + 2j * 0.2 * r)
    amplitude = 0.5 * w * w / GRAVITY * abs(h)
    phase = math.remainder(math.atan2(h.imag, h.real) + math.pi / 2, 2 * math.pi)
    by_hand = Oscillation("roll", amplitude, 8.0, phase)
    scenario = at_rest(damped())
    in_sea = replace(scenario, base=replace(scenario.base, sea=sea))
    sine = replace(scenario, base=replace(scenario.base, oscillations=(by_hand,)))
    (made,) = in_sea.base.oscillations
    assert made.source == "sea"
    # The same numbers to rounding (the synthesis goes through complex exponentials).
    np.testing.assert_allclose(
        harmonic_parameters(in_sea.base), harmonic_parameters(sine.base), rtol=1e-12, atol=1e-15
    )
    a = simulate(in_sea, duration=2.0, output_step=0.5)
    b = simulate(sine, duration=2.0, output_step=0.5)
    # The same compiled system with parameters equal to 1e-12: the runs agree to the
    # integrator's tolerance.
    np.testing.assert_allclose(a.alpha, b.alpha, rtol=0, atol=1e-11)
    np.testing.assert_allclose(a.beta, b.beta, rtol=0, atol=1e-11)


def test_the_sea_follows_the_base_when_it_is_changed() -> None:
    """The sea's oscillations are remade with the base: a changed speed changes the
    encounter, and the base's own oscillations are kept beside them."""
    sea = SeaState(Spectrum("jonswap", 2.0, tp=8.0), math.radians(150), ROLL, components=5)
    own = Oscillation("pitch", 0.01, 6.0)
    base = BaseMotion(latitude=0.5, speed=0.0, oscillations=(own,), sea=sea)
    assert len(base.oscillations) == 6
    moving = replace(base, speed=8.0)
    assert len(moving.oscillations) == 6 and moving.oscillations[0] == own
    assert moving.oscillations[1].period < base.oscillations[1].period  # head seas: met sooner
    assert replace(base, sea=None).oscillations == (own,)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"kind": "jonswap", "hs": 2.0}, "sea.tp is required"),
        ({"kind": "ittc", "hs": 2.0}, "sea.t1 (or sea.tp)"),
        ({"kind": "pierson-moskowitz", "hs": 2.0, "tp": 8.0}, "sea.tp is not used"),
        ({"kind": "storm", "hs": 2.0}, "sea.spectrum must be one of"),
        ({"kind": "jonswap", "hs": -1.0, "tp": 8.0}, "sea.hs must be positive"),
    ],
)
def test_bad_spectra_are_refused(kwargs: dict, message: str) -> None:
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        Spectrum(**kwargs)


def test_the_bins_cover_the_motion_of_a_spread_sea() -> None:
    # examples/seaway.toml: waves spread about 135 deg off the bow, met at 12 kn.  Waves
    # from other directions than the mean are met at other encounter frequencies, so the
    # motion's spectrum over wave frequency, averaged over the spreading (here by a fine
    # quadrature of 721 directions, independent of the bins' 64), reaches beyond the band
    # of the mean heading; the bins must hold all but a few 1e-3 of each degree of
    # freedom's variance (a band set at the mean heading alone held 72 % of the roll,
    # 89 % of the pitch and 34 % of the yaw).
    from gyrocompass.io import load_scenario
    from gyrocompass.model.sea import GRAVITY, bin_edges

    scenario = load_scenario(Path(__file__).resolve().parents[2] / "examples" / "seaway.toml")
    sea, speed = scenario.base.sea, scenario.base.speed
    assert sea is not None and sea.spreading > 0.0
    wp = sea.spectrum.peak_frequency
    w = np.linspace(0.05 * wp, 20.0 * wp, 40001)
    theta = np.linspace(-math.pi, math.pi, 721)
    weight = np.cos(theta / 2.0) ** (2.0 * sea.spreading)
    weight /= weight.sum()
    edges = bin_edges(sea, speed)
    inside = (w >= edges[0]) & (w <= edges[-1])
    for dof in sea.response.dofs:
        density = np.zeros_like(w)
        for th, p in zip(theta, weight, strict=True):
            beta = np.full_like(w, sea.heading + th)
            we = w - w**2 * speed * np.cos(beta) / GRAVITY
            density += (
                p * sea.spectrum.density(w) * np.abs(sea.response.transfer(dof, w, we, beta)) ** 2
            )
        total = np.trapezoid(density, w)
        assert np.trapezoid(density[inside], w[inside]) >= 0.99 * total, dof
