"""Linearization: python-control vs the complex-step Jacobian, the printed Jacobian, Routh-Hurwitz."""

from fractions import Fraction

import control
import numpy as np
import pytest

from hpu.analysis.linear import (
    charpoly_exact,
    charpoly_from_eigenvalues,
    compare_printed_jacobian,
    linearize_control,
    make_nlsys,
    model_params,
    printed_jacobian,
    routh_hurwitz,
    routh_unstable_rows,
    sign_similarity,
    updfcn,
)
from hpu.analysis.operating import operating_point
from hpu.config import load_config
from hpu.model.equations import jacobian, pack, rhs
from hpu.model.params import build_parameters

from .conftest import RESIDUAL_TOL

#: the linearization settings of config.yaml (``analysis.stability.linearization``)
LIN = load_config()["analysis"]["stability"]["linearization"]


@pytest.fixture(scope="module")
def p():
    return build_parameters(load_config())


@pytest.fixture(scope="module")
def eq88(p):
    return operating_point(0.88, p, residual_tol=RESIDUAL_TOL)


def _central_jacobian(x, U, mu_0, P, rel=1e-6):
    n = len(x)
    J = np.empty((n, n))
    for k in range(n):
        h = rel * max(abs(x[k]), 1.0)
        e = np.zeros(n)
        e[k] = h
        J[:, k] = (rhs(x + e, U, mu_0, P) - rhs(x - e, U, mu_0, P)) / (2 * h)
    return J


def test_complex_step_against_central_differences(p, eq88):
    P = pack(p)
    A = jacobian(eq88.x, eq88.U, eq88.mu_0, P)
    Ac = _central_jacobian(eq88.x, eq88.U, eq88.mu_0, P)
    assert np.allclose(Ac, A, rtol=1e-5, atol=1e-7 * np.abs(A).max())


def test_nlsys_convention(p, eq88):
    sys = make_nlsys(p, eq88.mu_0)
    assert isinstance(sys, control.NonlinearIOSystem)
    assert sys.ninputs == 1 and sys.nstates == 9
    f = updfcn(0.0, eq88.x, [eq88.U], model_params(p, eq88.mu_0))
    assert np.array_equal(f, rhs(eq88.x, eq88.U, eq88.mu_0, pack(p)))


@pytest.mark.parametrize("scaled", [False, True])
def test_control_linearize_against_complex_step(p, eq88, scaled):
    P = pack(p)
    A = jacobian(eq88.x, eq88.U, eq88.mu_0, P)
    Al, _ = linearize_control(p, eq88.x, eq88.U, eq88.mu_0, eps=LIN["control_eps"], scaled=scaled)
    # forward differences with eps = 1e-6: the truncation error is O(eps |f''|)
    assert np.allclose(Al, A, rtol=2e-4, atol=1e-6 * np.abs(A).max())
    ev, evl = np.linalg.eigvals(A), np.linalg.eigvals(Al)
    lam, laml = ev[np.argmax(ev.real)], evl[np.argmax(evl.real)]
    assert abs(laml - lam) < 1e-4
    assert abs(laml.real - lam.real) < 0.05 * abs(lam.real)


def test_printed_jacobian_is_similar_to_ours(p, eq88):
    A = jacobian(eq88.x, eq88.U, eq88.mu_0, pack(p))
    J = printed_jacobian(eq88.x, eq88.U, eq88.mu_0, p)
    S = sign_similarity()
    assert np.allclose(S @ J @ S, A, rtol=1e-9, atol=1e-12 * np.abs(A).max())
    rows = compare_printed_jacobian(A, J, p, rtol=LIN["jacobian_rtol"])
    assert {r["entry"] for r in rows if r["status"] != "equal"} == {"j_2,9", "j_3,9", "j_9,2"}


def test_printed_j92_needs_sigma_one(p):
    q = p.replace(sigma=2.0)
    eq = operating_point(0.88, q, residual_tol=RESIDUAL_TOL)
    A = jacobian(eq.x, eq.U, eq.mu_0, pack(q))
    rows = compare_printed_jacobian(A, printed_jacobian(eq.x, eq.U, eq.mu_0, q), q, rtol=LIN["jacobian_rtol"])
    j92 = next(r for r in rows if r["entry"] == "j_9,2")
    assert j92["status"] == "differs"


def test_exact_charpoly():
    rng = np.random.default_rng(1)
    A = rng.normal(size=(6, 6))
    c = charpoly_exact(A)
    assert isinstance(c[0], Fraction)
    assert np.allclose([float(v) for v in c], np.poly(A), rtol=1e-9, atol=1e-9)
    # the companion matrix of a known polynomial
    coeffs = [1, 3, -2, 5]
    comp = np.array([[-3.0, 2.0, -5.0], [1, 0, 0], [0, 1, 0]])
    assert charpoly_exact(comp) == [Fraction(v) for v in coeffs]


def test_routh_hurwitz_matches_roots():
    rng = np.random.default_rng(2)
    for _ in range(50):
        roots = rng.normal(size=3) + 1j * rng.normal(size=3)
        roots = np.concatenate([roots, roots.conj()])
        c = np.real(np.poly(roots))
        assert routh_hurwitz(list(c)).stable == bool(np.all(roots.real < 0))
        rh = routh_hurwitz([Fraction(float(v)) for v in c])
        assert rh.stable == bool(np.all(roots.real < 0))
        assert rh.sign_changes == int(np.sum(roots.real > 0))


def test_exact_charpoly_equals_sympy_on_the_model_jacobian(p, eq88):
    """Exact, so equal (not close) to an independent exact computation: sympy's charpoly of
    the same binary values, on the model's Jacobian (entries from 1e-3 to 1e4) and on a
    matrix with entries over 12 decades and a zero."""
    import sympy

    rng = np.random.default_rng(4)
    wide = rng.normal(size=(5, 5)) * 10.0 ** rng.uniform(-6, 6, size=(5, 5))
    wide[2, 3] = 0.0
    for A in (jacobian(eq88.x, eq88.U, eq88.mu_0, pack(p)), wide):
        M = sympy.Matrix([[sympy.Rational(*float(v).as_integer_ratio()) for v in row] for row in A])
        expected = [Fraction(int(c.p), int(c.q)) for c in M.charpoly().all_coeffs()]
        assert charpoly_exact(A) == expected


def test_charpoly_from_eigenvalues_against_numpy_and_a_known_polynomial(p, eq88):
    """Exact on integer roots ((s-1)(s-2)(s-3) = s^3 - 6 s^2 + 11 s - 6, a conjugate pair gives real
    coefficients), and numpy.poly's coefficients to round-off on the model's spectrum and random ones."""
    got = charpoly_from_eigenvalues(np.array([[1.0, 2.0, 3.0], [1 + 2j, 1 - 2j, 0.0]]))
    assert got.tolist() == [[1.0, -6.0, 11.0, -6.0], [1.0, -2.0, 5.0, 0.0]]
    rng = np.random.default_rng(5)
    mats = [jacobian(eq88.x, eq88.U, eq88.mu_0, pack(p)), *rng.normal(size=(50, 9, 9))]
    ev = np.linalg.eigvals(np.array(mats))
    ref = np.array([np.real(np.poly(e)) for e in ev])
    # per coefficient, the size of the terms that cancel in it: e_k(|lambda_1|, ..., |lambda_n|)
    scale = np.array([np.abs(np.poly(-np.abs(e))) for e in ev])
    assert np.all(np.abs(charpoly_from_eigenvalues(ev) - ref) <= 1e-13 * scale)


def test_routh_rows_match_the_roots_and_the_scalar_test():
    """The batched verdict against the roots (independent) and routh_hurwitz row by row, with
    degenerate rows: a zero pivot (s^4 + s^3 + s^2 + s + 1 has one), a zero or negative
    coefficient, a nan."""
    rng = np.random.default_rng(3)
    rows, truth = [], []
    for _ in range(300):
        roots = rng.normal(size=4) * 10.0 ** rng.uniform(-3, 2, size=4) + 1j * rng.normal(size=4)
        roots = np.concatenate([roots, roots.conj(), [-rng.uniform(0.1, 10)]])  # degree 9, as the model
        rows.append(np.real(np.poly(roots)))
        truth.append(bool(np.any(roots.real >= 0)))
    degenerate = [[1, 1, 1, 1, 1, 0, 0, 0, 0, 0], [1, 2, 0, 3, 1, 1, 1, 1, 1, 1], [1, 2, -3, 4, 5, 6, 7, 8, 9, 1],
                  [1, np.nan, 1, 1, 1, 1, 1, 1, 1, 1]]  # fmt: skip
    got = routh_unstable_rows(np.array(rows + degenerate, dtype=float))
    scalar = [not routh_hurwitz(list(c), with_minors=False).stable for c in rows + degenerate]
    assert got.tolist() == scalar
    assert got[: len(truth)].tolist() == truth
    assert all(got[len(truth) :])


def test_routh_hurwitz_on_model(p, eq88):
    A = jacobian(eq88.x, eq88.U, eq88.mu_0, pack(p))
    rh = routh_hurwitz(charpoly_exact(A))
    assert not rh.stable and rh.sign_changes == 2  # the critical pair at gamma = 0.88
    eq = operating_point(1.0, p, residual_tol=RESIDUAL_TOL)
    assert routh_hurwitz(charpoly_exact(jacobian(eq.x, eq.U, eq.mu_0, pack(p)))).stable
