"""Amplitude definitions: the peak finder against a known vertex, and the definitions against
the branch's own amplitudes (hpu.analysis.cycles measures peak-to-peak of s and theta with
flow_and_monodromy at 2048 samples; here DOPRI5's dense output at 1024)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hpu.analysis.amplitude_definitions import DEFINITIONS, orbit_amplitudes, peaks
from hpu.analysis.cycles import Solver, cycle_near_hopf
from hpu.analysis.hopf import find_hopf_points
from hpu.model.states import STATE_NAMES

from .conftest import HOPF_STEPS, RESIDUAL_TOL


def test_peaks_recovers_the_vertex_of_a_parabola():
    g = np.linspace(0.86, 0.90, 41)
    df = pd.DataFrame({"gamma": g, "status": "ok"} | {d: 1.0 - (g - 0.8777) ** 2 for d in DEFINITIONS})
    pk = peaks(df)
    assert np.allclose(pk["gamma_peak"], 0.8777, atol=1e-12)


def test_the_definitions_of_one_orbit(base_config, params):
    solver = Solver.from_config(base_config["analysis"]["solver"])
    hp = find_hopf_points(params, np.linspace(0.85, 0.87, 5), xtol=1e-10, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)[0]
    o = cycle_near_hopf(hp.gamma, params, solver, 1.0)
    assert o.status == "ok"
    row = {"gamma": o.gamma, "period": o.T} | dict(zip(STATE_NAMES, o.x0, strict=True))
    a = orbit_amplitudes(pd.DataFrame([row]), params, solver, 1024).iloc[0]
    assert a["pp_s"] == pytest.approx(o.amplitude_s, rel=1e-6)
    assert a["pp_theta"] == pytest.approx(o.amplitude_theta, rel=1e-6)
    assert a["max_abs_s"] <= a["pp_s"] <= 2 * a["max_abs_s"] * (1 + 1e-9)
