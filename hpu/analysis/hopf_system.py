"""The extended Hopf system in two parameters, whose solution curve :mod:`hpu.analysis.codim2` continues.

The unknowns are u = (z, v_re, v_im, omega, gamma, a), with a = T_c or sigma (Kuznetsov, *Elements
of Applied Bifurcation Theory*, 3rd ed., 2004, Sec. 10.2.2): the equilibrium f(x, gamma, a) = 0
(x = sc * z), J v = i omega v and the normalisation <w, v> = 1; mu_0 follows gamma through the balance
equation (:func:`hpu.analysis.balance.solve_balance`).

The system and its Jacobian are one compiled function (:func:`extended_system`, numba, like the
model's right-hand side): the equilibrium rows' Jacobian is the model's complex-step Jacobian, the
rows J v are complex-step directional derivatives, and their derivatives in (z, gamma, a) five-point
differences of those (about 1e-11 relative). :class:`HopfSystem` holds one reading's system, with
the stroke limits of the guide vanes that end a branch (a boundary equilibrium).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numba import njit
from scipy.optimize import brentq

from hpu.analysis.balance import generator_torque_of, solve_balance, turbine_torque_st
from hpu.analysis.operating import operating_point
from hpu.model.equations import SIGMA, T_C, jacobian, jacobian_into, pack, rhs_into
from hpu.model.params import Parameters
from hpu.model.states import N_STATES

#: the second parameter -> its index in the packed parameter array
PARAMETERS = {"T_c": T_C, "sigma": SIGMA}
N = N_STATES
#: how close (in units of the difference step delta) mu_0 may come to a stroke limit before the branch ends there
REACH = 5.0
#: the five-point central difference f'(0) = (f(-2d) - 8 f(-d) + 8 f(d) - f(2d)) / (12 d) + O(d^4)
STENCIL_OFFSETS = np.array([-2.0, -1.0, 1.0, 2.0])
STENCIL_WEIGHTS = np.array([1.0, -8.0, 8.0, -1.0])


@njit(cache=True)
def _directional(x, w, U, mu_0, P, xc, fc, f, g):
    """f = rhs(x) and g = J(x) w from one complex step of the model's right-hand side in direction ``w``."""
    # complex step 1e-30: exact to round-off for any step this small, not a setting
    h = 1e-30
    for k in range(x.shape[0]):
        xc[k] = x[k] + 1j * h * w[k]
    rhs_into(xc, U, mu_0, P, fc)
    for i in range(x.shape[0]):
        f[i] = fc[i].real
        g[i] = fc[i].imag / h


@njit(cache=True)
def extended_system(u, U, mu_0, dU, dmu_0, P, ia, sc, wr, wi, delta, with_jacobian):
    """Residual and Jacobian of the extended Hopf system (the module docstring), compiled.

    ``u`` = (z, v_re, v_im, omega, gamma, a); ``U``, ``mu_0`` belong to u's gamma and ``dU``, ``dmu_0``
    are their derivatives in gamma (mu_0 from the balance equation); ``P`` is the packed parameter
    array with ``P[ia]`` = a; ``wr + i wi`` the phase vector w. The Jacobian (29 x 30 for the 9
    states) is exact in (v_re, v_im, omega) and in the equilibrium rows' z columns (the model's
    complex-step :func:`hpu.model.equations.jacobian`); the second derivatives d(J v)/dz,
    d(J v)/dgamma, d(J v)/da and df/dgamma, df/da are five-point central differences of step
    ``delta`` (scaled by max(1, |u_k|)) of the complex-step directional derivative J(x) v, which is
    exact to round-off: the error is O(delta^4) + O(eps / delta). For delta = 1e-4 it is about
    1e-11 relative (the entries move by < 1e-11 between delta = 1e-4 and 3e-5; a second-order
    stencil left 1.5e-8, the forward differences used before 1.4e-6).
    """
    n = sc.shape[0]
    m = 3 * n + 2
    x = u[:n] * sc
    vr, vi, om = u[n : 2 * n], u[2 * n : 3 * n], u[3 * n]
    xc = np.empty(n, np.complex128)
    fc = np.empty(n, np.complex128)
    J = np.empty((n, n))
    jacobian_into(x, U, mu_0, P, J, xc, fc)
    f = np.empty(n)
    rhs_into(x, U, mu_0, P, f)
    Jz = np.empty((n, n))
    for i in range(n):
        for k in range(n):
            Jz[i, k] = J[i, k] * sc[k] / sc[i]
    res = np.empty(m)
    for i in range(n):
        res[i] = f[i] / sc[i]
        ar, ai = 0.0, 0.0
        for k in range(n):
            ar += Jz[i, k] * vr[k]
            ai += Jz[i, k] * vi[k]
        res[n + i] = ar + om * vi[i]
        res[2 * n + i] = ai - om * vr[i]
    nr, ni = 0.0, 0.0
    for k in range(n):
        nr += wr[k] * vr[k] + wi[k] * vi[k]
        ni += wr[k] * vi[k] - wi[k] * vr[k]
    res[3 * n], res[3 * n + 1] = nr - 1.0, ni
    D = np.zeros((m, m + 1))
    if not with_jacobian:
        return res, D
    for i in range(n):
        for k in range(n):
            D[i, k] = Jz[i, k]
            D[n + i, n + k] = Jz[i, k]
            D[2 * n + i, 2 * n + k] = Jz[i, k]
        D[n + i, 2 * n + i] = om
        D[2 * n + i, n + i] = -om
        D[n + i, 3 * n] = vi[i]
        D[2 * n + i, 3 * n] = -vr[i]
        D[3 * n, n + i], D[3 * n, 2 * n + i] = wr[i], wi[i]
        D[3 * n + 1, n + i], D[3 * n + 1, 2 * n + i] = -wi[i], wr[i]
    wR, wI = vr * sc, vi * sc  # J_z v = (J (sc v)) / sc
    f_, gR, gI = np.empty(n), np.empty(n), np.empty(n)
    xs = x.copy()
    for k in range(n + 2):  # the z columns, then gamma, then a
        col = k if k < n else 3 * n + 1 + (k - n)
        d = delta * max(1.0, abs(u[col]))
        for j in range(4):  # the five-point stencil (-2, -1, 1, 2) d
            t = STENCIL_OFFSETS[j] * d
            Us, ms, Ps = U, mu_0, P
            if k < n:
                xs[k] = x[k] + t * sc[k]
            elif k == n:
                Us, ms = U + dU * t, mu_0 + dmu_0 * t
            else:
                Ps = P.copy()
                Ps[ia] += t
            _directional(xs, wR, Us, ms, Ps, xc, fc, f_, gR)
            _directional(xs, wI, Us, ms, Ps, xc, fc, f_, gI)
            c = STENCIL_WEIGHTS[j] / (12.0 * d)
            for i in range(n):
                D[n + i, col] += c * gR[i] / sc[i]
                D[2 * n + i, col] += c * gI[i] / sc[i]
                if k >= n:
                    D[i, col] += c * f_[i] / sc[i]
        if k < n:
            xs[k] = x[k]
    return res, D


@dataclass
class HopfSystem:
    """The extended Hopf system of one reading, with ``a`` = ``p.<parameter>`` free."""

    p: Parameters
    parameter: str
    sc: np.ndarray
    mg_form: str | None = None
    # the step of the second derivatives' five-point differences (extended_system; config ``analysis.codim2.delta``)
    delta: float = field(kw_only=True)
    # the refined operating equilibrium at a stroke limit (config ``analysis.stability.residual_tol``)
    residual_tol: float = field(kw_only=True)
    P: np.ndarray = field(init=False)
    w: np.ndarray = field(init=False)

    def __post_init__(self):
        if self.parameter not in PARAMETERS:
            raise ValueError(f"codim2: parameter {self.parameter!r} is not one of {', '.join(PARAMETERS)}")
        self.P = pack(self.p)
        self.w = np.zeros(N, complex)
        self._mg = generator_torque_of(self.p, self.mg_form)
        self._mt1 = turbine_torque_st(1.0, self.p)

    def _at(self, gamma: float, a: float):
        P = self.P.copy()
        P[PARAMETERS[self.parameter]] = a
        U = gamma * self.p.U_nom
        return P, U, solve_balance(U, self.p, self.mg_form).mu_0

    def balance(self, gamma: float) -> tuple[float, float, str]:
        """(mu_0, d mu_0 / d gamma, saturated) of the balance equation at ``gamma``: the slope by a complex
        step of M_G(U, theta_0) / M_T(1) where mu_0 is not clamped, 0 where it is."""
        U = gamma * self.p.U_nom
        b = solve_balance(U, self.p, self.mg_form)
        if b.saturated:
            return b.mu_0, 0.0, b.saturated
        # complex step 1e-30: exact to round-off for any step this small, not a setting
        h = 1e-30 * max(abs(U), 1.0)
        slope = (self._mg(U + 1j * h, self.p.theta_0, self.p) / self._mt1).imag / h * self.p.U_nom
        return b.mu_0, float(slope), ""

    def free_mu_0(self, gamma):
        """The balance equation's mu_0 before clamping, M_G(U, theta_0) / M_T(1) (as in solve_balance)."""
        return self._mg(gamma * self.p.U_nom, self.p.theta_0, self.p) / self._mt1

    def stroke_limit_ahead(self, gamma_from: float, gamma_to: float) -> tuple[float, str] | None:
        """Where mu_0(gamma) reaches a stroke limit (mu_min or mu_max) within reach of the step gamma_from ->
        gamma_to: (gamma_b, limit name), or None.

        "Within reach": mu_0(gamma_to) closer to the limit than ``REACH * delta``, so that the differences of
        :func:`extended_system` (2 delta in mu_Delta) or of the l1 forms (:func:`hpu.analysis.hopf.first_lyapunov`,
        h = 1e-4, 2 h) would cross the limit. gamma_b is the root of mu_0(gamma) = limit (brentq, xtol 1e-15).
        """
        p = self.p
        mu = self.free_mu_0(gamma_to)
        name, limit = ("mu_max", p.mu_max) if p.mu_max - mu < mu - p.mu_min else ("mu_min", p.mu_min)
        if abs(mu - limit) >= REACH * self.delta and p.mu_min < mu < p.mu_max:
            return None
        d0 = self.free_mu_0(gamma_from) - limit
        for k in range(40):  # lengthen the step until it crosses the limit (it ends within reach of it)
            g1 = gamma_from + 2.0**k * (gamma_to - gamma_from)
            if d0 * (self.free_mu_0(g1) - limit) <= 0:
                # xtol 1e-15: gamma_b to round-off, not a setting (Brent's method stops there on every machine)
                return brentq(lambda g: self.free_mu_0(g) - limit, gamma_from, g1, xtol=1e-15), name
        return None

    def boundary_point(self, u, t, gamma_b: float):
        """The point of the curve at ``gamma_b``, where the equilibrium reaches a stroke limit.

        The extended system is not smooth there (the servo's clamp chi_mu switches at mu_0 + mu_Delta = mu_max),
        so the point is the limit from the smooth side: the operating equilibrium at gamma_b
        (:func:`hpu.analysis.operating.operating_point`, mu_Delta = 0, the unclamped branch) and the value of a
        at which the eigenvalue pair of the curve (the one nearest i omega of the tangent's prediction) has zero
        real part, by brentq in a on the model's complex-step Jacobian. None if that fails, or if the pair's
        frequency is more than 5 % off the prediction (another pair than the curve's).
        """
        z, _, _, om, gamma, a = self.split(u)
        tg = t[3 * N + 1]
        if tg == 0.0:
            return None
        step = (gamma_b - gamma) / tg
        a_pred, om_pred = a + step * t[3 * N + 2], om + step * t[3 * N]
        eq = operating_point(gamma_b, self.p, self.mg_form, residual_tol=self.residual_tol, P=self.P)
        if eq.status != "ok":
            return None

        def mode(a_):
            P = self.P.copy()
            P[PARAMETERS[self.parameter]] = a_
            Jz = jacobian(eq.x, eq.U, eq.mu_0, P) * self.sc[None, :] / self.sc[:, None]
            lam, V = np.linalg.eig(Jz)
            i = int(np.argmin(np.abs(lam - 1j * om_pred)))
            return lam[i], V[:, i]

        lo, hi = a_pred, a_pred
        width = abs(a_pred - a) + 1e-9 * abs(a_pred)
        for _ in range(30):
            lo, hi = a_pred - width, a_pred + width
            if mode(lo)[0].real * mode(hi)[0].real <= 0:
                break
            width *= 2
        else:
            return None
        # xtol 1e-15, rtol 4 eps: a to round-off, not a setting (Brent's method stops there on every machine)
        a_b = brentq(lambda a_: mode(a_)[0].real, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps)
        lam, v = mode(a_b)
        if abs(lam.imag - om_pred) > 0.05 * abs(om_pred):  # another pair than the curve's
            return None
        v = v / np.vdot(self.w, v)  # <w, v> = 1, the phase condition of the system
        u_b = np.concatenate([eq.x / self.sc, v.real, v.imag, [lam.imag, gamma_b, a_b]])
        return u_b if np.max(np.abs(self.residual(u_b))) < 1e-8 else None

    def split(self, u):
        """(z, v_re, v_im, omega, gamma, a) of the unknowns ``u``."""
        return u[:N], u[N : 2 * N], u[2 * N : 3 * N], u[3 * N], u[3 * N + 1], u[3 * N + 2]

    def evaluate(self, u, with_jacobian: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """(residual, 29 x 30 Jacobian) at ``u`` (:func:`extended_system`)."""
        gamma, a = float(u[3 * N + 1]), float(u[3 * N + 2])
        mu_0, dmu_0, _ = self.balance(gamma)
        P = self.P.copy()
        P[PARAMETERS[self.parameter]] = a
        return extended_system(np.ascontiguousarray(u, dtype=float), gamma * self.p.U_nom, mu_0, self.p.U_nom,
                               dmu_0, P, PARAMETERS[self.parameter], self.sc, self.w.real.copy(),
                               self.w.imag.copy(), self.delta, with_jacobian)  # fmt: skip

    def residual(self, u) -> np.ndarray:
        """The extended system: f(x) = 0, J v = i omega v and the normalisation <w, v> = 1."""
        return self.evaluate(u, with_jacobian=False)[0]

    def jac(self, u) -> np.ndarray:
        """The 29 x 30 Jacobian of the extended system (:func:`extended_system`)."""
        return self.evaluate(u)[1]

    def set_phase(self, u) -> None:
        """Fix the normalisation vector w = v / <v, v> from the eigenvector of ``u``."""
        _, vr, vi, *_ = self.split(u)
        v = vr + 1j * vi
        self.w = v / np.vdot(v, v)

    def state(self, u):
        """(x, U, mu_0, P) of a point of the curve."""
        z, _, _, _, gamma, a = self.split(u)
        P, U, mu_0 = self._at(gamma, a)
        return z * self.sc, U, mu_0, P
