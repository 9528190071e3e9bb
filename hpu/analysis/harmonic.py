"""Harmonic balance for the deadband cycles: the describing function, its prediction and the
epsilon-continuation to a true cycle (the method of Leonov and Kuznetsov for hidden oscillations).

Leonov and Kuznetsov locate hidden attractors by harmonic linearisation: the nonlinearity phi(sigma)
of x' = P x + q phi(r^T x) is replaced by its describing function N(A) (the gain of the first
harmonic of phi(A sin wt)), a cycle is predicted where the linear system with the gain k = N(A)
has a pair of eigenvalues +- i omega on the imaginary axis, and the prediction is continued by
shooting in a parameter epsilon from the system x' = P_0 x + q epsilon phi_0 (P_0 = P + k q r^T,
phi_0 = phi - k sigma), which the prediction solves to first order, to the full system at
epsilon = 1 (Leonov and Kuznetsov, Int. J. Bifurcation and Chaos 23, 1330002, 2013).

Here phi is the governor's deadband chi_s (Sec. governor, :func:`hpu.model.governor.chi_s`), of
half-width delta = z/2, acting on the slip s:

* :func:`deadband_df`: N(A) = 1 - (2/pi) (asin(delta/A) + (delta/A) sqrt(1 - (delta/A)^2)), A > delta;
  :func:`saturation_df`: the describing function of the saturations (the rate limiter chi_rho, the
  stroke saturation chi_mu), N(A) = (2/pi)(asin(r/A) + (r/A) sqrt(1 - (r/A)^2)) for A > r;
* :func:`prediction`: at each gamma, the gain k* in (0, 1) at which the critical real part of the
  Jacobian with chi_s replaced by k* s vanishes, the frequency omega there, and the amplitude A*
  with N(A*) = k* (the deadband's describing function is increasing, so A* is unique);
* :func:`epsilon_continuation`: the homotopy chi_eps(s) = k* s + eps (chi_s(s) - k* s) from the
  predicted harmonic x_eq + Re(c v e^{i omega t}) (v the critical eigenvector, |c v_s| = A*) at
  eps_0, continued to eps = 1 by shooting (Newton on (x0, T) with s(0) = 0 as phase condition,
  DOP853 with the variational equation, the Jacobian by complex step).

The rate limiter and the stroke limits are inactive on the default cycles (|eta| < 0.13 against
+-1, config ``parameters.governor.rho_o``), so their describing functions are 1 there; they are
evaluated for the record.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from numba import njit
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from hpu.analysis.operating import critical_mode, operating_point
from hpu.model import equations as model
from hpu.model.governor import DEADBAND_NEGLECTED, DEADBAND_RESPECTED, chi_s, servo_rate
from hpu.model.params import Parameters


def deadband_df(A, z: float):
    """Describing function of the deadband chi_s of width z (half-width delta = z/2) at amplitude A."""
    A = np.asarray(A, dtype=float)
    # 1e-300: a division guard at A = 0 (round-off; the result there is 0), not a setting
    r = np.clip(0.5 * z / np.maximum(A, 1e-300), 0.0, 1.0)
    return np.where(A > 0.5 * z, 1.0 - (2.0 / np.pi) * (np.arcsin(r) + r * np.sqrt(1.0 - r**2)), 0.0)


def saturation_df(A, limit: float):
    """Describing function of the unit-slope saturation at +-``limit`` (chi_rho, chi_mu) at amplitude A."""
    A = np.asarray(A, dtype=float)
    # 1e-300: a division guard at A = 0 (round-off; the result there is 1), not a setting
    r = np.clip(limit / np.maximum(A, 1e-300), 0.0, 1.0)
    return np.where(A > limit, (2.0 / np.pi) * (np.arcsin(r) + r * np.sqrt(1.0 - r**2)), 1.0)


def deadband_amplitude(k: float, z: float) -> float:
    """The amplitude A > z/2 with N(A) = k (0 < k < 1), by Brent's method on log A."""
    # 1 + 1e-12: just above the deadband's edge (round-off), where N(A) = 0; Brent in log A to round-off (1e-14)
    lo = 0.5 * z * (1 + 1e-12)
    hi = 0.5 * z * 1e9
    # xtol 1e-14 in log A: round-off, not a setting
    return float(np.exp(brentq(lambda u: float(deadband_df(np.exp(u), z)) - k, np.log(lo), np.log(hi), xtol=1e-14)))


# --------------------------------------------------------------------------------------
# the prediction
# --------------------------------------------------------------------------------------
def gain_jacobian(J: np.ndarray, k: float) -> np.ndarray:
    """The Jacobian of the neglected-deadband model with chi_s(s) = s replaced by k s.

    chi_s enters only the governor's equation (state mu_Delta, row 8) through s (column 1), and with
    the rate limiter inactive linearly, so the gain scales that one entry (the paper's j_92).
    """
    Jk = np.array(J, dtype=float)
    Jk[8, 1] *= k
    return Jk


@dataclass
class Prediction:
    """The harmonic-balance prediction at one gamma."""

    gamma: float
    k: float  # the describing-function gain at which the critical pair is on the imaginary axis
    omega: float  # its frequency [rad/s]
    A: float  # amplitude of s with N(A) = k
    x_eq: np.ndarray
    v: np.ndarray  # critical eigenvector at gain k, scaled so that v_s = A (real, positive)
    status: str = "ok"
    reason: str = ""

    @property
    def period(self) -> float:
        """The period 2 pi / omega of the predicted oscillation [s]."""
        return 2 * np.pi / self.omega

    def harmonic(self, t: np.ndarray) -> np.ndarray:
        """x_eq + Re(v e^{i omega t}) at times ``t`` (rows)."""
        return self.x_eq[None, :] + np.real(self.v[None, :] * np.exp(1j * self.omega * np.asarray(t))[:, None])


def prediction(p: Parameters, gamma: float, residual_tol: float) -> Prediction:
    """The harmonic balance of the deadband at ``gamma`` (module docstring); status "none" where no k in (0, 1) balances.

    The operating point is refined to ``residual_tol`` (config ``analysis.stability.residual_tol``)."""
    pn = p.replace(deadband="neglected")
    op = operating_point(gamma, pn, residual_tol=residual_tol)
    J = op.jacobian()

    def alpha(k):
        return critical_mode(gain_jacobian(J, k)).eigenvalue.real

    a0, a1 = alpha(1e-9), alpha(1.0)
    if not (a0 < 0 < a1):
        return Prediction(gamma, np.nan, np.nan, np.nan, op.x, np.full(p.n_states, np.nan), "none",
                          f"no gain in (0, 1) balances: alpha(0) = {a0:.3g}, alpha(1) = {a1:.3g}")  # fmt: skip
    # xtol, rtol 1e-15: the gain to round-off, not a setting (Brent's method stops there on every machine)
    k = brentq(alpha, 1e-9, 1.0, xtol=1e-15, rtol=1e-15)
    cm = critical_mode(gain_jacobian(J, k), vectors="right")
    A = deadband_amplitude(k, p.z)
    v = cm.right * (A / cm.right[1])  # v_s = A: s(t) = A cos(omega t)
    return Prediction(gamma, float(k), float(cm.eigenvalue.imag), A, op.x, v)


# --------------------------------------------------------------------------------------
# the epsilon-homotopy and its cycles
# --------------------------------------------------------------------------------------
@njit(cache=True)
def homotopy_rhs(x, U, mu_0, P, k, eps):
    """System (model) with chi_s(s) replaced by chi_eps(s) = k s + eps (chi_s(s) - k s).

    ``P`` packs the parameters with the deadband neglected; the deadband chi_s (width P[Z_]) is
    :func:`hpu.model.governor.chi_s`, and the governor :func:`hpu.model.governor.servo_rate` sees
    chi_eps(s) as its (neglected-deadband) input.
    """
    out = np.empty_like(x)
    model.rhs_into(x, U, mu_0, P, out)
    s = x[1]
    s_eff = k * s + eps * (chi_s(s, P[model.Z_], DEADBAND_RESPECTED) - k * s)
    out[8] = servo_rate(
        s_eff, x[8], mu_0, P[model.SIGMA], P[model.T_C], P[model.Z_], P[model.RHO_O], P[model.RHO_C],
        P[model.MU_MIN], P[model.MU_MAX], DEADBAND_NEGLECTED, int(P[model.FORM]), int(P[model.STROKE]),
    )  # fmt: skip
    return out


@njit(cache=True)
def homotopy_jacobian(x, U, mu_0, P, k, eps):
    """d homotopy_rhs / d x by complex step (the branches of the deadband are those of the real point)."""
    n = x.shape[0]
    J = np.empty((n, n))
    xc = x.astype(np.complex128)
    for j in range(n):
        # complex step 1e-30: exact to round-off for any step this small, not a setting
        h = 1e-30 * max(abs(x[j]), 1.0)
        xc[j] = x[j] + 1j * h
        f = homotopy_rhs(xc, U, mu_0, P, k, eps)
        for i in range(n):
            J[i, j] = f[i].imag / h
        xc[j] = x[j]
    return J


@dataclass
class Cycle:
    """A periodic orbit of the homotopy at one epsilon."""

    eps: float
    x0: np.ndarray
    T: float
    residual: float
    multipliers: np.ndarray
    amplitude_s: float  # peak-to-peak
    status: str = "ok"
    reason: str = ""

    @property
    def max_abs_floquet(self) -> float:
        """The largest non-trivial Floquet multiplier (the one nearest 1 dropped)."""
        m = self.multipliers
        if m is None or len(m) == 0:
            return float("nan")
        i = int(np.argmin(np.abs(m - 1.0)))
        return float(np.max(np.abs(np.delete(m, i))))


#: Newton steps :func:`shoot` takes at most: a method constant, not a setting (the accuracy is ``newton_tol``).
#: A converging solve stops well before it; one that has not converged by then is reported as failed with its
#: residual
SHOOT_MAX_STEPS = 25


def shoot(x0, T0, U, mu_0, P, k, eps, scale, rtol: float, tol: float) -> Cycle:
    """Newton on (x0 with s(0) fixed, T): phi_T(x0) = x0 for the homotopy at ``eps`` (DOP853, variational equation)."""
    n = len(x0)
    atol = np.concatenate([rtol * scale, np.full(n * n, rtol)])

    def var(t, z):
        x = z[:n]
        return np.concatenate([homotopy_rhs(x, U, mu_0, P, k, eps),
                               (homotopy_jacobian(x, U, mu_0, P, k, eps) @ z[n:].reshape(n, n)).ravel()])  # fmt: skip

    def flow(x, T, t_eval=None):
        return solve_ivp(var, (0.0, T), np.concatenate([x, np.eye(n).ravel()]), method="DOP853", rtol=rtol,
                         atol=atol, t_eval=t_eval)  # fmt: skip

    x, T = np.array(x0, dtype=float), float(T0)
    free = [j for j in range(n) if j != 1]
    res = np.inf
    for _ in range(SHOOT_MAX_STEPS):
        sol = flow(x, T)
        if sol.status != 0 or not np.all(np.isfinite(sol.y[:, -1])):
            return Cycle(eps, x, T, np.inf, np.array([]), np.nan, "failed", f"integration: {sol.message}")
        xT, M = sol.y[:n, -1], sol.y[n:, -1].reshape(n, n)
        r = (xT - x) / scale
        res = float(np.max(np.abs(r)))
        if res < tol:
            break
        A = np.column_stack([((M - np.eye(n)) / scale[:, None])[:, free] * scale[free][None, :],
                             homotopy_rhs(xT, U, mu_0, P, k, eps) / scale])  # fmt: skip
        try:
            dz = np.linalg.solve(A, -r)
        except np.linalg.LinAlgError:
            return Cycle(eps, x, T, res, np.array([]), np.nan, "failed", "Newton: singular Jacobian")
        x[free] += dz[:-1] * scale[free]
        T += dz[-1]
        if T <= 0:
            return Cycle(eps, x, T, res, np.array([]), np.nan, "failed", "Newton: period became non-positive")
    else:
        return Cycle(
            eps, x, T, res, np.array([]), np.nan, "failed", f"Newton: residual {res:.2e} after {SHOOT_MAX_STEPS} steps"
        )
    t = np.linspace(0.0, T, 2049)
    sol = flow(x, T, t_eval=t)
    M = sol.y[n:, -1].reshape(n, n)
    s = sol.y[1]
    return Cycle(eps, x, T, res, np.linalg.eigvals(M), float(s.max() - s.min()))


@dataclass(frozen=True)
class HarmonicSettings:
    """Settings of the harmonic-balance study (config ``analysis.harmonic``)."""

    gamma_grid: tuple[float, float, int]
    continuation_gammas: tuple[float, ...]
    eps: tuple[float, ...]
    rtol: float
    newton_tol: float

    @classmethod
    def from_config(cls, c: dict) -> "HarmonicSettings":
        """From ``analysis.harmonic``; the epsilon steps must increase to 1 (the deadband itself)."""
        eps = [float(x) for x in c["eps"]]
        if eps[-1] != 1.0 or any(b <= a for a, b in zip(eps, eps[1:], strict=False)):
            raise ValueError(f"analysis.harmonic.eps: {eps} must increase strictly and end at 1.0 (the full system)")
        g = c["gamma_grid"]
        return cls((float(g["start"]), float(g["stop"]), int(g["num"])), tuple(float(x) for x in c["continuation_gammas"]),
                   tuple(float(x) for x in c["eps"]), float(c["rtol"]), float(c["newton_tol"]))  # fmt: skip


def epsilon_continuation(p: Parameters, pred: Prediction, s: HarmonicSettings, scale) -> list[Cycle]:
    """The homotopy's cycles from the predicted harmonic at eps[0] to eps = 1 (each start the previous cycle)."""
    pn = p.replace(deadband="neglected")
    op = operating_point(pred.gamma, pn)
    P = model.pack(pn)
    x = pred.harmonic(np.array([-0.25 * pred.period]))[0]  # s(0) = A cos(-pi/2) = 0: on the phase condition
    T = pred.period
    out = []
    for eps in s.eps:
        c = shoot(x, T, op.U, op.mu_0, P, pred.k, eps, scale, s.rtol, s.newton_tol)
        out.append(c)
        if c.status != "ok":
            break
        x, T = c.x0, c.T
    return out


def harmonic_tables(p: Parameters, s: HarmonicSettings, scale, residual_tol: float) -> dict[str, pd.DataFrame]:
    """The prediction over ``s.gamma_grid`` and the epsilon-continuation at ``s.continuation_gammas``
    (the predictions at operating points refined to ``residual_tol``).

    ``p`` is the faithful default (any deadband reading; the deadband's width is ``p.z``).
    """
    rows = []
    for g in np.linspace(*s.gamma_grid):
        pr = prediction(p, float(g), residual_tol)
        rows.append({"gamma": float(g), "k": pr.k, "omega": pr.omega, "period": 2 * np.pi / pr.omega,
                     "A": pr.A, "amplitude_s": 2 * pr.A, "amplitude_theta": 2 * abs(pr.v[0]),
                     "rate_limit_df": float(saturation_df(p.sigma * pr.A, p.rho_c)) if pr.status == "ok" else np.nan,
                     "status": pr.status, "reason": pr.reason})  # fmt: skip
    cont = []
    for g in s.continuation_gammas:
        pr = prediction(p, float(g), residual_tol)
        if pr.status != "ok":
            cont.append({"gamma": g, "eps": np.nan, "status": pr.status, "reason": pr.reason})
            continue
        for c in epsilon_continuation(p, pr, s, scale):
            cont.append({"gamma": g, "k": pr.k, "eps": c.eps, "period": c.T, "amplitude_s": c.amplitude_s,
                         "max_abs_floquet": c.max_abs_floquet, "residual": c.residual,
                         "pred_period": pr.period, "pred_amplitude_s": 2 * pr.A, "status": c.status,
                         "reason": c.reason})  # fmt: skip
    return {"prediction": pd.DataFrame(rows), "continuation": pd.DataFrame(cont)}
