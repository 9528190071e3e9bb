"""All equilibria per gamma (Sec. "Local analysis"): residuals, counts."""

import numpy as np
import pytest

from hpu.analysis.balance import solve_balance
from hpu.analysis.equilibria import find_equilibria
from hpu.analysis.operating import refine, relative_residual
from hpu.config import load_config
from hpu.model.equations import pack, rhs, steady_state
from hpu.model.params import build_parameters

from .conftest import RESIDUAL_TOL


@pytest.fixture(scope="module")
def p():
    return build_parameters(load_config())


GAMMAS = [0.02, 0.1, 0.5, 0.7, 0.8, 0.88, 1.0, 1.3, 1.6]


def _count_by_full_rhs(gamma, p, n=20000):
    """Independent count: sign changes over theta of the s-equation of the full rhs at the steady state."""
    U = gamma * p.U_nom
    mu_0 = solve_balance(U, p).mu_0
    P = pack(p)
    th = np.linspace(0.0, 2 * np.pi, n, endpoint=False) + 1e-7
    f = np.array([rhs(steady_state(U, t - p.theta_0, mu_0, p), U, mu_0, P)[1] for t in th])
    return int(np.sum(np.sign(f) != np.sign(np.roll(f, -1))))


@pytest.mark.parametrize("gamma", GAMMAS)
def test_residual_and_count(p, gamma):
    eqs = find_equilibria(gamma, p, tol=RESIDUAL_TOL)
    assert 0 <= len(eqs) <= 4
    assert len(eqs) == _count_by_full_rhs(gamma, p)
    P = pack(p)
    for e in eqs:
        assert e.status == "ok"
        assert e.residual <= 1e-10
        assert relative_residual(e.x, e.U, e.mu_0, P) <= 1e-10
        assert 0.0 <= e.theta < 2 * np.pi
    assert eqs[0].theta == pytest.approx(p.theta_0, abs=1e-12)


def test_relative_residual_detects_a_non_equilibrium(p):
    U = p.U_nom
    mu_0 = solve_balance(U, p).mu_0
    x = steady_state(U, 0.0, mu_0, p)
    x[3] *= 1.001
    assert relative_residual(x, U, mu_0, pack(p)) > 1e-5


def test_refinement_repairs_a_perturbed_state(p):
    U = 0.88 * p.U_nom
    mu_0 = solve_balance(U, p).mu_0
    x_true = steady_state(U, 0.0, mu_0, p)
    x0 = x_true * (1 + 1e-4 * np.arange(1, 10) / 9)
    x, res, it = refine(x0, U, mu_0, pack(p), tol=RESIDUAL_TOL)
    assert res <= 1e-10 and it >= 1
    # a residual of 1e-10 leaves theta_D within ~cond * 1e-10; iterate to round-off to compare states
    x, res, it = refine(x0, U, mu_0, pack(p), tol=1e-15)
    assert np.allclose(x, x_true, rtol=1e-9, atol=1e-10)


@pytest.mark.parametrize("gamma", [0.6, 0.88, 1.0, 1.3])
def test_printed_putative_points(p, gamma):
    # published: "the rest three equilibria states are always unstable" holds at the putative points
    # built from the printed closed forms alone, which are not equilibria of the model
    from hpu.analysis.equilibria import printed_putative_equilibria

    pts = printed_putative_equilibria(gamma, p)
    assert len(pts) == 4
    assert all(e["residual"] > 1e-3 for e in pts)
    assert all(e["eigenvalues"].real.max() > 0 for e in pts if e["index"] > 0)
    # while at the refined equilibria the one near theta_0 + pi is stable
    eqs = find_equilibria(gamma, p, tol=RESIDUAL_TOL)
    near_pi = min(eqs[1:], key=lambda e: abs(e.theta - (p.theta_0 + np.pi)))
    assert near_pi.stable
