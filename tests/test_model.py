"""The model core: system (model), its equilibrium formulas, and the complex-step Jacobian."""

import itertools

import numpy as np
import pytest

from hpu.analysis.balance import solve_balance
from hpu.model.equations import (
    d_rhs_d_U,
    jacobian,
    pack,
    rhs,
    steady_currents,
    steady_currents_printed,
    steady_state,
)
from hpu.model.params import build_parameters
from hpu.model.states import N_STATES

from .conftest import with_reading

READINGS = [
    dict(flux=f, deadband=d, inertia=i)
    for f, d, i in itertools.product(
        ("printed", "closed_form"), ("respected", "neglected"), ("J", "J_omega_0", "base_power")
    )
]


@pytest.mark.parametrize("reading", READINGS, ids=lambda r: "-".join(r.values()))
@pytest.mark.parametrize("gamma", [1.0, 0.89, 0.7, 0.3])
def test_steady_state_is_an_equilibrium(config, reading, gamma):
    """The 'equilibrium points' formulas with mu_0 from the balance equation make the RHS vanish."""
    p = build_parameters(with_reading(config, **reading))
    P = pack(p)
    U = gamma * p.U_nom
    b = solve_balance(U, p)
    x = steady_state(U, 0.0, b.mu_0, p)
    f = rhs(x, U, b.mu_0, P)
    # relative to the size of the largest term of each equation
    terms = np.array([abs(p.omega_0 * x[1]) + 1, 1, 1, abs(p.omega_0 * U), abs(p.omega_0 * U), 1, 1, 1, 1])
    terms[1] = abs(p.k * x[2] ** 3 / (p.C**2 * b.mu_0**2 * p.omega_0**2)) / p.T_J
    terms[2] = p.S / (p.l * p.rho) * (p.p_u - p.p_l)
    terms[5] = p.E_r / p.T_r
    assert np.all(np.abs(f) <= 1e-10 * terms), f / terms


def test_steady_currents_solve_stator_equations(params):
    U, th = 15750.0, 0.5
    i_d, i_q = steady_currents(U, th, params)
    p = params
    assert -p.x_q * i_q - p.r * i_d + U * np.sin(th) == pytest.approx(0.0, abs=1e-9)
    assert p.x_d * i_d + p.E_r - p.r * i_q - U * np.cos(th) == pytest.approx(0.0, abs=1e-9)


def test_printed_i_q_differs_only_by_the_r_U_cos_term(params):
    U, th = 15750.0, 0.5
    i_d, i_q = steady_currents(U, th, params)
    j_d, j_q = steady_currents_printed(U, th, params)
    assert j_d == pytest.approx(i_d, rel=1e-14)
    det = params.r**2 + params.x_d * params.x_q
    assert j_q - i_q == pytest.approx(2 * params.r * U * np.cos(th) / det, rel=1e-12)


@pytest.mark.parametrize("reading", READINGS[:4], ids=lambda r: "-".join(r.values()))
def test_complex_step_jacobian_matches_central_differences(config, reading):
    """Independent check: central differences with a per-state relative step, away from the breakpoints."""
    p = build_parameters(with_reading(config, **reading))
    P = pack(p)
    U = 0.9 * p.U_nom
    b = solve_balance(U, p)
    x = steady_state(U, 0.0, b.mu_0, p)
    x = x + np.array([0.01, 0.004, 1.0, 30.0, -20.0, 5.0, 3.0, -2.0, 0.003])  # off the deadband plateau
    J = jacobian(x, U, b.mu_0, P)
    J_fd = np.empty_like(J)
    for k in range(N_STATES):
        h = 1e-6 * max(abs(x[k]), 1e-2)
        e = np.zeros(N_STATES)
        e[k] = h
        J_fd[:, k] = (rhs(x + e, U, b.mu_0, P) - rhs(x - e, U, b.mu_0, P)) / (2 * h)
    scale = np.abs(J).max(axis=1, keepdims=True)
    np.testing.assert_allclose(J / scale, J_fd / scale, atol=1e-7)


def test_d_rhs_d_U(params):
    P = pack(params)
    U = 15750.0
    b = solve_balance(U, params)
    x = steady_state(U, 0.0, b.mu_0, params)
    h = 1e-3
    fd = (rhs(x, U + h, b.mu_0, P) - rhs(x, U - h, b.mu_0, P)) / (2 * h)
    np.testing.assert_allclose(d_rhs_d_U(x, U, b.mu_0, P), fd, rtol=1e-7, atol=1e-12)
