"""The (gamma, T_c) map: chunking, and one row against the Hopf points found independently."""

import numpy as np
import pytest

from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.map2d import chunk_rows, map_row


def test_chunks_partition_the_rows():
    rows = sorted(i for c in range(3) for i in chunk_rows(10, 3, c))
    assert rows == list(range(10))
    with pytest.raises(ValueError, match="analysis.map2d.chunks"):
        chunk_rows(10, 3, 3)


def test_row_is_unstable_exactly_between_the_hopf_points(base_config, params):
    gammas = np.linspace(0.84, 0.92, 17)
    rows = map_row(base_config, params, params.T_c, gammas)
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
