"""The (gamma, T_c) map: one row against the Hopf points found independently."""

import numpy as np

from hpu.analysis.cycle_branch import Continuation
from hpu.analysis.cycles import Solver
from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.map2d import map_row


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
