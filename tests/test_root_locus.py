"""Root loci tracked by eigenvector continuity, against independent computations.

* the tracks do not depend on the step: on a grid twice as fine, the eigenvalues of each track at
  the common gammas are the same (sorting by real part would swap the tracks where they cross);
* the critical track changes the sign of its real part between the grid neighbours of each Hopf
  point of :func:`hpu.analysis.hopf.find_hopf_points`, at the Hopf frequency;
* participation factors of each mode sum to 1.
"""

from __future__ import annotations

import numpy as np
import pytest

from hpu.analysis.hopf import find_hopf_points
from hpu.analysis.root_locus import root_locus

from .conftest import HOPF_STEPS, RESIDUAL_TOL


@pytest.fixture(scope="module")
def loci(params):
    coarse = root_locus(params, np.linspace(0.5, 1.2, 71), RESIDUAL_TOL)
    fine = root_locus(params, np.linspace(0.5, 1.2, 141), RESIDUAL_TOL)
    return coarse, fine


def test_tracks_do_not_depend_on_the_step(loci):
    coarse, fine = loci
    assert np.allclose(coarse["gamma"], fine["gamma"][::2])
    assert np.max(np.abs(coarse["eigenvalues"] - fine["eigenvalues"][::2])) < 1e-9


def test_the_critical_track_crosses_at_the_hopf_points(params, loci):
    _, fine = loci
    g, lam = fine["gamma"], fine["eigenvalues"]
    for h in find_hopf_points(params, np.linspace(0.5, 1.2, 141), xtol=1e-10, residual_tol=RESIDUAL_TOL, **HOPF_STEPS):
        k = int(np.searchsorted(g, h.gamma))
        j = fine["critical"][k]
        assert j == fine["critical"][k - 1]
        assert lam[k - 1, j].real * lam[k, j].real < 0
        assert abs(lam[k, j].imag) == pytest.approx(h.omega, rel=1e-3)


def test_participation_factors_sum_to_one(loci):
    _, fine = loci
    assert np.allclose(fine["participation"].sum(axis=1), 1.0)
