"""Hopf points and the first Lyapunov coefficient."""

from pathlib import Path

import numpy as np
import pytest

from hpu.audit import published_claims
from hpu.config import load_config
from hpu.hopf import critical_real_part, find_hopf_points, lyapunov_coefficient, multilinear_forms
from hpu.params import build_parameters

PUBLISHED = Path(__file__).resolve().parents[1] / "paper" / "published.yaml"


def _normal_form_jac(a, omega):
    def jac(x):
        X, Y = x[0], x[1]
        r2 = X * X + Y * Y
        J = np.zeros((len(x), len(x)))
        J[:2, :2] = [[a * (r2 + 2 * X * X), -omega + 2 * a * X * Y], [omega + 2 * a * X * Y, a * (r2 + 2 * Y * Y)]]
        if len(x) > 2:
            J[2, 2] = -3.0
            J[2, 0] = 1.0  # a linear coupling into a stable direction
        return J

    return jac


@pytest.mark.parametrize("a, omega, n", [(-1.0, 1.0, 2), (0.5, 2.0, 2), (-1.0, 1.0, 3)])
def test_l1_of_normal_form(a, omega, n):
    # x' = -omega y + a x r^2, y' = omega x + a y r^2: z' = i omega z + a z |z|^2 with z = x + i y.
    # With q normalised to <q, q> = 1, z = sqrt(2) w, so c1 = 2a and l1 = 2a/omega.
    jac = _normal_form_jac(a, omega)
    x0 = np.zeros(n)
    B, C = multilinear_forms(jac, x0, 1e-3)
    l1, q, om = lyapunov_coefficient(jac(x0), B, C)
    assert om == pytest.approx(omega)
    if n == 2:
        assert l1 == pytest.approx(2 * a / omega, rel=1e-6)
    else:
        assert np.sign(l1) == np.sign(a)


@pytest.fixture(scope="module")
def hopf():
    p = build_parameters(load_config())
    return p, find_hopf_points(p, np.linspace(0.8, 0.95, 31))


def test_default_interval_against_published(hopf):
    _, hps = hopf
    pub = published_claims(PUBLISHED)["interval_lsq_rh"]
    assert len(hps) == 2
    assert hps[0].gamma == pytest.approx(pub["value"][0], abs=pub["tolerance"][0])
    assert hps[1].gamma == pytest.approx(pub["value"][1], abs=pub["tolerance"][1])


def test_hopf_points_are_crossings(hopf):
    p, hps = hopf
    for hp in hps:
        re, im = critical_real_part(hp.gamma, p)
        assert abs(re) < 1e-6 * abs(hp.dRe_dgamma) * 10  # |Re| <= |slope| * 1e-5: the root is within 1e-5 in gamma
        assert im == pytest.approx(hp.omega)
        assert hp.period == pytest.approx(2 * np.pi / hp.omega)
        assert critical_real_part(hp.gamma - 1e-4, p)[0] * critical_real_part(hp.gamma + 1e-4, p)[0] < 0
    assert hps[0].dRe_dgamma > 0 > hps[1].dRe_dgamma


def test_l1_is_step_converged(hopf):
    from hpu.hopf import hopf_point_at

    p, hps = hopf
    for hp in hps:
        a = hopf_point_at(hp.gamma, p, h_forms=1e-3).l1
        b = hopf_point_at(hp.gamma, p, h_forms=1e-4).l1
        assert a == pytest.approx(b, rel=1e-3)
