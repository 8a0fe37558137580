"""fit_sine against signals whose frequency, amplitude and trend are known exactly."""

import numpy as np
import pytest

from gyrocompass.analysis.marine.signal import fit_sine
from gyrocompass.model import InputError


@pytest.mark.parametrize("omega", [3648.3, 1234.5678, 91.0])
def test_recovers_sine_plus_trend(omega: float) -> None:
    rng = np.random.default_rng(7)
    t = np.arange(6000) * 2e-5 + 0.3
    phase = rng.uniform(0, 2 * np.pi)
    x = 0.25 - 3e-3 * t + 1e-6 * np.cos(omega * t + phase)
    fit = fit_sine(t, x)
    # Noise-free data: only rounding (offset 0.25 vs amplitude 1e-6, ~1e-16/1e-6 relative)
    # limits the fit, so the frequency is right to ~1e-9 relative.
    assert fit.angular_frequency == pytest.approx(omega, rel=1e-8)
    assert fit.amplitude == pytest.approx(1e-6, rel=1e-6)
    assert fit.slope == pytest.approx(-3e-3, rel=1e-8)
    assert fit.offset == pytest.approx(0.25, rel=1e-10)


def test_noise_limits_the_fit_as_expected() -> None:
    rng = np.random.default_rng(3)
    t = np.arange(20000) * 1e-4
    x = np.sin(50.0 * t) + 1e-3 * rng.standard_normal(len(t))
    fit = fit_sine(t, x)
    # Cramer-Rao: sigma_omega ~ sqrt(12) * sigma / (A * T^1.5 * sqrt(N)) ~ 3e-6 rad/s here;
    # allow ten of them.
    assert abs(fit.angular_frequency - 50.0) < 3e-5
    assert fit.rms_residual == pytest.approx(1e-3, rel=0.05)


def test_rejects_bad_input() -> None:
    with pytest.raises(InputError, match="equal length >= 16"):
        fit_sine([0.0, 1.0], [0.0, 1.0])
    t = np.cumsum(np.linspace(1, 2, 40))
    with pytest.raises(InputError, match="uniformly spaced"):
        fit_sine(t, np.sin(t))
