"""The faithful model with a quasi-steady stator (hpu.analysis.quasi_steady), against independent computations.

* the reduced matrix of a stator block decoupled from the rest is the rest;
* at a gamma inside the window, the stage's critical pair of the reduced linearisation is that of
  the Schur complement built by hand from the full Jacobian's blocks (named by state), and of the
  finite eigenvalues of the pencil (J, E) with E = diag(1, ..., 0 at the stator fluxes): the DAE
  whose stator equations are algebraic, with no Schur complement at all;
* the stage's full-model Hopf points are those of the one Hopf search, its reduced Hopf points
  are where the reduced scan changes sign, and its macros say whether the window survives.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import scipy.linalg

from hpu.analysis.hopf import hopf_points, sign_changes
from hpu.analysis.operating import critical_mode, operating_point
from hpu.analysis.quasi_steady import quasi_steady_tables, reduced_jacobian
from hpu.analysis.sweeps import gamma_grid
from hpu.config import apply_overrides
from hpu.model.params import build_parameters
from hpu.model.states import STATE_NAMES
from hpu.report.mechanism import quasi_steady_macros

FAST = [STATE_NAMES.index("psi_d"), STATE_NAMES.index("psi_q")]
SLOW = [i for i in range(len(STATE_NAMES)) if i not in FAST]


@pytest.fixture(scope="module")
def tables(base_config):
    return quasi_steady_tables(base_config)


def test_a_decoupled_stator_block_leaves_the_other_block():
    rng = np.random.default_rng(7)
    J = rng.normal(size=(9, 9))
    J[np.ix_(SLOW, FAST)] = 0.0  # the other states do not see the stator: A_xz = 0
    assert np.array_equal(reduced_jacobian(J), J[np.ix_(SLOW, SLOW)])
    J = rng.normal(size=(9, 9))
    J[np.ix_(FAST, SLOW)] = 0.0  # the stator does not see the other states: A_zx = 0
    assert np.array_equal(reduced_jacobian(J, omega_1=True), J[np.ix_(SLOW, SLOW)])


def _pencil_critical(J):
    """The rightmost finite eigenvalue with Im > 0 of J v = lambda E v, E = 1 except 0 at the stator fluxes."""
    E = np.eye(len(J))
    E[FAST, FAST] = 0.0
    ev = scipy.linalg.eig(J, E, right=False)
    ev = ev[np.isfinite(ev)]
    return critical_mode(ev).eigenvalue


@pytest.mark.parametrize("model", ["quasi_steady", "quasi_steady_omega_1"])
def test_the_reduced_pair_is_the_schur_complement_and_the_dae(base_config, tables, model):
    st = base_config["analysis"]["stability"]
    full_hopf = [h["gamma"] for h in tables["hopf"] if h["model"] == "full"]
    grid = gamma_grid(st["hopf"]["gamma_grid"])
    gamma = float(grid[np.argmin(np.abs(grid - 0.5 * (full_hopf[0] + full_hopf[-1])))])  # a grid point in the window
    p = build_parameters(apply_overrides(base_config, {"model.variant": "faithful"}))
    J = operating_point(gamma, p, residual_tol=st["residual_tol"]).jacobian()
    if model == "quasi_steady_omega_1":
        J[FAST, STATE_NAMES.index("s")] = 0.0  # omega = 1 in the stator's speed voltages
    A = J[np.ix_(SLOW, SLOW)] - J[np.ix_(SLOW, FAST)] @ np.linalg.inv(J[np.ix_(FAST, FAST)]) @ J[np.ix_(FAST, SLOW)]
    by_hand, dae = critical_mode(A).eigenvalue, _pencil_critical(J)
    assert dae == pytest.approx(by_hand, rel=1e-9)
    scan = pd.DataFrame(tables["scan"])
    row = scan[(scan["model"] == model) & (scan["gamma"] == gamma)].iloc[0]
    assert complex(row["re"], row["im"]) == pytest.approx(by_hand, rel=1e-9)
    assert row["abscissa_re"] == pytest.approx(max(np.linalg.eigvals(A).real), rel=1e-9)


def test_the_hopf_points_are_the_hopf_search_and_the_sign_changes(base_config, tables):
    st = base_config["analysis"]["stability"]
    p = build_parameters(apply_overrides(base_config, {"model.variant": "faithful"}))
    grid = gamma_grid(st["hopf"]["gamma_grid"])
    full = [h["gamma"] for h in tables["hopf"] if h["model"] == "full"]
    assert full == hopf_points(p, grid, st["hopf"]["xtol"], residual_tol=st["residual_tol"])
    assert len(full) >= 2  # the faithful window, whose survival is the question
    scan = pd.DataFrame(tables["scan"])
    for model in ("quasi_steady", "quasi_steady_omega_1"):
        s = scan[(scan["model"] == model) & scan["gamma"].isin(grid)].sort_values("gamma")
        n = sum(h["model"] == model for h in tables["hopf"])
        assert n == len(sign_changes(s["re"].to_numpy()))


def test_the_macros_say_whether_a_window_survives():
    g = np.linspace(0.8, 1.0, 5)
    scan = pd.DataFrame(
        {
            "model": ["full"] * 5 + ["quasi_steady"] * 5 + ["quasi_steady_omega_1"] * 5,
            "gamma": np.tile(g, 3),
            "re": [-1, 1, 2, 1, -1] + [-3, -2, -1, -2, -3] + [-1, 1, 2, 1, -1],
            "freq_Hz": np.arange(15.0),
            "abscissa_re": [-1, 1, 2, 1, -1] + [-3, -2, -1, -2, -3] + [-1, 1, 2, 1, -1],
        }  # fmt: skip
    )
    hopf = pd.DataFrame({"model": ["full", "full", "quasi_steady_omega_1", "quasi_steady_omega_1"],
                         "gamma": [0.82, 0.97, 0.83, 0.96]})  # fmt: skip
    m = quasi_steady_macros(scan, hopf)
    assert (m["qs_survives"], m["qs_n_hopf"], m["qs_window_max_re"], m["qs_window_max_re_freq"]) == ("no", 0, -1.0, 7.0)
    assert m["qs_verdict"].startswith("vanishes")
    assert (m["qs_omega_1_survives"], m["qs_omega_1_gamma_low"], m["qs_omega_1_gamma_high"]) == ("yes", 0.83, 0.96)
    assert m["qs_omega_1_verdict"].startswith("survives")
