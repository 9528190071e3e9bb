"""The (gamma, T_c) map: one row against the Hopf points found independently."""

import numpy as np

from hpu.analysis.cycle_branch import Continuation
from hpu.analysis.cycles import Solver
from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.map2d import map_row, map_rows


def test_row_is_unstable_exactly_between_the_hopf_points(base_config, params):
    gammas = np.linspace(0.84, 0.92, 17)
    an = base_config["analysis"]
    solver, cont = Solver.from_config(an["solver"]), Continuation.from_config(an["cycles"])
    rows = map_row(params, params.T_c, gammas, solver, cont)
    hopf = find_hopf_points(params, np.linspace(0.8, 0.95, 31))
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
    same classes; where both shot the orbit at the grid gamma, amplitudes equal to 1e-8 relative
    (orbits converged to newton_tol = 1e-9 in scaled units, from different starts)."""
    gammas = np.linspace(0.86, 0.895, 5)
    an = base_config["analysis"]
    solver, cont = Solver.from_config(an["solver"]), Continuation.from_config(an["cycles"])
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
                assert abs(w[key] - c[key]) <= 1e-8 * abs(c[key]), (w, c)
    assert shot >= 3
