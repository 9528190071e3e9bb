"""All equilibria of system (model) for one voltage, Sec. "Local analysis".

With mu_0 fixed by the balance equation (:func:`hpu.analysis.balance.solve_balance`), an
equilibrium has s = 0, mu_D = 0, Q = C mu_0 sqrt(p_u - p_l), E_q = E_r,
E_rd = E_rq = 0, and theta = theta_0 + theta_D a root of

    M_G(U, theta) = M_T(mu_0, omega_0)          (eq. balance)

on [0, 2 pi). M_G is a trigonometric polynomial of degree 2 in theta (the product
of two currents linear in sin and cos), so there are 0 to 4 roots, as the paper
says. Each root gives a putative equilibrium (:func:`hpu.model.equations.steady_state`),
which is refined on the full nine-state right-hand side by a Newton iteration in
scaled coordinates with the complex-step Jacobian (the paper used MATLAB's
lsqnonlin) to a relative residual <= ``tol`` (:func:`relative_residual`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from hpu.analysis.balance import generator_torque_of, turbine_torque_st
from hpu.analysis.operating import (
    Spectrum,
    critical_mode,
    operating_point,
    refine,
    relative_residual,
    sorted_eigenvalues,
)
from hpu.model.equations import jacobian, pack, steady_currents, steady_currents_printed, steady_state
from hpu.model.params import Parameters
from hpu.model.states import STATE_NAMES

TWO_PI = 2.0 * np.pi


def putative_state(U: float, theta: float, mu_0: float, p: Parameters, printed_currents: bool = False,
                   printed_psi_rq: bool = False) -> np.ndarray:  # fmt: skip
    """A putative equilibrium built from the steady-state closed forms of Sec. "Operating modes".

    With both flags False this is :func:`hpu.model.equations.steady_state` (an equilibrium when mu_0
    balances at theta). ``printed_currents``: i_d^st, i_q^st from the printed closed forms
    (:func:`hpu.model.equations.steady_currents_printed`, +r U cos(theta) in i_q where the stator equations
    give -r U cos(theta)). ``printed_psi_rq``: Psi_rq^st = x_aq^2/x_rd i_q as printed (the flux
    equations give x_aq^2/x_rq i_q). The other printed Psi^st agree with the flux equations.
    """
    currents = steady_currents_printed if printed_currents else steady_currents
    i_d, i_q = currents(U, theta, p)
    psi_dr = np.linalg.solve(p.D_inv, np.array([i_d, p.E_r, 0.0]))
    psi_qr = np.linalg.solve(p.Q_inv, np.array([i_q, 0.0]))
    Q = p.C * mu_0 * np.sqrt(p.p_u - p.p_l)
    x = np.array([theta - p.theta_0, 0.0, Q, psi_dr[0], psi_qr[0], psi_dr[1], psi_dr[2], psi_qr[1], 0.0])
    if printed_psi_rq:
        x[7] = p.x_aq**2 / p.x_rd * i_q
    return x


def printed_putative_equilibria(gamma: float, p: Parameters) -> list[dict]:
    """Every putative equilibrium built from the printed closed forms alone (no refinement).

    mu_0 from the printed M_G, theta the roots of the printed M_G(U, theta) = M_T(mu_0), the
    state from :func:`putative_state` with the printed currents and Psi_rq^st. Returns dicts
    theta, x, mu_0, residual (relative residual on the model) and eigenvalues.
    """
    bal = operating_point(gamma, p, "printed")
    if bal.status != "ok":
        return []
    U, P = bal.U, pack(p)
    out = []
    roots = theta_roots(U, bal.mu_0, p, "printed")
    theta_op = bal.theta % TWO_PI
    if roots:
        k = int(np.argmin([abs(np.angle(np.exp(1j * (t - theta_op)))) for t in roots]))
        roots = [theta_op] + sorted(t for i, t in enumerate(roots) if i != k)
    for idx, theta in enumerate(roots):
        x = putative_state(U, theta, bal.mu_0, p, printed_currents=True, printed_psi_rq=True)
        out.append({"index": idx, "theta": theta % TWO_PI, "x": x, "mu_0": bal.mu_0, "U": U,
                    "residual": relative_residual(x, U, bal.mu_0, P),
                    "eigenvalues": sorted_eigenvalues(jacobian(x, U, bal.mu_0, P))})  # fmt: skip
    return out


@dataclass(frozen=True)
class Equilibrium(Spectrum):
    """One equilibrium of system (model)."""

    gamma: float
    U: float
    mu_0: float
    index: int  # 0 for theta = theta_0 (the operating point), 1.. for the others, by theta
    theta: float  # theta_0 + theta_D^st, in [0, 2 pi)
    x: np.ndarray = field(repr=False)  # the refined state
    residual: float  # relative residual after refinement
    residual_putative: float  # relative residual of the closed-form state
    iterations: int
    eigenvalues: np.ndarray = field(repr=False)
    status: str  # "ok" or "not_converged"
    reason: str = ""


#: intervals of [0, 2 pi) :func:`theta_roots` brackets the balance's roots on: a method constant, not a setting.
#: The grid only brackets the sign changes of M_G - M_T; Brent's method takes each root to round-off, so the
#: roots do not depend on it as long as no two lie in one interval (2 pi / 4096 rad)
THETA_BRACKETS = 4096


def theta_roots(U: float, mu_0: float, p: Parameters, mg_form: str | None = None) -> list[float]:
    """All theta in [0, 2 pi) with M_G(U, theta) = M_T(mu_0) (eq. balance), by bracketing on
    :data:`THETA_BRACKETS` intervals."""
    mg = generator_torque_of(p, mg_form)
    target = turbine_torque_st(mu_0, p)
    grid = np.linspace(0.0, TWO_PI, THETA_BRACKETS + 1)
    g = mg(U, grid, p) - target
    roots = []
    for i in range(THETA_BRACKETS):
        if g[i] == 0.0:
            roots.append(float(grid[i]))
        elif g[i] * g[i + 1] < 0.0:
            # xtol, rtol 1e-15: the angle to round-off, not a setting (Brent's method stops there on every machine)
            roots.append(float(brentq(lambda t: mg(U, t, p) - target, grid[i], grid[i + 1], xtol=1e-15, rtol=1e-15)))
    return roots


def find_equilibria(gamma: float, p: Parameters, mg_form: str | None = None, *, tol: float) -> list[Equilibrium]:
    """Every equilibrium with theta in [0, 2 pi) at U = gamma U_nom, refined and classified.

    mu_0 comes from :func:`hpu.analysis.balance.solve_balance` (clamped and balanced by theta where it
    saturates). Index 0 is the root nearest the balance angle (theta_0 unless mu_0 saturates). Each is refined
    to the relative residual ``tol`` (config ``analysis.stability.residual_tol``).
    """
    bal = operating_point(gamma, p, mg_form)
    if bal.status != "ok":
        return []
    U, P = bal.U, pack(p)
    roots = theta_roots(U, bal.mu_0, p, mg_form)
    if not roots:
        return []
    theta_op = bal.theta % TWO_PI
    dist = [abs(np.angle(np.exp(1j * (t - theta_op)))) for t in roots]
    order = [int(np.argmin(dist))] + [i for i in np.argsort(roots) if i != int(np.argmin(dist))]
    out = []
    for idx, i in enumerate(order):
        theta = roots[i] if idx else theta_op
        x0 = steady_state(U, theta - p.theta_0, bal.mu_0, p)
        res0 = relative_residual(x0, U, bal.mu_0, P)
        x, res, it = refine(x0, U, bal.mu_0, P, tol=tol)
        ev = sorted_eigenvalues(jacobian(x, U, bal.mu_0, P))
        ok = res <= tol and np.all(np.isfinite(x))
        out.append(
            Equilibrium(
                gamma=gamma,
                U=U,
                mu_0=bal.mu_0,
                index=idx,
                theta=(p.theta_0 + x[0]) % TWO_PI,
                x=x,
                residual=res,
                residual_putative=res0,
                iterations=it,
                eigenvalues=ev,
                status="ok" if ok else "not_converged",
                reason="" if ok else f"relative residual {res:.3g} > {tol:g} after {it} Newton steps",
            )
        )
    return out


def putative_row(eq: dict, gamma: float, labels: dict) -> dict:
    """A results row for a putative (unrefined) equilibrium of :func:`printed_putative_equilibria`."""
    ev = eq["eigenvalues"]
    lam = critical_mode(ev).eigenvalue
    row = dict(labels)
    row.update(gamma=gamma, U=eq["U"], mu_0=eq["mu_0"], index=eq["index"], theta=eq["theta"])
    row.update({name: float(v) for name, v in zip(STATE_NAMES, eq["x"], strict=True)})
    row.update(
        residual=eq["residual"], residual_putative=eq["residual"], newton_steps=0, max_real=float(ev.real.max()),
        n_unstable=int((ev.real > 0).sum()), crit_re=lam.real, crit_im=lam.imag,
        stability="stable" if ev.real.max() < 0 else "unstable", status="unrefined",
        reason="printed closed forms, not an equilibrium of the model",
    )  # fmt: skip
    return row


def equilibrium_row(eq: Equilibrium, labels: dict) -> dict:
    """A results row: labels, gamma, index, theta, state, residuals, eigenvalue summary, stability."""
    lam = critical_mode(eq.eigenvalues).eigenvalue
    real_ev = eq.eigenvalues[np.abs(eq.eigenvalues.imag) <= 1e-8 * np.abs(eq.eigenvalues).max()]
    row = dict(labels)
    row.update(gamma=eq.gamma, U=eq.U, mu_0=eq.mu_0, index=eq.index, theta=eq.theta)
    row.update({name: float(v) for name, v in zip(STATE_NAMES, eq.x, strict=True)})
    row.update(
        residual=eq.residual,
        residual_putative=eq.residual_putative,
        newton_steps=eq.iterations,
        max_real=eq.max_real,
        n_unstable=int((eq.eigenvalues.real > 0).sum()),
        crit_re=lam.real,
        crit_im=lam.imag,
        max_real_real_ev=float(real_ev.real.max()) if real_ev.size else float("nan"),
        stability="stable" if eq.stable else "unstable",
        status=eq.status,
        reason=eq.reason,
    )
    return row


def no_equilibrium_row(gamma: float, p: Parameters, labels: dict, reason: str) -> dict:
    """A row recording that no equilibrium exists (or the balance failed) at this gamma."""
    row = dict(labels)
    row.update(gamma=gamma, U=gamma * p.U_nom, index=-1, status="no_equilibrium", reason=reason)
    return row
