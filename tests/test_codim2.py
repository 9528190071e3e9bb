"""Codim-2 Hopf curves against independent computations.

* grid root finding: :func:`hpu.analysis.hopf.find_hopf_points` (rightmost complex pair of the
  refined equilibrium on a gamma grid, Brent) at fixed T_c against the continued curve;
* the fold: Hopf points on either side of the continued fold in T_c (two below, none above);
* a Bautin point of the consistent variant: l1 of the grid Hopf points changes sign across it;
* AUTO-07p's HB continuation in (gamma, T_c) (skipped when AUTO-07p or gfortran is missing);
* the compiled Jacobian of the extended system against differences of its residual;
* a fold against the root of d alpha / d gamma of the critical pair at the fold's T_c;
* the consistent T_c curve's end against the balance equation (mu_0 reaches mu_max) and grid root finding.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from scipy.optimize import brentq

from hpu.analysis.balance import solve_balance
from hpu.analysis.codim2 import BOUNDARY_STOP, Codim2Settings, hopf_curve
from hpu.analysis.hopf import critical_real_part, find_hopf_points
from hpu.config import apply_overrides, load_config
from hpu.crosscheck import auto07p, auto_codim2
from hpu.model.params import build_parameters
from hpu.report.codim2 import interval_range

from .conftest import HOPF_STEPS, RESIDUAL_TOL

GRID = np.linspace(0.8, 0.95, 31)


@pytest.fixture(scope="module")
def default():
    config = load_config()
    p = build_parameters(config)
    return p, hopf_curve(p, "T_c", GRID, replace(Codim2Settings.from_config(config, "T_c"), a_bounds=(1.0, 15.0)))


def _grid_hopf(p, **change):
    return find_hopf_points(
        p.replace(**change), np.linspace(0.8, 0.95, 151), xtol=1e-12, residual_tol=RESIDUAL_TOL, **HOPF_STEPS
    )


def test_both_hopf_points_on_one_branch_through_the_fold(default):
    p, c = default
    nominal = sorted(e["gamma"] for e in c.events if e["kind"] == "nominal")
    assert len(c.hopf_points) == 2
    assert nominal == pytest.approx([h.gamma for h in _grid_hopf(p)], abs=1e-9)  # Brent to 1e-12
    folds = [e for e in c.events if e["kind"] == "fold"]
    assert len(folds) == 1
    s = [pt["s"] for pt in c.points]
    assert s == sorted(s)  # arclength-ordered


@pytest.mark.parametrize("T_c", [2.0, 8.0, 11.0])
def test_curve_against_grid_root_finding(default, T_c):
    p, c = default
    grid = _grid_hopf(p, T_c=T_c)
    assert len(grid) == 2
    for h in grid:
        assert c.gamma_at(T_c, h.gamma) == pytest.approx(h.gamma, abs=1e-8)


def test_fold_against_grid(default):
    p, c = default
    fold = next(e for e in c.events if e["kind"] == "fold")
    assert len(_grid_hopf(p, T_c=fold["a"] - 0.02)) == 2
    assert len(_grid_hopf(p, T_c=fold["a"] + 0.02)) == 0


def test_bautin_point_of_the_consistent_variant():
    config = apply_overrides(load_config(), {"model.variant": "consistent"})
    p = build_parameters(config)
    s = replace(Codim2Settings.from_config(config, "T_c"), a_bounds=(0.1, 1.0), max_points=400)
    c = hopf_curve(p, "T_c", np.linspace(0.1, 0.7, 121), s)
    b = max((e for e in c.events if e["kind"] == "bautin"), key=lambda e: e["gamma"])  # where T_c(gamma) is monotone
    l1 = []
    for dT in (-0.02, 0.02):  # along the curve: T_c below and above the point, Hopf gamma near it
        hs = find_hopf_points(
            p.replace(T_c=b["a"] + dT),
            np.linspace(b["gamma"] - 0.1, b["gamma"] + 0.1, 81),
            xtol=1e-6,
            residual_tol=RESIDUAL_TOL,
            **HOPF_STEPS,
        )
        l1.append(min(hs, key=lambda h: abs(h.gamma - b["gamma"])).l1)
    assert l1[0] * l1[1] < 0


def test_uncertainty_range_against_grid_root_finding(default):
    """The interval's extremes over a T_c range from the sampled curve vs grid Hopf points at the range's ends."""
    p, c = default
    curves = pd.DataFrame([{"reading": "default", "parameter": "T_c", "branch": 0} | r for r in c.points])
    r = interval_range(curves, "default", "T_c", 3.0, 8.0)
    at_lo, at_hi = _grid_hopf(p, T_c=3.0), _grid_hopf(p, T_c=8.0)
    assert r["gamma_1_min"] == pytest.approx(at_lo[0].gamma, abs=1e-4)  # the widest interval at the smallest T_c
    assert r["gamma_2_max"] == pytest.approx(at_lo[1].gamma, abs=1e-4)
    assert r["gamma_1_max"] == pytest.approx(at_hi[0].gamma, abs=1e-4)
    assert r["gamma_2_min"] == pytest.approx(at_hi[1].gamma, abs=1e-4)
    assert not r["closes"]


@pytest.mark.auto07p
def test_auto07p_hopf_curve(default, tmp_path):
    reason = auto07p.missing_reason()
    if reason is not None:
        pytest.skip(reason)
    p, c = default
    curve, _ = auto_codim2.auto_hopf_curve(
        p, "T_c", tmp_path, (0.8, 1.0), (0.5, 1.3), (1.0, 15.0), load_config()["analysis"]["auto07p"]
    )
    cmp = auto_codim2.compare(curve, c, (1.0, 15.0))
    assert len(cmp) > 50
    assert cmp["d_gamma"].max() < 1e-6 and cmp["d_a_rel"].max() < 1e-6


@pytest.fixture(scope="module")
def consistent_T_c():
    config = load_config()
    ana = config["analysis"]["codim2"]
    p = build_parameters(apply_overrides(config, ana["readings"]["consistent"]))
    g = ana["gamma_grid"]
    gammas = np.linspace(g["start"], g["stop"], g["num"])
    return p, hopf_curve(p, "T_c", gammas, Codim2Settings.from_config(config, "T_c"), p.mg_form)


def test_extended_jacobian_against_differences_of_the_residual(default):
    """The compiled Jacobian (exact blocks and five-point differences) against Richardson-extrapolated central
    differences of the residual (the forward differences that it replaced differed from these by 1.4e-6)."""
    _, c = default
    sys = c.system
    u = c.us[len(c.us) // 2]
    sys.set_phase(u)

    def central(h):
        cols = []
        for k in range(len(u)):
            e = np.zeros_like(u)
            e[k] = h * max(1.0, abs(u[k]))
            cols.append((sys.residual(u + e) - sys.residual(u - e)) / (2 * e[k]))
        return np.array(cols).T

    ref = (4 * central(1e-5) - central(2e-5)) / 3
    D = sys.jac(u)
    assert np.max(np.abs(D - ref) / np.maximum(np.abs(ref), 1.0)) < 1e-8


def test_fold_where_the_critical_pair_turns(consistent_T_c):
    """At a fold in T_c the Hopf gamma is a double root of alpha(gamma): d alpha / d gamma = 0 there."""
    p, c = consistent_T_c
    fold = next(e for e in c.events if e["kind"] == "fold")
    q, h = p.replace(T_c=fold["a"]), 1e-5

    def slope(g):
        return (
            critical_real_part(g + h, q, residual_tol=RESIDUAL_TOL)[0]
            - critical_real_part(g - h, q, residual_tol=RESIDUAL_TOL)[0]
        ) / (2 * h)

    g = brentq(slope, fold["gamma"] - 2e-4, fold["gamma"] + 2e-4, xtol=1e-13)
    assert fold["gamma"] == pytest.approx(g, abs=1e-9)


def test_consistent_T_c_curve_ends_where_the_vanes_reach_mu_max(consistent_T_c):
    p, c = consistent_T_c
    assert c.stop[1] == f"{BOUNDARY_STOP} (mu_max)"
    end = next(e for e in c.events if e["kind"] == "boundary")
    assert end["gamma"] == pytest.approx(c.points[-1]["gamma"], abs=0) and np.isnan(c.points[-1]["l1"])
    assert solve_balance((end["gamma"] - 1e-9) * p.U_nom, p).saturated == ""
    assert solve_balance((end["gamma"] + 1e-9) * p.U_nom, p).saturated == "mu_max"
    for dT in (1e-3, 1e-2):  # the curve just before its end against the grid Hopf search at fixed T_c
        g = c.gamma_at(end["a"] + dT, end["gamma"])
        assert g < end["gamma"]
        grid = find_hopf_points(
            p.replace(T_c=end["a"] + dT),
            np.linspace(g - 0.01, g + 0.01, 21),
            xtol=1e-12,
            residual_tol=RESIDUAL_TOL,
            **HOPF_STEPS,
        )
        assert g == pytest.approx(min((h.gamma for h in grid), key=lambda x: abs(x - g)), abs=1e-8)


def test_every_setting_is_read_from_the_config(config):
    """Codim2Settings and the homotopy's settings take each of their fields from config.yaml: changing every
    key changes every field (the corrector and event tolerances included; no default of their own)."""
    import copy
    from dataclasses import fields

    from hpu.analysis.homotopy import homotopy_settings

    keys = ("ds", "ds_min", "ds_max", "max_points", "newton_tol", "newton_max_iter", "event_tol", "event_max_iter")
    cfg = copy.deepcopy(config)
    cfg["analysis"]["codim2"]["same_event"] *= 3
    cfg["analysis"]["stability"]["hopf"]["h_forms"] *= 3
    cfg["analysis"]["stability"]["hopf"]["h_transversal"] *= 3
    cfg["analysis"]["codim2"]["delta"] *= 3
    for block in ("codim2", "homotopy"):
        for k in keys:
            cfg["analysis"][block][k] = cfg["analysis"][block][k] * 3
        cfg["analysis"][block]["gamma_bounds"] = [0.123, 1.234]
    cfg["analysis"]["homotopy"]["xtol"] = 3e-9
    cfg["analysis"]["stability"]["hopf"]["xtol"] = 7e-9
    cfg["analysis"]["stability"]["residual_tol"] = 3e-11
    cfg["analysis"]["codim2"]["bounds"]["T_c"] = [0.5, 5.0]
    for new, old in ((Codim2Settings.from_config(cfg, "T_c"), Codim2Settings.from_config(config, "T_c")),
                     (homotopy_settings(cfg), homotopy_settings(config))):  # fmt: skip
        same = [f.name for f in fields(new) if getattr(new, f.name) == getattr(old, f.name) and f.name != "a_bounds"]
        assert not same, same
