"""Balance equation (Sec. "Operating modes"): M_G cross-checks, the power forms, the clamp."""

import numpy as np
import pytest

from hpu.analysis.balance import (
    air_gap_power_check,
    generator_torque_closed_form,
    generator_torque_printed,
    generator_torque_st,
    solve_balance,
    turbine_torque_st,
)
from hpu.config import load_config
from hpu.model.equations import pack, rhs, steady_state
from hpu.model.params import build_parameters


@pytest.fixture(scope="module")
def p():
    return build_parameters(load_config())


THETA = np.linspace(0.0, 2 * np.pi, 97)


@pytest.mark.parametrize("gamma", [0.1, 0.89, 1.0, 1.5])
def test_printed_mg_equals_currents_where_unambiguous(p, gamma):
    # The printed closed form's doubtful terms are all proportional to r; at r -> 0 it is unambiguous.
    p0 = p.replace(r=1e-12)
    U = gamma * p.U_nom
    a, b = generator_torque_st(U, THETA, p0), generator_torque_printed(U, THETA, p0)
    assert np.allclose(b, a, rtol=0, atol=1e-9 * np.abs(a).max())


def test_expanded_closed_form_equals_currents(p):
    U = p.U_nom
    a = generator_torque_st(U, THETA, p)
    assert np.allclose(generator_torque_closed_form(U, THETA, p), a, rtol=0, atol=1e-12 * np.abs(a).max())
    # and the printed one does differ at the real r (the sign errors of the r-terms): ~0.5 % at theta_0
    rel = generator_torque_printed(U, p.theta_0, p) / generator_torque_st(U, p.theta_0, p) - 1
    assert 1e-3 < rel < 1e-2


def test_mg_from_currents_is_the_model_torque(p):
    # the balance M_T(mu_0) = M_G(U, theta_0) makes the s-equation of the full rhs vanish
    U = 0.9 * p.U_nom
    sol = solve_balance(U, p)
    x = steady_state(U, 0.0, sol.mu_0, p)
    f = rhs(x, U, sol.mu_0, pack(p))
    assert abs(f[1]) * p.T_J <= 1e-12 * turbine_torque_st(sol.mu_0, p)


def test_park_power_is_the_generator_output(p):
    for gamma in (0.3, 1.0, 1.4):
        c = air_gap_power_check(gamma * p.U_nom, p.theta_0, p)
        assert c["P_park_2_3"] == pytest.approx(c["P_out_energy"], rel=1e-12)
        assert c["P_printed_2_3"] < 0 < c["P_out_energy"]  # the printed form has the wrong sign of i_q U cos


def test_clamp_and_solve_theta(p):
    U = p.U_nom
    mu_free = solve_balance(U, p).mu_0
    q = p.replace(mu_max=0.5 * mu_free)
    sol = solve_balance(U, q)
    assert sol.saturated == "mu_max" and sol.mu_0 == q.mu_max and sol.status == "ok"
    assert generator_torque_st(U, sol.theta, q) == pytest.approx(turbine_torque_st(q.mu_max, q), rel=1e-10)
    assert sol.theta < p.theta_0


def test_mu0_not_saturated_on_configured_grid(p):
    # published claim (Sec. Operating modes): mu_0(U) does not saturate for the allowed U
    for gamma in np.linspace(0.02, 1.6, 40):
        assert solve_balance(gamma * p.U_nom, p).saturated == ""
