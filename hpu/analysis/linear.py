"""Linearization and local stability, Sec. "Local analysis".

Three independent routes to the A-matrix of system (model) at an equilibrium:

* :func:`hpu.model.equations.jacobian`, complex-step differentiation (exact to round-off);
* :func:`linearize_control`, python-control's ``control.linearize`` of the model
  wrapped as a ``control.nlsys`` (:func:`make_nlsys`), i.e. forward differences
  with an absolute step ``eps`` (1e-6 by default), optionally in scaled coordinates;
* :func:`printed_jacobian`, the paper's analytic entries j_ik evaluated with the
  paper's closed-form inverse coefficients X_d ... P_rq.

and two stability tests: the eigenvalues, and Routh--Hurwitz on the characteristic
polynomial (:func:`routh_hurwitz`, in floating point or exactly in rational
arithmetic on the exact binary values of the matrix entries,
:func:`charpoly_exact`).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from hpu.analysis.operating import critical_mode
from hpu.model.equations import pack, rhs
from hpu.model.flux import paper_closed_form_inverse
from hpu.model.params import Parameters, _with_flux
from hpu.model.states import N_STATES, STATE_NAMES

if TYPE_CHECKING:
    import control

# --------------------------------------------------------------------------------------
# python-control wrapper
# --------------------------------------------------------------------------------------


def model_params(p: Parameters, mu_0: float) -> dict:
    """The ``params`` dict of the ``control.nlsys``: every scalar of ``p`` plus ``mu_0``."""
    d = p.to_dict()
    d["mu_0"] = float(mu_0)
    return d


@lru_cache(maxsize=64)
def _packed(items: tuple) -> np.ndarray:
    d = dict(items)
    d.pop("mu_0")
    return pack(_with_flux(d))


def _packed_from_params(params: dict) -> tuple[np.ndarray, float]:
    P = _packed(tuple(sorted(params.items())))
    return P, float(params["mu_0"])


def updfcn(t, x, u, params):
    """Update function of system (model) in python-control's convention ``(t, x, u, params)``.

    ``u = [U]`` (network voltage in volts), ``params`` as :func:`model_params` returns.
    """
    P, mu_0 = _packed_from_params(params)
    return rhs(np.asarray(x, dtype=float), float(np.ravel(u)[0]), mu_0, P)


def make_nlsys(p: Parameters, mu_0: float, scale: np.ndarray | None = None) -> control.NonlinearIOSystem:
    """System (model) as a ``control.nlsys`` with input ``U`` and the states as outputs.

    Parameters
    ----------
    p : Parameters
        Model parameters (readings included).
    mu_0 : float
        Guide-vane setting from the balance equation (:func:`hpu.analysis.balance.solve_balance`).
    scale : array of 9 floats, optional
        If given, the system is written in scaled states z = x / scale (outputs are the
        physical states x), so that a finite-difference step is relative to each state.
    """
    import control  # here, not at the top: it imports scipy.signal and matplotlib (about 1 s per process)

    params = model_params(p, mu_0)
    if scale is None:
        return control.nlsys(
            updfcn,
            None,
            inputs=["U"],
            states=list(STATE_NAMES),
            outputs=list(STATE_NAMES),
            params=params,
            name="hpu",
        )
    sc = np.asarray(scale, dtype=float)

    def upd_scaled(t, z, u, params):
        return updfcn(t, sc * np.asarray(z), u, params) / sc

    def out_scaled(t, z, u, params):
        return sc * np.asarray(z)

    return control.nlsys(
        upd_scaled,
        out_scaled,
        inputs=["U"],
        states=[f"{n}_scaled" for n in STATE_NAMES],
        outputs=list(STATE_NAMES),
        params=params,
        name="hpu_scaled",
    )


def state_scale(x_eq: np.ndarray, floor: float = 1.0) -> np.ndarray:
    """Characteristic size of each state at an equilibrium: max(|x_k|, floor)."""
    return np.maximum(np.abs(x_eq), floor)


def linearize_control(p: Parameters, x_eq, U: float, mu_0: float, *, eps: float, scaled: bool = False):
    """A and B matrices from ``control.linearize`` (forward differences, absolute step ``eps``: config
    ``analysis.stability.linearization.control_eps``).

    With ``scaled=True`` the system is linearized in z = x / :func:`state_scale` (x_eq) and
    the result is transformed back, A = S A_z S^-1, B = S B_z.
    """
    import control  # see make_nlsys

    x_eq = np.asarray(x_eq, dtype=float)
    if not scaled:
        sys = make_nlsys(p, mu_0)
        lin = control.linearize(sys, x_eq, [U], params=model_params(p, mu_0), eps=eps)
        return np.asarray(lin.A), np.asarray(lin.B)
    sc = state_scale(x_eq)
    sys = make_nlsys(p, mu_0, scale=sc)
    lin = control.linearize(sys, x_eq / sc, [U], params=model_params(p, mu_0), eps=eps)
    A = (sc[:, None] * np.asarray(lin.A)) / sc[None, :]
    return A, sc[:, None] * np.asarray(lin.B)


# --------------------------------------------------------------------------------------
# eigenvalues
# --------------------------------------------------------------------------------------


def eigenvalue_error_at(A_test: np.ndarray, A_ref: np.ndarray) -> dict:
    """Error of ``A_test`` against ``A_ref``: entrywise, and at the critical eigenvalue."""
    lam_ref = critical_mode(A_ref).eigenvalue
    lam_test = critical_mode(A_test).eigenvalue
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(A_ref != 0, np.abs(A_test - A_ref) / np.abs(A_ref), np.abs(A_test - A_ref))
    return {
        "max_abs_entry_error": float(np.abs(A_test - A_ref).max()),
        "max_rel_entry_error": float(np.nanmax(rel)),
        "worst_entry": "j_{},{}".format(*(np.array(np.unravel_index(np.nanargmax(rel), rel.shape)) + 1)),
        "lambda_ref_re": lam_ref.real,
        "lambda_ref_im": lam_ref.imag,
        "lambda_re": lam_test.real,
        "lambda_im": lam_test.imag,
        "lambda_re_error": abs(lam_test.real - lam_ref.real),
        "lambda_abs_error": abs(lam_test - lam_ref),
    }


# --------------------------------------------------------------------------------------
# Routh--Hurwitz
# --------------------------------------------------------------------------------------


def charpoly_exact(A: np.ndarray) -> list[Fraction]:
    """Characteristic polynomial det(s I - A) of the exact binary values of ``A``.

    Exact, and independent of any eigenvalue computation (``numpy.poly`` and MATLAB's
    ``poly`` use the eigenvalues): every entry of ``A`` is a dyadic rational, so
    B = 2^e A is an integer matrix for the largest denominator 2^e of its entries, and
    c_k(A) = c_k(B) / 2^(e k). The coefficients c_k(B) (leading 1 first) come from the
    Faddeev--LeVerrier recursion M_k = B M_(k-1) + c_(k-1) I, c_k = -tr(B M_k) / k in
    Python integers, where each division by k is exact (c_k(B) is an integer).
    """
    ratios = [[float(v).as_integer_ratio() for v in row] for row in np.asarray(A)]
    den = max(d for row in ratios for _, d in row)  # a power of two: the others divide it
    B = [[num * (den // d) for num, d in row] for row in ratios]
    n = len(B)
    coeffs = [1]
    Mk = [[0] * n for _ in range(n)]
    for k in range(1, n + 1):
        prod = [[sum(B[i][m] * Mk[m][j] for m in range(n)) for j in range(n)] for i in range(n)]
        for i in range(n):
            prod[i][i] += coeffs[-1]
        Mk = prod
        tr = sum(sum(B[i][m] * Mk[m][i] for m in range(n)) for i in range(n))
        c, rem = divmod(-tr, k)
        assert rem == 0, "Faddeev--LeVerrier: an integer matrix has integer coefficients"
        coeffs.append(c)
    return [Fraction(c, den**k) for k, c in enumerate(coeffs)]


def hurwitz_minors(coeffs) -> list:
    """Leading principal minors Delta_1..Delta_n of the Hurwitz matrix of a_0 s^n + ... + a_n.

    Works on floats (numpy) or :class:`fractions.Fraction` (exact, by Gaussian elimination).
    """
    a = list(coeffs)
    n = len(a) - 1
    H = [
        [(a[2 * (j + 1) - (i + 1)] if 0 <= 2 * (j + 1) - (i + 1) <= n else 0 * a[0]) for j in range(n)]
        for i in range(n)
    ]
    if isinstance(a[0], Fraction):
        return [_det_fraction([row[:m] for row in H[:m]]) for m in range(1, n + 1)]
    Hf = np.array(H, dtype=float)
    return [float(np.linalg.det(Hf[:m, :m])) for m in range(1, n + 1)]


def _det_fraction(M) -> Fraction:
    M = [row[:] for row in M]
    n = len(M)
    det = Fraction(1)
    for c in range(n):
        piv = next((r for r in range(c, n) if M[r][c] != 0), None)
        if piv is None:
            return Fraction(0)
        if piv != c:
            M[c], M[piv] = M[piv], M[c]
            det = -det
        det *= M[c][c]
        for r in range(c + 1, n):
            f = M[r][c] / M[c][c]
            if f:
                M[r] = [M[r][k] - f * M[c][k] for k in range(n)]
    return det


def routh_first_column(coeffs) -> list:
    """First column of the Routh array (floats or Fractions); a zero pivot gives nan."""
    a = list(coeffs)
    n = len(a) - 1
    zero = 0 * a[0]
    rows = [a[0::2], a[1::2]]
    width = len(rows[0])
    rows = [r + [zero] * (width - len(r)) for r in rows]
    for _ in range(n - 1):
        p, q = rows[-2], rows[-1]
        if q[0] == 0:
            return [r[0] for r in rows] + [float("nan")]
        new = [(q[0] * p[j + 1] - p[0] * q[j + 1]) / q[0] for j in range(width - 1)] + [zero]
        rows.append(new)
    return [r[0] for r in rows]


def charpoly_from_eigenvalues(ev: np.ndarray) -> np.ndarray:
    """Real parts of the coefficients of prod_i (s - lambda_i) (leading 1 first), for each row of ``ev``.

    The recursion of MATLAB's ``poly`` (c(2:j+1) = c(2:j+1) - e(j) c(1:j)) in elementwise
    complex arithmetic, on all rows at once. ``numpy.poly`` computes the same products
    through ``numpy.convolve`` (BLAS dot products), so its last bits can differ: by at most
    4e-16 of the size of the terms that cancel in a coefficient (tests/test_linear.py).
    """
    ev = np.atleast_2d(ev)
    n, k = ev.shape
    c = np.zeros((n, k + 1), complex)
    c[:, 0] = 1.0
    for j in range(k):
        c[:, 1 : j + 2] = c[:, 1 : j + 2] - ev[:, j : j + 1] * c[:, 0 : j + 1]
    return c.real


def routh_unstable_rows(coeffs: np.ndarray) -> np.ndarray:
    """The Routh--Hurwitz verdict "unstable" of :func:`routh_hurwitz` (``with_minors=False``) for
    each row a_0 ... a_n of ``coeffs`` (floats), with the same arithmetic as
    :func:`routh_first_column` on every row at once.

    A row is stable iff all its coefficients and its whole Routh first column are positive; a
    zero pivot (where :func:`routh_first_column` stops with nan) or a nan makes it unstable.
    """
    a = np.asarray(coeffs, dtype=float)
    n_rows, n = a.shape[0], a.shape[1] - 1
    width = (n + 2) // 2
    even, odd = a[:, 0::2], a[:, 1::2]  # the first two rows of the array, zero-padded to one width
    p, q = np.zeros((n_rows, width)), np.zeros((n_rows, width))
    p[:, : even.shape[1]], q[:, : odd.shape[1]] = even, odd
    stable = np.all(a > 0, axis=1) & (p[:, 0] > 0) & (q[:, 0] > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        for _ in range(n - 1):
            new = np.zeros_like(p)
            new[:, :-1] = (q[:, :1] * p[:, 1:] - p[:, :1] * q[:, 1:]) / q[:, :1]
            stable &= new[:, 0] > 0
            p, q = q, new
    return ~stable


@dataclass(frozen=True)
class RouthHurwitz:
    """Outcome of the Routh--Hurwitz test on one characteristic polynomial."""

    stable: bool
    sign_changes: int  # sign changes of the Routh first column = number of RHP roots
    min_minor: float  # the smallest Hurwitz minor Delta_k / (its scale), as a float


def routh_hurwitz(coeffs, with_minors: bool = True) -> RouthHurwitz:
    """Routh--Hurwitz test of a_0 s^n + ... + a_n (a_0 > 0), floats or Fractions.

    Stable iff all coefficients and the Routh first column are positive; with ``with_minors``
    the Hurwitz minors Delta_1..Delta_n are also computed and must be positive too (the two
    criteria are equivalent in exact arithmetic; in floating point both must hold).
    """
    col = routh_first_column(coeffs)
    signs = [np.sign(float(c)) for c in col]
    if any(np.isnan(s) for s in signs):
        changes = -1
    else:
        changes = int(sum(1 for i in range(len(signs) - 1) if signs[i] != signs[i + 1]))
    stable = all(float(c) > 0 for c in coeffs) and changes == 0 and all(s > 0 for s in signs)
    min_minor = float("nan")
    if with_minors:
        minors = hurwitz_minors(coeffs)
        min_minor = float(min(float(m) for m in minors))
        stable = stable and all(float(m) > 0 for m in minors)
    return RouthHurwitz(stable=stable, sign_changes=changes, min_minor=min_minor)


# --------------------------------------------------------------------------------------
# the paper's printed Jacobian
# --------------------------------------------------------------------------------------

#: entries j_ik that the paper prints (1-based), for the comparison table
PRINTED_ENTRIES = (
    (1, 2),
    (2, 2),
    (2, 3),
    (2, 4),
    (2, 5),
    (2, 6),
    (2, 7),
    (2, 8),
    (2, 9),
    (3, 3),
    (3, 9),
    (4, 1),
    (4, 2),
    (4, 4),
    (4, 5),
    (4, 6),
    (4, 7),
    (5, 1),
    (5, 2),
    (5, 4),
    (5, 5),
    (5, 8),
    (6, 4),
    (6, 6),
    (6, 7),
    (7, 4),
    (7, 6),
    (7, 7),
    (8, 5),
    (8, 8),
    (9, 2),
    (9, 9),
)


def printed_jacobian(x_eq: np.ndarray, U: float, mu_0: float, p: Parameters) -> np.ndarray:
    """The paper's analytic Jacobian {j_ik} (Sec. "Local analysis"), as printed.

    Evaluated with the printed closed-form inverse coefficients
    (:func:`hpu.model.flux.paper_closed_form_inverse`), Q^st = x_eq[2], the fluxes of ``x_eq`` and
    theta_0 + theta_D^st = theta_0 + x_eq[0]. The printed entries carry no sigma and no
    deadband (j_92 = 1/T_c) and the signs of j_29, j_39, j_92 as printed.
    """
    c = paper_closed_form_inverse(p.x_d, p.x_q, p.x_ad, p.x_aq, p.x_r, p.x_rd, p.x_rq)
    w0, TJ, k, C, Q = p.omega_0, p.T_J, p.k, p.C, x_eq[2]
    pd, pq, pr, prd, prq = x_eq[3:8]
    th = p.theta_0 + x_eq[0]
    lrho = p.l * p.rho
    j = np.zeros((N_STATES, N_STATES))

    def put(i, k_, v):
        j[i - 1, k_ - 1] = v

    put(1, 2, w0)
    put(2, 2, -k * Q**3 / (TJ * C**2 * w0**2 * mu_0**2))
    put(2, 3, 3 * k * Q**2 / (TJ * C**2 * w0**2 * mu_0**2))
    put(2, 4, ((c["X_d"] - c["Y_q"]) * pq + c["Y_rq"] * prq) / TJ)
    put(2, 5, (-c["Y_q"] * pd + c["X_d"] * pd - c["X_r"] * pr + c["X_rd"] * prd) / TJ)
    put(2, 6, -c["X_r"] * pq / TJ)
    put(2, 7, c["X_rd"] * pq / TJ)
    put(2, 8, c["Y_rq"] * pd / TJ)
    put(2, 9, 2 * k * Q**3 / (TJ * C**2 * mu_0**3 * w0**2))
    put(3, 3, -2 * p.S * Q / (lrho * C**2 * mu_0**2))
    put(3, 9, -2 * p.S * Q**2 / (lrho * C**2 * mu_0**3))
    put(4, 1, w0 * U * np.cos(th))
    put(4, 2, -w0 * pq)
    put(4, 4, -w0 * p.r * c["X_d"])
    put(4, 5, -w0)
    put(4, 6, w0 * p.r * c["X_r"])
    put(4, 7, -w0 * p.r * c["X_rd"])
    put(5, 1, w0 * U * np.sin(th))
    put(5, 2, w0 * pd)
    put(5, 4, w0)
    put(5, 5, -w0 * p.r * c["Y_q"])
    put(5, 8, w0 * p.r * c["Y_rq"])
    put(6, 4, -c["Z_d"] / p.T_r)
    put(6, 6, -c["Z_r"] / p.T_r)
    put(6, 7, c["Z_rd"] / p.T_r)
    put(7, 4, c["Q_d"] / p.T_rd)
    put(7, 6, -c["Q_r"] / p.T_rd)
    put(7, 7, -c["Q_rd"] / p.T_rd)
    put(8, 5, c["P_q"] / p.T_rq)
    put(8, 8, -c["P_rq"] / p.T_rq)
    put(9, 2, 1 / p.T_c)
    put(9, 9, -1 / p.T_c)
    return j


#: entries whose printed sign is that of mu_D -> -mu_D (a similarity transform)
SIGN_CONVENTION_ENTRIES = {(2, 9), (3, 9), (9, 2)}


def compare_printed_jacobian(A: np.ndarray, J_printed: np.ndarray, p: Parameters, *, rtol: float) -> list[dict]:
    """Entry-by-entry comparison of our A-matrix with the printed Jacobian, equal within the relative
    difference ``rtol`` (config ``analysis.stability.linearization.jacobian_rtol``).

    Every entry nonzero in either matrix is a row: i, k, ours, printed, rel_diff,
    status (``equal``, ``sign``, ``differs``, ``missing_in_paper``, ``extra_in_paper``)
    and the reason.
    """
    rows = []
    for i in range(N_STATES):
        for k in range(N_STATES):
            a, b = A[i, k], J_printed[i, k]
            if a == 0 and b == 0:
                continue
            scale = max(abs(a), abs(b))
            rel = abs(a - b) / scale
            ik = (i + 1, k + 1)
            if rel <= rtol:
                status, reason = "equal", ""
            elif abs(a + b) / scale <= rtol and ik in SIGN_CONVENTION_ENTRIES:
                status = "sign"
                reason = "printed with mu_D -> -mu_D (column and row 9 negated: a similarity, same eigenvalues)"
            elif b == 0:
                status, reason = "missing_in_paper", "not printed (the paper lists the nonzero entries only)"
            elif a == 0:
                status, reason = "extra_in_paper", "printed but zero in the model"
            else:
                status, reason = "differs", ""
            if ik == (9, 2):
                extra = (
                    f"j_92 = 1/T_c requires sigma = 1 (here {p.sigma:g}) and the deadband neglected (here {p.deadband})"
                )
                reason = (reason + "; " if reason else "") + extra
            rows.append(
                {
                    "i": i + 1,
                    "k": k + 1,
                    "entry": f"j_{i + 1},{k + 1}",
                    "ours": a,
                    "printed": b,
                    "rel_diff": rel,
                    "status": status,
                    "reason": reason,
                }
            )
    return rows


def sign_similarity() -> np.ndarray:
    """S = diag(1, ..., 1, -1): the change of variable mu_D -> -mu_D."""
    S = np.eye(N_STATES)
    S[8, 8] = -1.0
    return S
