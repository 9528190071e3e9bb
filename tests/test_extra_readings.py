"""The GD^2 reading and the equilibrium near theta_0 + pi, against independent computations.

* GD^2: T_J is a quarter of the default in both variants, and the Hopf points equal those of the
  default parameters with T_J divided by 4 (Parameters.replace, not the reading);
* theta_0 + pi: in the consistent model the balance M_G(U, theta) = M_T(mu_0) has no root within
  pi/4 of theta_0 + pi (a sign scan of the balance residual, not find_equilibria), while the
  faithful model has one at gamma = 1.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hpu.analysis.balance import generator_torque_st, solve_balance, turbine_torque_st
from hpu.analysis.extra_readings import antipodal_rows, gd2_rows
from hpu.analysis.hopf import find_hopf_points
from hpu.config import apply_overrides
from hpu.model.params import build_parameters

from .conftest import HOPF_STEPS, RESIDUAL_TOL

GAMMAS = np.linspace(0.05, 1.5, 146)


def test_gd2_quarters_T_J_and_moves_the_hopf_points_as_T_J_over_4(base_config):
    rows = {(r["variant"], r["J_printed"]): r for r in gd2_rows(base_config, GAMMAS, 1e-10)}
    for variant in ("faithful", "consistent"):
        assert rows[(variant, "GD2")]["T_J"] == pytest.approx(rows[(variant, "J")]["T_J"] / 4, rel=1e-14)
        p = build_parameters(apply_overrides(base_config, {"model.variant": variant}))
        direct = find_hopf_points(p.replace(T_J=p.T_J / 4), GAMMAS, xtol=1e-10, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
        got = rows[(variant, "GD2")]
        assert (got["gamma_1"], got["gamma_2"]) == pytest.approx((direct[0].gamma, direct[1].gamma), abs=1e-9)


def _balance_roots_near(p, gamma, near):
    U = gamma * p.U_nom
    target = turbine_torque_st(solve_balance(U, p).mu_0, p)
    theta = p.theta_0 + math.pi + np.linspace(-near, near, 2001)
    g = generator_torque_st(U, theta, p) - target
    return int(np.sum(np.sign(g[:-1]) != np.sign(g[1:])))


@pytest.mark.parametrize("gamma", [0.3, 0.6, 1.0, 1.5])
def test_no_equilibrium_near_theta_0_plus_pi_in_the_consistent_model(base_config, gamma):
    p = build_parameters(apply_overrides(base_config, {"model.variant": "consistent"}))
    assert _balance_roots_near(p, gamma, math.pi / 4) == 0
    row = antipodal_rows(base_config, [gamma], math.pi / 4)[1]
    assert row["variant"] == "consistent" and not row["near"]


def test_the_faithful_model_has_a_stable_one_at_gamma_1(base_config):
    p = build_parameters(base_config)
    assert _balance_roots_near(p, 1.0, math.pi / 4) >= 1
    row = antipodal_rows(base_config, [1.0], math.pi / 4)[0]
    assert row["near"] and row["stable"]
