"""Flux equations (equation_flux) and the paper's closed-form inverses (Sec. "Local analysis")."""

import numpy as np
import pytest

from hpu.model.flux import closed_form_matrices, flux_matrices, paper_closed_form_inverse

X = dict(x_d=1.58, x_q=0.97, x_ad=1.396, x_aq=0.786, x_r=1.6946, x_rd=1.6155, x_rq=0.9361)


def _closed():
    return closed_form_matrices(paper_closed_form_inverse(**X))


def test_closed_forms_invert_the_closed_form_reading():
    D, Q = flux_matrices(*X.values(), "closed_form")
    D_cf, Q_cf = _closed()
    np.testing.assert_allclose(D_cf @ D, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(Q_cf @ Q, np.eye(2), atol=1e-12)


def test_closed_forms_do_not_invert_the_printed_reading():
    D, Q = flux_matrices(*X.values(), "printed")
    D_cf, Q_cf = _closed()
    assert np.abs(D_cf @ D - np.eye(3)).max() > 0.1
    assert np.abs(Q_cf @ Q - np.eye(2)).max() > 0.1


def test_printed_reading_as_printed():
    """Row psi_rd = x_ad^2/x_rd i_d + E_rq + x_ad/x_rd (E_q + E_rq), evaluated literally."""
    D, Q = flux_matrices(*X.values(), "printed")
    i_d, E_q, E_rq, i_q, E_rd = 0.3, 1.1, -0.2, 0.7, 0.05
    psi_rd = X["x_ad"] ** 2 / X["x_rd"] * i_d + E_rq + X["x_ad"] / X["x_rd"] * (E_q + E_rq)
    psi_rq = X["x_aq"] ** 2 / X["x_rq"] * i_q - E_rd - X["x_aq"] / X["x_rq"] * E_rd
    assert (D @ [i_d, E_q, E_rq])[2] == pytest.approx(psi_rd, rel=1e-14)
    assert (Q @ [i_q, E_rd])[1] == pytest.approx(psi_rq, rel=1e-14)


def test_unknown_reading():
    with pytest.raises(ValueError, match="model.reading.flux"):
        flux_matrices(*X.values(), "other")
