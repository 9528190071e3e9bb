"""The operating point of system (model) at one voltage, its critical mode and where it is unstable.

Sec. "Mathematical model of hydropower unit. Operating modes" and Sec. "Local analysis".
The operating point at U = gamma U_nom has mu_0 from the balance equation (eq. balance,
:func:`hpu.analysis.balance.solve_balance`) and the state of the equilibrium-point formulas
(:func:`hpu.model.equations.steady_state`) at the balance angle theta (theta_0 unless mu_0
saturates); optionally it is refined by Newton's method on the full right-hand side
(:func:`refine`). Every analysis builds its operating point here.

* :func:`operating_point` and :class:`OperatingPoint`: the point and its Jacobian;
* :func:`critical_mode`: the rightmost oscillatory eigenvalue (and its eigenvectors);
* :func:`spectral_abscissa`: the rightmost eigenvalue of any kind;
* :func:`participation_factors`: which states take part in each mode;
* :func:`instability_intervals`: the gamma intervals where the point is unstable, from a scan.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.linalg

from hpu.analysis.balance import solve_balance
from hpu.model.equations import jacobian, pack, rhs, steady_state
from hpu.model.params import Parameters


def sorted_eigenvalues(A: np.ndarray) -> np.ndarray:
    """Eigenvalues of ``A``, rightmost first."""
    ev = np.linalg.eigvals(A)
    return ev[np.lexsort((-np.abs(ev.imag), -ev.real))]


# --------------------------------------------------------------------------------------
# refinement of an equilibrium
# --------------------------------------------------------------------------------------


def relative_residual(x: np.ndarray, U: float, mu_0: float, P: np.ndarray) -> float:
    """max_i |f_i(x)| / s_i, with s_i = sum_k |J_ik| max(|x_k|, 1) + |f_i(x_fixed)|.

    s_i is the size of the terms that cancel in equation i: the Jacobian row times the state
    magnitudes (states that vanish at equilibrium, s and mu_D, counted in units of 1, so that
    a one-term equation such as theta_D' = omega_0 s is not always at relative residual 1),
    plus the forcing the row carries with the fluxes, s and mu_D set to zero (e.g.
    omega_0 U sin(theta)).
    """
    f = rhs(x, U, mu_0, P)
    Jm = jacobian(x, U, mu_0, P)
    scale = np.abs(Jm) @ np.maximum(np.abs(x), 1.0) + np.abs(rhs(np.zeros_like(x) + _zero_state_offset(x), U, mu_0, P))
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.where(scale > 0, np.abs(f) / scale, np.where(f == 0, 0.0, np.inf))
    return float(r.max())


def _zero_state_offset(x):
    # the zero state keeps Q and theta_D (Q = 0 would divide nothing but keeps the turbine terms finite),
    # and the flows and pressures of an elastic column's sections (states 9 on; the turbine's orifice law
    # needs p_n > p_l)
    z = np.zeros_like(x)
    z[0] = x[0]
    z[2] = x[2]
    z[9:] = x[9:]
    return z


#: Newton steps :func:`refine` takes at most: a method constant, not a setting (the accuracy is ``tol``). From
#: the balance's closed form Newton meets the tolerance in a few steps; a start that has not by then is
#: reported as not converged, with its residual
REFINE_MAX_STEPS = 20


def refine(x0: np.ndarray, U: float, mu_0: float, P: np.ndarray, tol: float):
    """Newton iteration on rhs(x) = 0 in scaled coordinates z = x / max(|x0|, 1).

    Returns (x, relative residual, iterations). theta_D keeps its branch (mod 2 pi).
    ``tol``: the relative residual to reach (config ``analysis.stability.residual_tol``), in at most
    :data:`REFINE_MAX_STEPS` steps. A start already within ``tol`` is returned unchanged.
    """
    sc = np.maximum(np.abs(x0), 1.0)
    x = x0.copy()
    res = relative_residual(x, U, mu_0, P)
    it = 0
    while res > tol and it < REFINE_MAX_STEPS:
        f = rhs(x, U, mu_0, P)
        Jz = jacobian(x, U, mu_0, P) * sc[None, :]
        dz = np.linalg.lstsq(Jz, -f, rcond=None)[0]
        x_new = x + sc * dz
        res_new = relative_residual(x_new, U, mu_0, P)
        it += 1
        if not res_new < res:
            break
        x, res = x_new, res_new
    return x, res, it


# --------------------------------------------------------------------------------------
# the operating point
# --------------------------------------------------------------------------------------


class Spectrum:
    """Stability from an ``eigenvalues`` attribute (Sec. "Local analysis": stable iff all Re lambda < 0)."""

    eigenvalues: np.ndarray

    @property
    def max_real(self) -> float:
        """The largest real part of the eigenvalues (the spectral abscissa's real part)."""
        return float(self.eigenvalues.real.max())

    @property
    def stable(self) -> bool:
        """Every eigenvalue in the open left half-plane."""
        return self.max_real < 0.0


@dataclass(frozen=True)
class OperatingPoint(Spectrum):
    """The operating equilibrium at U = gamma U_nom (Sec. "Operating modes").

    ``status`` is "ok", the balance equation's reason for failure, or "not_converged"
    (a refined point whose Newton iteration did not reach the tolerance; ``reason`` says why).
    """

    gamma: float
    U: float  # network voltage [V]
    mu_0: float  # guide-vane setting from the balance equation (clamped to [mu_min, mu_max])
    theta: float  # balance angle theta_0 + theta_D^st (theta_0 unless mu_0 saturates; nan if none)
    x: np.ndarray = field(repr=False)  # the state (refined if asked)
    status: str
    saturated: str = ""  # "", "mu_min" or "mu_max"
    residual: float = float("nan")  # relative residual after refinement (nan if not refined)
    iterations: int = 0  # Newton steps of the refinement
    reason: str = ""
    p: Parameters | None = field(default=None, repr=False, compare=False)
    P: np.ndarray | None = field(default=None, repr=False, compare=False)  # pack(p), if the caller had it

    def jacobian(self) -> np.ndarray:
        """The Jacobian of system (model) at this point (complex step, :func:`hpu.model.equations.jacobian`)."""
        return jacobian(self.x, self.U, self.mu_0, pack(self.p) if self.P is None else self.P)

    @cached_property
    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of the Jacobian, rightmost first."""
        return sorted_eigenvalues(self.jacobian())


def operating_point(
    gamma: float,
    p: Parameters,
    mg_form: str | None = None,
    residual_tol: float | None = None,
    P: np.ndarray | None = None,
) -> OperatingPoint:
    """The operating equilibrium at U = gamma U_nom.

    Parameters
    ----------
    gamma : float
        U / U_nom.
    p : Parameters
        Model parameters (readings included).
    mg_form : {"currents", "printed"}, optional
        The generator torque of the balance equation (reading ``model.reading.mg_form``,
        :func:`hpu.analysis.balance.generator_torque_of`); ``p.mg_form`` by default.
    residual_tol : float, optional
        Refine the closed-form state by Newton's method (:func:`refine`) to this relative
        residual (config ``analysis.stability.residual_tol``); the closed form is returned
        unchanged when it already meets it. None (no tolerance given): the closed form, not refined.
    P : array, optional
        ``pack(p)``, if the caller has it.

    Returns
    -------
    OperatingPoint
        mu_0 and the balance angle from :func:`hpu.analysis.balance.solve_balance`, the state
        :func:`hpu.model.equations.steady_state` at that angle (theta_D = 0 when no angle balances).
    """
    U = gamma * p.U_nom
    bal = solve_balance(U, p, mg_form)
    theta_D = bal.theta - p.theta_0 if np.isfinite(bal.theta) else 0.0
    x = steady_state(U, theta_D, bal.mu_0, p)
    if residual_tol is None or bal.status != "ok":
        return OperatingPoint(gamma, U, bal.mu_0, bal.theta, x, bal.status, bal.saturated, p=p, P=P)
    P = pack(p) if P is None else P
    x, res, it = refine(x, U, bal.mu_0, P, tol=residual_tol)
    ok = res <= residual_tol and bool(np.all(np.isfinite(x)))
    reason = "" if ok else f"relative residual {res:.3g} > {residual_tol:g} after {it} Newton steps"
    return OperatingPoint(gamma, U, bal.mu_0, bal.theta, x, "ok" if ok else "not_converged", bal.saturated,
                          res, it, reason, p=p, P=P)  # fmt: skip


# --------------------------------------------------------------------------------------
# the critical mode
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CriticalMode:
    """The rightmost eigenvalue with positive imaginary part, and its eigenvectors if asked."""

    eigenvalue: complex  # nan + nan j when there is no oscillatory mode
    index: int  # its position in ``eigenvalues`` (-1 if none)
    eigenvalues: np.ndarray = field(repr=False)
    right: np.ndarray | None = field(default=None, repr=False)  # J v = lambda v
    left: np.ndarray | None = field(default=None, repr=False)  # w^H J = lambda w^H (scipy's convention)


#: an eigenvalue counts as oscillatory when Im lambda > OSCILLATORY_IMAG_FRACTION max(1, max |lambda|): a guard
#: against round-off, not a setting (LAPACK gives the real eigenvalues of a real matrix an imaginary part of exactly
#: 0, and the model's slowest oscillation is many orders above this fraction of its fastest eigenvalue)
OSCILLATORY_IMAG_FRACTION = 1e-8


def critical_mode(J: np.ndarray, vectors: str = "none") -> CriticalMode:
    """The critical mode of a Jacobian: its rightmost eigenvalue with Im lambda > 0.

    At a Hopf point (Sec. "Local analysis") this pair crosses the imaginary axis; its real
    part is the alpha(gamma) whose sign changes bracket the Hopf points. An eigenvalue counts as
    oscillatory when Im lambda > :data:`OSCILLATORY_IMAG_FRACTION` max(1, max |lambda|).

    Parameters
    ----------
    J : array, shape (n, n) or (n,)
        The Jacobian, or (1-D) its eigenvalues already computed.
    vectors : {"none", "right", "both"}
        Also return the right eigenvector (``numpy.linalg.eig``), or the left and right ones
        (``scipy.linalg.eig(left=True, right=True)``); "none" uses ``numpy.linalg.eigvals``.
        Needs the matrix.

    Returns
    -------
    CriticalMode
        eigenvalue nan + nan j (index -1) when no eigenvalue is oscillatory.
    """
    J = np.asarray(J)
    right = left = None
    if J.ndim == 1:
        if vectors != "none":
            raise ValueError(f"critical_mode: vectors={vectors!r} needs the matrix, not its eigenvalues")
        ev = J
    elif vectors == "none":
        ev = np.linalg.eigvals(J)
    elif vectors == "right":
        ev, right = np.linalg.eig(J)
    elif vectors == "both":
        ev, left, right = scipy.linalg.eig(J, left=True, right=True)
    else:
        raise ValueError(f"critical_mode: vectors {vectors!r} is not one of 'none', 'right', 'both'")
    osc = np.flatnonzero(ev.imag > OSCILLATORY_IMAG_FRACTION * max(1.0, np.abs(ev).max()))
    if osc.size == 0:
        return CriticalMode(complex(np.nan, np.nan), -1, ev)
    i = int(osc[np.argmax(ev.real[osc])])
    return CriticalMode(
        complex(ev[i]), i, ev, None if right is None else right[:, i], None if left is None else left[:, i]
    )


def spectral_abscissa(ev: np.ndarray) -> int:
    """Index of the rightmost eigenvalue of any kind, real or complex (the spectral abscissa).

    Of a conjugate pair the member with Im lambda > 0 is returned. This decides stability
    (stable iff its real part is negative); the Hopf work uses :func:`critical_mode`, the
    rightmost *oscillatory* eigenvalue, instead.

    >>> ev = np.array([-1 + 2j, -1 - 2j, 0.5, -3.0])
    >>> spectral_abscissa(ev), critical_mode(ev).index
    (2, 0)
    """
    ev = np.asarray(ev)
    # 1e-12: a tie-break at round-off (a real eigenvalue and a pair of the same real part: the pair first), not a setting
    return int(np.argmax(ev.real + 1e-12 * np.sign(ev.imag)))


def participation_factors(J: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues and participation factors p_ki = |w_ki v_ki| of every mode (Kundur 1994, Sec. 12.2).

    v and w are the right and left eigenvectors (``scipy.linalg.eig``); column i of the
    returned (n_states x n_modes) matrix belongs to eigenvalue i and sums to 1.
    """
    ev, vl, vr = scipy.linalg.eig(J, left=True, right=True)
    pf = np.abs(np.conj(vl) * vr)
    return ev, pf / pf.sum(axis=0, keepdims=True)


# --------------------------------------------------------------------------------------
# instability intervals from a scan over gamma
# --------------------------------------------------------------------------------------


def instability_intervals(gammas, unstable, root=None) -> list[tuple[float, float]]:
    """Maximal gamma intervals of a scan where the operating point is unstable.

    Parameters
    ----------
    gammas : array
        Increasing grid of gamma.
    unstable : array of float or of bool
        Floats: the largest real part alpha at each gamma (unstable where alpha > 0, nan where
        unknown). Booleans: a verdict (True = unstable), e.g. from Routh--Hurwitz.
    root : callable, optional
        (gamma_lo, gamma_hi) -> the crossing in that bracket (e.g. Brent's method on alpha, or
        bisection on a verdict). Each endpoint between two grid points is ``root`` of its bracket
        instead of the linear interpolation of alpha (floats) or the grid midpoint (booleans).

    Returns
    -------
    list of (gamma_1, gamma_2)
        An interval open at the grid's end (or next to an unknown point) ends at that grid point.

    Examples
    --------
    >>> g = [0.0, 0.1, 0.2, 0.3, 0.4]
    >>> instability_intervals(g, [-1.0, 1.0, 1.0, -1.0, -1.0])  # linear interpolation of alpha
    [(0.05, 0.25)]
    >>> instability_intervals(g, [False, True, True, True, True])  # a verdict: grid midpoints, open end
    [(0.05, 0.4)]
    """
    g = np.asarray(gammas, dtype=float)
    v = np.asarray(unstable)
    boolean = v.dtype == bool
    pos = v if boolean else (np.isfinite(v) & (v > 0))

    def edge(i, j):  # the crossing between grid points i and j
        if root is not None:
            return root(g[i], g[j])
        if boolean:
            return 0.5 * (g[i] + g[j])
        return g[i] + (g[j] - g[i]) * (-v[i]) / (v[j] - v[i])

    def known(i):
        return boolean or bool(np.isfinite(v[i]))

    out = []
    i = 0
    while i < len(g):
        if not pos[i]:
            i += 1
            continue
        j = i
        while j + 1 < len(g) and pos[j + 1]:
            j += 1
        lo = g[i] if i == 0 or not known(i - 1) else edge(i - 1, i)
        hi = g[j] if j == len(g) - 1 or not known(j + 1) else edge(j, j + 1)
        out.append((float(lo), float(hi)))
        i = j + 1
    return out
