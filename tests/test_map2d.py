"""The (gamma, T_c) map: one row against the Hopf points found independently."""

import dataclasses

import numpy as np
import pytest

from hpu.analysis.cycle_branch import Continuation
from hpu.analysis.cycles import Solver
from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.map2d import map_row, map_rows, row_blocks

from .conftest import HOPF_STEPS, RESIDUAL_TOL


def test_row_is_unstable_exactly_between_the_hopf_points(base_config, params):
    gammas = np.linspace(0.84, 0.92, 17)
    an = base_config["analysis"]
    solver, cont = Solver.from_config(an["solver"]), Continuation.from_config(an)
    rows = map_row(params, params.T_c, gammas, solver, cont)
    hopf = find_hopf_points(params, np.linspace(0.8, 0.95, 31), xtol=1e-6, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)
    g1, g2 = sorted(h.gamma for h in hopf)
    for r in rows:
        assert r["status"] == "ok"
        inside = g1 < r["gamma"] < g2
        assert r["stable"] is (not inside), r
        if inside:
            assert r["amplitude_s"] > 0
        else:
            assert r["amplitude_s"] == 0.0


def test_warm_started_row_equals_the_cold_one(base_config, params):
    """A row warm-started from the row before it (map_rows) finds the orbits a cold row finds:
    same classes; where both shot the orbit at the grid gamma, amplitudes equal to 1e-6 relative:
    both are converged to newton_tol = 1e-9 (scaled residual or step) from different starts, and
    the orbit moves by the residual times 1 / (1 - mu_2), with mu_2 the largest non-trivial Floquet
    multiplier (0.9986-0.9999 on the default branch, results/cycles/amplitude.csv: up to 1000x)."""
    gammas = np.linspace(0.85, 0.905, 5)  # both Hopf points inside, as on the map's grid
    an = base_config["analysis"]
    solver, cont = Solver.from_config(an["solver"]), Continuation.from_config(an)
    # a cold row's branch only gives the starts of the shooting at the grid gammas, so a coarse one
    # will do (ds 0.1, at most 60 orbits: 14 s; the default ds = 0.025 takes 90 s at T_c + 0.1)
    cont = dataclasses.replace(cont, ds=0.1, max_points=60)
    T_cs = [params.T_c, params.T_c + 0.1]
    warm = map_rows(params, T_cs, gammas, solver, cont)[len(gammas) :]
    cold = map_row(params, T_cs[1], gammas, solver, cont)
    assert any(r["stable"] is False for r in cold)
    shot = 0
    for w, c in zip(warm, cold, strict=True):
        assert (w["stable"], w["status"], w["n_hopf"]) == (c["stable"], c["status"], c["n_hopf"])
        if w["stable"] is False and w["reason"] == c["reason"] == "":
            shot += 1
            for key in ("amplitude_s", "amplitude_theta"):
                assert abs(w[key] - c[key]) <= 1e-6 * abs(c[key]), (w, c)
    assert shot >= 3


def test_row_blocks_are_consecutive_and_cover_the_rows_once():
    blocks = [row_blocks(100, 7, k) for k in range(7)]
    assert sum(blocks, []) == list(range(100))
    assert all(b == list(range(b[0], b[-1] + 1)) for b in blocks)
    assert max(map(len, blocks)) - min(map(len, blocks)) <= 1
    with pytest.raises(ValueError, match=r"analysis.map2d.chunks: chunk 7 is outside 0..6"):
        row_blocks(100, 7, 7, "analysis.map2d.chunks")
