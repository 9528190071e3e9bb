"""hpu.model.equations.rhs against the independently written plain-numpy reference (hpu.crosscheck.reference)."""

import numpy as np
import pytest

from hpu.analysis.balance import solve_balance
from hpu.config import load_config
from hpu.crosscheck.reference import flux_system, rhs_reference
from hpu.model.equations import pack, rhs, steady_state
from hpu.model.params import build_parameters

READINGS = [
    {},
    {"model.reading.flux": "printed"},
    {"model.reading.deadband": "respected"},
    {"model.reading.governor_form": "printed"},
    {"model.reading.inertia": "base_power"},
]


def _states(p, rng):
    """Equilibria, perturbed states (inside and outside the deadband, near the stops), the paper's start."""
    out = [np.array([0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])]
    for gamma in (1.0, 0.89, 0.7):
        U = gamma * p.U_nom
        mu_0 = solve_balance(U, p).mu_0
        x = steady_state(U, 0.0, mu_0, p)
        out.append(x)
        for _ in range(4):
            y = x * (1 + 0.05 * rng.standard_normal(9))
            y[0] = rng.uniform(-3, 3)
            y[1] = rng.choice([2e-4, -2e-4, 0.02, -0.05])  # inside / outside the deadband z/2 = 1e-3
            y[8] = rng.choice([0.01, -0.01, -mu_0 - 0.01, 0.9 - mu_0])  # incl. beyond the stroke stops
            out.append(y)
    return out


def _term_scale(x, U, mu_0, p):
    """Sum of the magnitudes of the terms of each component: the size of its round-off."""
    th, s, Q, pd, pq, pr, prd, prq, mu_D = x
    A, B = flux_system(p)
    i_d, E_q, E_rq = np.linalg.solve(A, [pd, pr, prd])
    i_q, E_rd = np.linalg.solve(B, [pq, prq])
    cond = np.linalg.cond(A) + np.linalg.cond(B)
    mu = mu_0 + mu_D
    w0 = p.omega_0
    M_T = p.k * Q**3 / (p.C**2 * mu**2 * w0**2 * abs(1 + s))
    return cond * np.array(
        [
            w0 * abs(s) + 1e-300,
            (abs(M_T) + abs(pd * i_q) + abs(pq * i_d)) / p.T_J + 1e-300,
            p.S / (p.l * p.rho) * (p.p_u + p.p_l + Q**2 / (p.C**2 * mu**2)),
            w0 * (abs(1 + s) * abs(pq) + p.r * abs(i_d) + U),
            w0 * (abs(1 + s) * abs(pd) + p.r * abs(i_q) + U),
            (p.E_r + abs(E_q) + abs(pd) + abs(pr) + abs(prd)) / p.T_r,
            (abs(E_rq) + abs(pd) + abs(pr) + abs(prd)) / p.T_rd,
            (abs(E_rd) + abs(pq) + abs(prq)) / p.T_rq,
            (p.sigma * abs(s) + abs(mu_D) + p.rho_c + mu_0) / p.T_c,
        ]
    )


@pytest.mark.parametrize("overrides", READINGS, ids=[",".join(o) or "default" for o in READINGS])
def test_rhs_equals_reference_to_round_off(overrides):
    p = build_parameters(load_config(overrides=overrides))
    P = pack(p)
    rng = np.random.default_rng(4)
    for x in _states(p, rng):
        for gamma in (1.0, 0.89):
            U = gamma * p.U_nom
            mu_0 = solve_balance(U, p).mu_0
            f = rhs(x, U, mu_0, P)
            g = rhs_reference(x, U, mu_0, p)
            # round-off: a few ulps of the terms of each component, times the condition of the flux solve
            tol = 8 * np.finfo(float).eps * _term_scale(x, U, mu_0, p)
            assert np.all(np.abs(f - g) <= tol), (x, (f - g) / tol)
