"""Periodic orbits: shooting, Floquet multipliers, continuation (hpu.analysis.cycles)."""

from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hpu.analysis.cycle_branch import Continuation, cycles_at_gammas
from hpu.analysis.cycles import Solver, continue_branch, cycle_near_hopf, newton_orbit
from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.integrator import flow_and_monodromy, integrate
from hpu.analysis.operating import operating_point
from hpu.config import load_config
from hpu.model.equations import pack, rhs
from hpu.model.params import build_parameters
from hpu.report.audit import published_claims

from .conftest import HOPF_STEPS, RESIDUAL_TOL

CLAIMS = published_claims(Path(__file__).parents[1] / "paper" / "published.yaml")  # the manifest


@pytest.fixture(scope="module")
def setup():
    config = load_config()
    p = build_parameters(config)
    return config, p, pack(p), Solver.from_config(config["analysis"]["solver"])


@pytest.fixture(scope="module")
def orbit_B(setup):
    """The cycle at point B (gamma = 0.89): the branch continued from the Hopf points, corrected at 0.89."""
    config, p, P, solver = setup
    (o,) = cycles_at_gammas(p, solver, Continuation.from_config(config["analysis"]), [0.89])
    assert o is not None
    return o


def test_cycle_at_B_is_periodic_with_trivial_multiplier(orbit_B, setup):
    _, p, P, solver = setup
    o = orbit_B
    assert o.status == "ok", o.reason
    assert o.residual <= 1e-8
    near_one = np.abs(o.multipliers - 1.0)
    assert np.sum(near_one <= 1e-6) == 1, o.multipliers
    assert o.amplitude_s > 1e-3  # a genuine oscillation, not the equilibrium


def test_cycle_at_B_periodic_by_independent_integrator(orbit_B, setup):
    """SciPy's DOP853 over one period returns to x0 (independent of the compiled DOPRI5)."""
    _, p, P, solver = setup
    o = orbit_B
    sol = solve_ivp(
        lambda t, x: rhs(x, o.U, o.mu_0, P), (0, o.T), o.x0, method="DOP853", rtol=1e-12, atol=1e-12 * solver.scale
    )
    assert np.max(np.abs((sol.y[:, -1] - o.x0) / solver.scale)) <= 1e-8


def test_monodromy_against_finite_differences(orbit_B, setup):
    _, p, P, solver = setup
    o = orbit_B
    _, M, _, _ = flow_and_monodromy(o.x0, o.T, o.U, o.mu_0, P, 1e-11, 1e-11 * solver.scale)
    S = solver.scale
    for j in (1, 3, 8):
        h = 1e-5 * S[j]
        xp, xm = o.x0.copy(), o.x0.copy()
        xp[j] += h
        xm[j] -= h
        yp, _, _ = integrate(xp, o.T, o.U, o.mu_0, P, 1e-12, 1e-12 * S)
        ym, _, _ = integrate(xm, o.T, o.U, o.mu_0, P, 1e-12, 1e-12 * S)
        fd = (yp - ym) / (2 * h)
        assert np.allclose(fd * S[j] / S, M[:, j] * S[j] / S, rtol=1e-4, atol=1e-5)


def test_hopf_points_are_sign_changes_of_the_critical_real_part(setup):
    _, p, P, _ = setup
    hopf = find_hopf_points(p, np.linspace(0.8, 0.95, 31), xtol=1e-10, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
    assert len(hopf) == 2

    def lam(g):  # the rightmost complex pair at the closed-form operating point, by plain eigvals
        ev = np.linalg.eigvals(operating_point(g, p).jacobian())
        return max(ev[ev.imag > 0], key=lambda e: e.real)

    for h in hopf:
        assert lam(h.gamma - 1e-6).real * lam(h.gamma + 1e-6).real < 0
        assert h.omega == pytest.approx(lam(h.gamma).imag, rel=1e-6)


def test_branch_joins_the_two_hopf_points(setup):
    """Continuation from the first Hopf point ends at the second with amplitude -> 0 (the configured steps)."""
    config, p, P, solver = setup
    cc = config["analysis"]["cycles"]
    g1, g2 = (
        h.gamma
        for h in find_hopf_points(p, np.linspace(0.8, 0.95, 31), xtol=1e-10, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
    )
    o1, o2 = cycle_near_hopf(g1, p, solver, 0.05), cycle_near_hopf(g1, p, solver, 0.1)
    br = continue_branch(o1, o2, p, solver, cc["ds"], cc["max_points"], (0.5, 1.3), 1e-4, cc["weight_gamma"])
    ok = [o for o in br if o.status == "ok"]
    assert len(ok) == len(br)
    last = ok[-1]
    peak = max(o.amplitude_s for o in ok)
    assert abs(last.gamma - g2) < 1e-3
    assert last.amplitude_s < 0.25 * peak
    assert all(g1 - 1e-4 <= o.gamma <= g2 + 1e-4 for o in ok)


def test_amplitude_converged_when_tolerance_halved(orbit_B, setup):
    _, p, P, solver = setup
    o = orbit_B
    h = newton_orbit(o.x0, o.T, o.gamma, p, solver.halved(), P=P)
    assert abs(h.amplitude_s - o.amplitude_s) / o.amplitude_s < 1e-4
    assert abs(h.amplitude_theta - o.amplitude_theta) / o.amplitude_theta < 1e-4


NOT_PEAK = (
    "not reproduced: with the default readings the amplitude peaks mid-way between the "
    "Hopf points, not at gamma = 0.89 (audit claim amplitude_peak in the report)"
)


@pytest.mark.xfail(strict=True, reason=NOT_PEAK)
def test_amplitude_peak_gamma_against_published(setup):
    config, p, P, solver = setup
    g1 = find_hopf_points(p, np.linspace(0.8, 0.95, 31), xtol=1e-10, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)[0].gamma
    o1, o2 = cycle_near_hopf(g1, p, solver, 0.05), cycle_near_hopf(g1, p, solver, 0.1)
    br = continue_branch(o1, o2, p, solver, 0.025, 300, (0.5, 1.3), 1e-4, 0.01)
    peak = max((o for o in br if o.status == "ok"), key=lambda o: o.amplitude_s)
    pub = CLAIMS["amplitude_peak"]
    assert abs(peak.gamma - pub["value"]) <= pub["tolerance"]
