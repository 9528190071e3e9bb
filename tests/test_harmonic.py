"""Harmonic balance of the deadband: the describing functions against their defining Fourier integral,
and the prediction against the neglected model's Hopf interval."""

from __future__ import annotations

import numpy as np
import pytest

from hpu.analysis import harmonic as H
from hpu.analysis.hopf import find_hopf_points
from hpu.config import load_config
from hpu.model.governor import DEADBAND_RESPECTED, chi_s
from hpu.model.params import build_parameters

from .conftest import HOPF_STEPS, RESIDUAL_TOL


def _first_harmonic_gain(phi, A, n=20000):
    """(1/(pi A)) int_0^{2 pi} phi(A sin t) sin t dt, by the midpoint rule (exact for trigonometric sums)."""
    t = (np.arange(n) + 0.5) * 2 * np.pi / n
    return float(np.sum([phi(A * np.sin(x)) * np.sin(x) for x in t]) * (2 * np.pi / n) / (np.pi * A))


@pytest.mark.parametrize("A", [0.0011, 0.002, 0.01, 0.1])
def test_deadband_df_is_the_first_harmonic(A):
    z = 0.002
    ref = _first_harmonic_gain(lambda s: chi_s(s, z, DEADBAND_RESPECTED), A)
    assert float(H.deadband_df(A, z)) == pytest.approx(ref, abs=1e-6)
    assert H.deadband_amplitude(float(H.deadband_df(A, z)), z) == pytest.approx(A, rel=1e-10)


@pytest.mark.parametrize("A", [0.5, 1.0, 2.0, 10.0])
def test_saturation_df_is_the_first_harmonic(A):
    ref = _first_harmonic_gain(lambda x: min(max(x, -1.0), 1.0), A)
    assert float(H.saturation_df(A, 1.0)) == pytest.approx(ref, abs=1e-6)


def test_prediction_lives_inside_the_hopf_interval():
    """A gain in (0, 1) balances exactly where the neglected model is unstable; k -> 1 at the Hopf points."""
    p = build_parameters(load_config())
    g1, g2 = (
        h.gamma
        for h in find_hopf_points(p, np.linspace(0.84, 0.92, 17), xtol=1e-10, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
    )
    assert H.prediction(p, g1 - 1e-3, RESIDUAL_TOL).status == "none"
    assert H.prediction(p, g2 + 1e-3, RESIDUAL_TOL).status == "none"
    inner = [H.prediction(p, g, RESIDUAL_TOL) for g in (g1 + 1e-4, 0.5 * (g1 + g2), g2 - 1e-4)]
    assert all(pr.status == "ok" for pr in inner)
    assert inner[0].k > 0.95 and inner[2].k > 0.95 and inner[1].k < inner[0].k
    # the balancing gain puts the critical pair on the imaginary axis
    from hpu.analysis.operating import critical_mode, operating_point

    pr = inner[1]
    J = operating_point(pr.gamma, p, residual_tol=RESIDUAL_TOL).jacobian()
    assert abs(critical_mode(H.gain_jacobian(J, pr.k)).eigenvalue.real) < 1e-12


def test_eps_must_end_at_one():
    c = {"gamma_grid": {"start": 0.85, "stop": 0.9, "num": 3}, "continuation_gammas": [0.88], "eps": [0.1, 0.5],
         "rtol": 1e-10, "newton_tol": 1e-8}  # fmt: skip
    with pytest.raises(ValueError, match="analysis.harmonic.eps"):
        H.HarmonicSettings.from_config(c)
