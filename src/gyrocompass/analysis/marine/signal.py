"""Measurements on sampled signals: the frequency of an oscillation, a mean drift rate."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import minimize_scalar

from gyrocompass.model import InputError


@dataclass(frozen=True)
class SineFit:
    """Least-squares fit :math:`x(t) \\approx c_0 + c_1 t + A\\cos\\omega t + B\\sin\\omega t`.

    Attributes
    ----------
    angular_frequency
        :math:`\\omega`, rad/s.
    amplitude
        :math:`\\sqrt{A^2 + B^2}`.
    offset, slope
        :math:`c_0` and :math:`c_1`.
    rms_residual
        Root-mean-square residual of the fit.
    """

    angular_frequency: float
    amplitude: float
    offset: float
    slope: float
    rms_residual: float


def fit_sine(t: ArrayLike, x: ArrayLike) -> SineFit:
    """Fit one sinusoid plus a straight line to ``x(t)``.

    The frequency starts from the peak of the FFT of the detrended signal (refined by a
    parabola through the three bins around it) and is then fitted by nonlinear least
    squares with the linear coefficients eliminated (variable projection), searched within
    one FFT bin of the peak.

    Raises
    ------
    InputError
        If fewer than 16 samples are given, or the samples are not uniformly spaced.
    """
    tt = np.asarray(t, dtype=float)
    xx = np.asarray(x, dtype=float)
    if tt.shape != xx.shape or tt.ndim != 1 or len(tt) < 16:
        raise InputError(
            f"fit_sine needs two 1-D arrays of equal length >= 16; got shapes {tt.shape}, "
            f"{xx.shape}"
        )
    dt = np.diff(tt)
    if not np.allclose(dt, dt[0], rtol=1e-6, atol=0.0):
        raise InputError("fit_sine needs uniformly spaced samples; got a non-uniform time grid")
    tc = tt - tt[0]
    trend = np.polyval(np.polyfit(tc, xx, 1), tc)
    spec = np.abs(np.fft.rfft((xx - trend) * np.hanning(len(xx))))
    k = int(np.argmax(spec[1:])) + 1
    if 1 <= k < len(spec) - 1:
        y0, y1, y2 = np.log(spec[k - 1 : k + 2] + 1e-300)
        shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    else:
        shift = 0.0
    omega0 = 2 * np.pi * (k + shift) / (len(xx) * dt[0])

    def design(omega: float) -> np.ndarray:
        return np.column_stack([np.ones_like(tc), tc, np.cos(omega * tc), np.sin(omega * tc)])

    def cost(omega: float) -> float:
        a = design(omega)
        coef, *_ = np.linalg.lstsq(a, xx, rcond=None)
        return float(np.sum((a @ coef - xx) ** 2))

    # The peak lies within one FFT bin of omega0; the cost is unimodal there.
    bin_width = 2 * np.pi / (len(xx) * dt[0])
    sol = minimize_scalar(
        cost,
        bounds=(omega0 - bin_width, omega0 + bin_width),
        method="bounded",
        options={"xatol": 1e-13 * omega0},
    )
    omega = float(sol.x)
    coef, *_ = np.linalg.lstsq(design(omega), xx, rcond=None)
    res = design(omega) @ coef - xx
    return SineFit(
        angular_frequency=omega,
        amplitude=float(np.hypot(coef[2], coef[3])),
        offset=float(coef[0] - coef[1] * tt[0]),
        slope=float(coef[1]),
        rms_residual=float(np.sqrt(np.mean(res**2))),
    )
