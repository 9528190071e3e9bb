"""Hopf points and the first Lyapunov coefficient."""

from pathlib import Path

import numpy as np
import pytest

from hpu.analysis.cycles import Solver, cycle_near_hopf
from hpu.analysis.hopf import (
    HopfPoint,
    critical_real_part,
    find_hopf_points,
    lyapunov_coefficient,
    multilinear_forms,
    predicted_amplitude,
)
from hpu.config import load_config
from hpu.model.params import build_parameters
from hpu.model.states import STATE_NAMES
from hpu.report.audit import published_claims

from .conftest import HOPF_STEPS, RESIDUAL_TOL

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


def _embedded_planar(omega, alpha, g20, g11, g02, g21, T):
    """Jacobian of x' = T F(T^-1 x) in R^9, F = a planar Hopf system (complex form) plus stable modes.

    In y = T^-1 x: z = y_1 + i y_2 obeys z' = (alpha + i omega) z + g20/2 z^2 + g11 z zbar
    + g02/2 zbar^2 + g21/2 z^2 zbar; y_3..y_9 decay linearly (rates 1..7).
    """
    Ti = np.linalg.inv(T)

    def jac(x):
        y = Ti @ x
        z = y[0] + 1j * y[1]
        zb = np.conj(z)
        f_z = alpha + 1j * omega + g20 * z + g11 * zb + g21 * z * zb
        f_zb = g11 * z + g02 * zb + 0.5 * g21 * z * z
        d1, d2 = f_z + f_zb, 1j * (f_z - f_zb)  # dz'/dy_1, dz'/dy_2
        Jy = np.diag(-np.arange(-1.0, 8.0))
        Jy[:2, :2] = [[d1.real, d2.real], [d1.imag, d2.imag]]
        return T @ Jy @ Ti

    return jac


def _mixed_scale_transform(seed=3):
    """A random rotation with state scales 1e-3..1e4 (like the model's states)."""
    Q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((9, 9)))
    return np.diag(10.0 ** np.linspace(-3, 4, 9)) @ Q


@pytest.mark.parametrize(
    "omega, g20, g11, g02, g21",
    [(2.0, 0.0, 0.0, 0.0, -1.0 + 0.3j), (14.8, 0.4 - 0.2j, -0.3 + 0.5j, 0.25j, -0.6 - 0.1j), (0.7, 1.0, 1.0, 1.0, 0.5)],
)
def test_l1_against_planar_formula_in_9d(omega, g20, g11, g02, g21):
    """Eq. (3.20) in a 9-D system with scales 1e-3..1e4 against Kuznetsov's c1 of the planar complex form.

    With x = 2 Re(w q_y) in y (q_y = (1, -i, 0, ...)/2 gives z = w), l1 = Re c1 / omega with
    c1 = i/(2 omega) (g20 g11 - 2|g11|^2 - |g02|^2/3) + g21/2; renormalising the 9-D eigenvector
    q = T q_y / |T q_y| to <q, q> = 1 scales l1 by 1/|T q_y|^2.
    """
    T = _mixed_scale_transform()
    jac = _embedded_planar(omega, 0.0, g20, g11, g02, g21, T)
    c1 = 1j / (2 * omega) * (g20 * g11 - 2 * abs(g11) ** 2 - abs(g02) ** 2 / 3) + g21 / 2
    q_y = np.zeros(9, complex)
    q_y[:2] = [0.5, -0.5j]
    expected = c1.real / omega / np.linalg.norm(T @ q_y) ** 2
    x0 = np.zeros(9)
    B, C = multilinear_forms(jac, x0, 1e-2)
    l1, q, om = lyapunov_coefficient(jac(x0), B, C)
    assert om == pytest.approx(omega, rel=1e-12)
    assert l1 == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("scaled", [False, True])
def test_predicted_amplitude_exact_for_cubic_normal_form(scaled):
    """The cubic normal form z' = (alpha + i omega) z + g21/2 z |z|^2 has the exact cycle
    |z|^2 = -alpha / Re(g21/2); embedded in 9-D as above, state k oscillates with amplitude
    |z| |T_k1 - i T_k2|. predicted_amplitude (l1, q at alpha = 0) must give exactly that, also
    when l1 is computed in scaled coordinates x / s and q mapped back (as in first_lyapunov)."""
    omega, g21, alpha = 14.8, -0.08 + 0.02j, 1e-4
    T = _mixed_scale_transform()
    sc = np.maximum(np.abs(T[:, 0]), 1.0) if scaled else np.ones(9)
    jac_x = _embedded_planar(omega, 0.0, 0.0, 0.0, 0.0, g21, T)

    def jac(zs):  # Jacobian in the coordinates x / sc
        return jac_x(sc * zs) * sc[None, :] / sc[:, None]

    # in the raw coordinates <q, q> = 1 puts q on the large states, so T^-1 (h q) ~ 1e-4 h:
    # a larger step keeps the third differences above rounding (the forms are exact polynomials)
    B, C = multilinear_forms(jac, np.zeros(9), 1e-2 if scaled else 1.0)
    l1, q, om = lyapunov_coefficient(jac(np.zeros(9)), B, C)
    hp = HopfPoint(0.0, om, 2 * np.pi / om, 1.0, l1, "supercritical", "gain", np.zeros(9), sc * q)
    amp = predicted_amplitude(hp, alpha)
    r = np.sqrt(-alpha / (g21.real / 2))
    exact = r * np.abs(T[:, 0] - 1j * T[:, 1])
    np.testing.assert_allclose([amp[n] for n in STATE_NAMES], exact, rtol=1e-6)


@pytest.fixture(scope="module")
def hopf():
    p = build_parameters(load_config())
    return p, find_hopf_points(p, np.linspace(0.8, 0.95, 31), xtol=1e-6, residual_tol=RESIDUAL_TOL, **HOPF_STEPS)


def test_default_interval_against_published(hopf):
    _, hps = hopf
    pub = published_claims(PUBLISHED)["interval_lsq_rh"]
    assert len(hps) == 2
    assert hps[0].gamma == pytest.approx(pub["value"][0], abs=pub["tolerance"][0])
    assert hps[1].gamma == pytest.approx(pub["value"][1], abs=pub["tolerance"][1])


def test_hopf_points_are_crossings(hopf):
    p, hps = hopf
    for hp in hps:
        re, im = critical_real_part(hp.gamma, p, residual_tol=RESIDUAL_TOL)
        assert abs(re) < 1e-6 * abs(hp.dRe_dgamma) * 10  # |Re| <= |slope| * 1e-5: the root is within 1e-5 in gamma
        assert im == pytest.approx(hp.omega)
        assert hp.period == pytest.approx(2 * np.pi / hp.omega)
        assert (
            critical_real_part(hp.gamma - 1e-4, p, residual_tol=RESIDUAL_TOL)[0]
            * critical_real_part(hp.gamma + 1e-4, p, residual_tol=RESIDUAL_TOL)[0]
            < 0
        )
    assert hps[0].dRe_dgamma > 0 > hps[1].dRe_dgamma


def test_l1_is_step_converged(hopf):
    from hpu.analysis.hopf import hopf_point_at

    p, hps = hopf
    for hp in hps:
        h_transversal = HOPF_STEPS["h_transversal"]
        a = hopf_point_at(hp.gamma, p, h_transversal=h_transversal, h_forms=1e-3, residual_tol=RESIDUAL_TOL).l1
        b = hopf_point_at(hp.gamma, p, h_transversal=h_transversal, h_forms=1e-4, residual_tol=RESIDUAL_TOL).l1
        assert a == pytest.approx(b, rel=1e-3)


@pytest.mark.parametrize("epsilon", [1.0, 2.0])
def test_predicted_amplitude_matches_cycle_branch(hopf, epsilon):
    """Normal-form amplitude (l1, q at the Hopf point) against the cycle computed by shooting.

    hpu.analysis.cycles.cycle_near_hopf solves the periodic boundary-value problem with gamma free at a
    fixed amplitude epsilon (scaled units) along the critical eigenvector; alpha = Re lambda is
    then evaluated at the cycle's gamma. The normal form gives |w|^2 = -alpha / (omega l1) with a
    relative error O(alpha) (terms l2 |w|^4 and the gamma dependence of q, l1): here
    |w|^2 = -alpha / (omega l1) <= 7e-4 (alpha <= 6e-5, omega |l1| ~ 0.06-0.08), so the correction
    is of order 1e-3 (measured: 0.01-0.15 % for both points). The tolerance 1 % allows for it and
    for the gamma accuracy of the shooting Newton (1e-9 in scaled units); the missing factor omega
    in |w|^2 would be off by sqrt(omega) = 3.85.
    """
    p, hps = hopf
    config = load_config()
    solver = Solver.from_config(config["analysis"]["solver"])
    for hp in hps:
        o = cycle_near_hopf(hp.gamma, p, solver, epsilon)
        assert o.status == "ok", o.reason
        alpha = critical_real_part(o.gamma, p, residual_tol=RESIDUAL_TOL)[0]
        assert 0 < alpha < 6e-5
        amp = predicted_amplitude(hp, alpha)
        assert 2 * amp["s"] == pytest.approx(o.amplitude_s, rel=1e-2)
        assert 2 * amp["theta_D"] == pytest.approx(o.amplitude_theta, rel=1e-2)


def test_amplitude_check_ratio_near_one(hopf):
    """hpu.analysis.cycles.amplitude_check (the pipeline's number): ratio 1 + O(alpha), as in the test above."""
    from hpu.analysis.cycles import amplitude_check

    p, hps = hopf
    solver = Solver.from_config(load_config()["analysis"]["solver"])
    for hp in hps:
        chk = amplitude_check(hp, p, solver, 1.0, residual_tol=RESIDUAL_TOL)
        assert chk["status"] == "ok", chk["reason"]
        assert chk["ratio"] == pytest.approx(1.0, rel=1e-2)
        assert chk["s_cycle"] > 0 and chk["alpha"] > 0
