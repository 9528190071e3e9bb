"""Batched ensembles and event-terminated runs (hpu.analysis.ensemble)."""

import numpy as np
import pytest

from hpu.analysis.ensemble import integrate_batch, resume_batch, run_to_answer, section_ptp
from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.integrator import integrate
from hpu.analysis.operating import operating_point
from hpu.analysis.transient import classify_end, equilibria
from hpu.config import load_config
from hpu.model.equations import jacobian, pack
from hpu.model.params import build_parameters

from .conftest import HOPF_STEPS, RESIDUAL_TOL

CONFIG = load_config()
SCALE = np.asarray(CONFIG["analysis"]["solver"]["state_scale"], float)
CLASSIFY = CONFIG["analysis"]["transients"]["classify"]
EVENTS = CONFIG["analysis"]["cycles"]["hidden"]["events"]
RTOL = 1e-8


@pytest.fixture(scope="module")
def p():
    return build_parameters(CONFIG)


def _starts(p, gamma, offsets):
    op = operating_point(gamma, p)
    X0 = np.repeat(op.x[None, :], len(offsets), axis=0)
    X0[:, 1] += offsets
    return op, X0


def test_batch_equals_serial_runs(p):
    """Each run of a batch, on two threads, is the serial run bit for bit (states, dense output, steps)."""
    op, X0 = _starts(p, 0.8775, [0.05, 0.01, -0.02])
    P = np.stack([pack(p), pack(p.replace(T_c=5.5)), pack(p)])
    U = np.array([op.U, op.U, 0.95 * op.U])
    t_out = np.linspace(15.0, 20.0, 51)
    X, Y, infos = integrate_batch(X0, 20.0, U, op.mu_0, P, RTOL, RTOL * SCALE, t_out, threads=2)
    for k in range(3):
        x, Yk, info = integrate(X0[k], 20.0, U[k], op.mu_0, P[k], RTOL, RTOL * SCALE, t_out=t_out)
        assert np.array_equal(X[k], x) and np.array_equal(Y[k], Yk)
        assert infos[k] == info


def test_resumed_runs_continue_as_uninterrupted(p):
    """Pausing at 7 s and 13 s and resuming gives the uninterrupted run's steps and end state exactly."""
    op, X0 = _starts(p, 0.8775, [0.05, 0.001])
    x_ref = [integrate(x0, 20.0, op.U, op.mu_0, pack(p), RTOL, RTOL * SCALE) for x0 in X0]
    X, T, H, n = X0, np.zeros(2), np.zeros(2), np.zeros(2, dtype=int)
    for t_stop in (7.0, 13.0, 20.0):
        X, _, H, T, info = resume_batch(X, T, H, t_stop, 20.0, op.U, op.mu_0, pack(p), RTOL, RTOL * SCALE)
        n += info["n_steps"]
    for k in range(2):
        assert np.array_equal(X[k], x_ref[k][0])
        assert n[k] == x_ref[k][2]["n_steps"]


def test_section_ptp_of_a_sine():
    """The refined peaks of a sampled sine give its peak-to-peak to ~1e-8 (the samples alone to ~1e-3)."""
    t = np.linspace(0.0, 4.0, 2001)
    s = 0.12 * np.sin(2 * np.pi * t / 0.4237 + 0.3)
    assert abs(section_ptp(s) - 0.24) < 1e-8 * 0.24
    assert np.isnan(section_ptp(np.linspace(0, 1, 50)))


def _classes(p, gamma, X0, t_end, events):
    P = pack(p)
    op = operating_point(gamma, p)
    found = equilibria(gamma, p, residual_tol=RESIDUAL_TOL)
    eqs = [(e["x"], e["max_re"]) for e in found]
    res = run_to_answer(X0, t_end, op.U, op.mu_0, P, RTOL, RTOL * SCALE, [eqs] * len(X0), SCALE, p.theta_0,
                        CLASSIFY["osc_tol"], CLASSIFY["eq_tol"], events=events, threads=2)  # fmt: skip
    rows = [classify_end(r["X"], gamma, p, SCALE, 401, CLASSIFY["osc_tol"], CLASSIFY["eq_tol"], found) for r in res]
    return [(r["settled"], round(float(np.nan_to_num(r["equilibrium_theta"], nan=-1.0)), 6)) for r in rows], res


def _near_hopf_gammas(p):
    """gamma on both sides of both Hopf points where the critical real part is about +-1e-3."""
    out = []
    for h in find_hopf_points(p, np.linspace(0.80, 0.96, 33), xtol=1e-6, residual_tol=RESIDUAL_TOL, **HOPF_STEPS):
        dg = 1e-3 / abs(h.dRe_dgamma)
        out += [h.gamma - dg, h.gamma + dg]
    return out


@pytest.mark.parametrize("case", ["present", "hopf"])
def test_event_termination_keeps_the_classification(p, case):
    """Stopping when the answer is known gives the class of the fixed-length run (t_end = 3000 s):
    starts from the present case set (settling at gamma = 0.85, the cycle at 0.8775), and small
    offsets near both Hopf points, where real parts ~1e-3 decay or grow over the whole run."""
    if case == "present":  # starts of the hidden search: s offsets, and along the least stable eigenvector
        cases = [(0.92, [1e-3, 5e-2], False), (0.8775, [5e-2], True)]
    else:
        cases = [(g, [1e-3, 1e-2], False) for g in _near_hopf_gammas(p)]
        assert len(cases) == 4
    stopped_early = 0
    for gamma, offsets, along_eigvec in cases:
        op, X0 = _starts(p, gamma, offsets)
        if along_eigvec:
            ev, V = np.linalg.eig(jacobian(op.x, op.U, op.mu_0, pack(p)))
            v = V[:, int(np.argmax(ev.real))].real
            X0 = op.x + np.outer(offsets, v / v[1])
        fixed, _ = _classes(p, gamma, X0, 3000.0, None)
        events, res = _classes(p, gamma, X0, 3000.0, EVENTS)
        assert events == fixed, (gamma, [r["criterion"] for r in res])
        stopped_early += sum(r["t_stop"] < 3000.0 for r in res)
    if case == "present":
        assert stopped_early == 3  # these answers are known well before t_end
