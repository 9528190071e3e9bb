"""Homotopies of the changes that remove the window, against independent computations.

* the end points: h = 0 is the faithful parameter set, h = 1 the attribution's change applied alone;
* the interpolation: geometric for T_J and for omega_0 with k (then k / omega_0^2, the turbine
  torque's factor, stays that of the paper exactly), linear for theta_0;
* the vanishing h of a fold: Hopf points of :func:`hpu.analysis.hopf.find_hopf_points` (Brent on a
  gamma grid, not the extended system) just below it, none just above it.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hpu.analysis.attribution import case_parameters, removing_changes
from hpu.analysis.homotopy import (
    Homotopy,
    homotopy_branches,
    homotopy_settings,
    interpolation,
    vanishing_row,
)
from hpu.analysis.hopf import find_hopf_points
from hpu.model.consistent import apply_changes, consistent_targets
from hpu.model.params import faithful_parameters

from .conftest import HOPF_STEPS, RESIDUAL_TOL


def _homotopy(config, name):
    d0 = faithful_parameters(config)
    d1 = apply_changes(d0, consistent_targets(config), [name])
    return Homotopy(name, case_parameters(config, []), d0, d1, interpolation(d0, d1, 10.0))


@pytest.mark.parametrize("name", ["electrical_omega", "inertia_2H", "load_angle_rated"])
def test_the_ends_are_the_faithful_model_and_the_change_applied_alone(base_config, name):
    hom = _homotopy(base_config, name)
    assert hom.at(0.0).to_dict() == case_parameters(base_config, []).to_dict()
    one, ref = hom.at(1.0).to_dict(), case_parameters(base_config, [name]).to_dict()
    for k in hom.scales:
        assert one[k] == pytest.approx(ref[k], rel=1e-14)


def test_the_interpolation_of_each_change(base_config):
    assert _homotopy(base_config, "inertia_2H").scales == {"T_J": "log"}
    assert _homotopy(base_config, "load_angle_rated").scales == {"theta_0": "linear"}
    hom = _homotopy(base_config, "electrical_omega")
    assert hom.scales == {"omega_0": "log", "k": "log"}
    p0 = hom.at(0.0)
    for h in (0.25, 0.5, 0.75):
        p = hom.at(h)
        assert p.k / p.omega_0**2 == pytest.approx(p0.k / p0.omega_0**2, rel=1e-12)


@pytest.mark.parametrize("name", ["inertia_2H", "load_angle_rated"])
def test_the_window_closes_at_the_fold_found_on_a_grid(base_config, name):
    hom = _homotopy(base_config, name)
    hps = find_hopf_points(hom.base, np.linspace(0.05, 1.5, 146), xtol=1e-12, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
    settings = homotopy_settings(base_config)
    row = vanishing_row(hom, homotopy_branches(hom, hps, settings, hom.base.mg_form), len(hps))
    assert row["status"] == "ok" and row["mechanism"] == "fold"
    h, g = row["h_vanish"], row["gamma_vanish"]
    fine = np.linspace(g - 0.05, g + 0.05, 201)
    below = find_hopf_points(hom.at(h - 2e-3), fine, xtol=1e-12, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
    assert len(below) == 2 and all(abs(x.gamma - g) < 0.05 for x in below)
    assert (
        find_hopf_points(
            hom.at(h + 2e-3), np.linspace(0.05, 1.5, 291), xtol=1e-12, residual_tol=RESIDUAL_TOL, **HOPF_STEPS
        )
        == []
    )


def test_removing_changes_reads_the_applied_rows_without_interval():
    df = pd.DataFrame({"direction": ["base", "applied", "applied", "applied", "removed"],
                       "change": ["faithful", "inertia_2H", "governor_T_c", "electrical_omega", "inertia_2H"],
                       "n_intervals": [1, 0, 1, 0, 0], "status": "ok"})  # fmt: skip
    assert removing_changes(df) == ["electrical_omega", "inertia_2H"]  # in the order of CHANGES
