"""The balance equation (balance) M_T(mu_0, omega_0) = M_G(U, theta_0) and the power P(U, theta).

Sec. "Mathematical model of hydropower unit. Operating modes".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from hpu.model.equations import steady_currents
from hpu.model.params import Parameters
from hpu.model.readings import reading


def turbine_torque_st(mu_0, p: Parameters):
    """M_T(mu_0, omega_0) = k C (p_u - p_l)^(3/2) mu_0 / omega_0^2 (eq. balance)."""
    return p.k * p.C * (p.p_u - p.p_l) ** 1.5 * mu_0 / p.omega_0**2


def generator_torque_st(U, theta, p: Parameters):
    """M_G(U, theta) = psi_d i_q - psi_q i_d at the steady state, from the steady currents.

    With E_q = E_r and E_rd = E_rq = 0: psi_d = x_d i_d + E_r, psi_q = x_q i_q, so
    M_G = (x_d - x_q) i_d i_q + E_r i_q. The same for both flux readings.
    """
    i_d, i_q = steady_currents(U, theta, p)
    return (p.x_d - p.x_q) * i_d * i_q + p.E_r * i_q


def generator_torque_printed(U, theta, p: Parameters):
    """The paper's closed-form M_G(U, theta), as printed under (balance).

    The printed first fraction, r (x_d - x_q) / (r^2 + x_d x_q))^2, has an unbalanced
    parenthesis; it is read as r (x_d - x_q) / (r^2 + x_d x_q)^2.
    """
    r, xd, xq, E = p.r, p.x_d, p.x_q, p.E_r
    det = r**2 + xd * xq
    sin, cos = np.sin(theta), np.cos(theta)
    bracket = (
        -(U**2) * xd * sin**2
        + U**2 * xq * cos**2
        - (r**2 - xd * xq) / r * U**2 * sin * cos
        - E * (xd * xq - r**2) / r * U * sin
        + 2 * xq * E * U * cos
    )
    return (
        r * (xd - xq) / det**2 * bracket
        - E / det * (-xd * U * sin + r * U * cos)
        + r * xq * E * (xd - xq) / det**2
        - r * E**2 / det
    )


def generator_torque_closed_form(U, theta, p: Parameters):
    """Our closed form of M_G(U, theta) = (x_d - x_q) i_d^st i_q^st + E_r i_q^st, expanded.

    Compared with the printed formula (:func:`generator_torque_printed`), four terms differ:
    the bracket's first two terms have the opposite sign (+U^2 x_d sin^2, -U^2 x_q cos^2), the
    constant r x_q E_r (x_d - x_q)/det^2 is -r x_q E_r^2 (x_d - x_q)/det^2 (sign and a missing
    square), and the last term is +r E_r^2/det. All four vanish with r -> 0, so the printed
    formula is exact for r = 0; at r = 0.0034 the first two give the ~0.5 % difference.
    """
    r, xd, xq, E = p.r, p.x_d, p.x_q, p.E_r
    det = r**2 + xd * xq
    sin, cos = np.sin(theta), np.cos(theta)
    bracket = (
        U**2 * xd * sin**2
        - U**2 * xq * cos**2
        - (r**2 - xd * xq) / r * U**2 * sin * cos
        - E * (xd * xq - r**2) / r * U * sin
        + 2 * xq * E * U * cos
    )
    return (
        r * (xd - xq) / det**2 * bracket
        - E / det * (-xd * U * sin + r * U * cos)
        - r * xq * E**2 * (xd - xq) / det**2
        + r * E**2 / det
    )


def power(U, theta, p: Parameters, form: str = "printed"):
    """Instantaneous power P(U, theta) at the steady state (Sec. "Operating modes").

    ``form="printed"``: P = -3/2 (i_d U sin(theta) + i_q U cos(theta)), as printed.
    ``form="park"``: P = 3/2 (u_d i_d + u_q i_q) with u_d = -U sin(theta), u_q = U cos(theta).
    """
    i_d, i_q = steady_currents(U, theta, p)
    if form == "printed":
        return -1.5 * (i_d * U * np.sin(theta) + i_q * U * np.cos(theta))
    if form == "park":
        return 1.5 * (-U * np.sin(theta) * i_d + U * np.cos(theta) * i_q)
    raise ValueError(f"power: form {form!r} is not one of 'printed', 'park'")


MG_FORMS = {"currents": generator_torque_st, "printed": generator_torque_printed}


def generator_torque_of(p: Parameters, mg_form: str | None = None):
    """M_G(U, theta, p) of the reading ``mg_form`` (model.reading.mg_form; ``None``: ``p.mg_form``)."""
    return MG_FORMS[reading("mg_form").check(p.mg_form if mg_form is None else mg_form)]


@dataclass(frozen=True)
class BalanceSolution:
    """Solution of the balance equation at one voltage."""

    U: float
    mu_0: float  # guide-vane setting, clamped to [mu_min, mu_max]
    theta: float  # theta_0 + theta_D^st, = theta_0 unless mu_0 saturates
    saturated: str  # "", "mu_min" or "mu_max"
    status: str  # "ok" or the reason for failure


def solve_balance(U: float, p: Parameters, mg_form: str | None = None) -> BalanceSolution:
    """Solve M_T(mu_0) = M_G(U, theta_0) for mu_0 (eq. balance), M_G of the reading ``mg_form`` (default ``p.mg_form``).

    M_T is linear in mu_0, so mu_0 = M_G(U, theta_0) / M_T(1). Where mu_0 falls outside
    [mu_min, mu_max] it is clamped and the balance is attained by theta instead
    (M_T(mu_clamped) = M_G(U, theta)), as the paper describes; the root in theta nearest
    theta_0 on the stable side is taken. If no theta balances, status says so.
    """
    mg = generator_torque_of(p, mg_form)
    mu = float(mg(U, p.theta_0, p) / turbine_torque_st(1.0, p))
    if p.mu_min <= mu <= p.mu_max:
        return BalanceSolution(U, mu, p.theta_0, "", "ok")
    which = "mu_min" if mu < p.mu_min else "mu_max"
    mu_c = p.mu_min if which == "mu_min" else p.mu_max
    target = turbine_torque_st(mu_c, p)
    theta = _theta_balancing(U, target, p, mg)
    if theta is None:
        return BalanceSolution(U, mu_c, float("nan"), which, "no theta balances M_T(mu clamped)")
    return BalanceSolution(U, mu_c, theta, which, "ok")


def _theta_balancing(U, target, p, mg):
    """Root of M_G(U, theta) = target nearest theta_0 on [-pi/2, theta of max M_G]."""
    grid = np.linspace(-np.pi / 2, np.pi, 2001)
    g = mg(U, grid, p) - target
    i_max = int(np.argmax(g))
    # scan the rising branch through theta_0 (the operating side of the torque-angle curve)
    for i in range(i_max):
        if g[i] == 0.0:
            return float(grid[i])
        if g[i] * g[i + 1] < 0.0:
            # xtol 1e-14: the angle to round-off (theta ~ 1 rad), not a setting: Brent stops there on every machine
            return float(brentq(lambda t: mg(U, t, p) - target, grid[i], grid[i + 1], xtol=1e-14))
    return None


def air_gap_power_check(U, theta, p: Parameters) -> dict:
    """Energy balance at the steady state: which power formula is the generator output.

    At s = 0 the shaft power in per-unit is M_G (omega = 1 p.u.), the stator copper loss is
    r (i_d^2 + i_q^2), so the electrical output must be M_G - r (i_d^2 + i_q^2). Returns that
    and (2/3) of both power forms of :func:`power` (the 3/2 is the amplitude-invariant Park factor).
    """
    i_d, i_q = steady_currents(U, theta, p)
    return {
        "P_shaft": generator_torque_st(U, theta, p),
        "P_out_energy": generator_torque_st(U, theta, p) - p.r * (i_d**2 + i_q**2),
        "P_printed_2_3": power(U, theta, p, "printed") / 1.5,
        "P_park_2_3": power(U, theta, p, "park") / 1.5,
    }


def balance_table(gammas, p: Parameters, mg_form: str | None = None):
    """The balance over a gamma grid (Figs. mu_0U, pic_static, PU and the M_G cross-check).

    Columns: gamma, U, mu_0, theta, saturated, status, M_T (at mu_0), M_G_currents and
    M_G_printed at (U, theta_0), their relative difference, P_printed and P_park at
    (U, theta_0), P_out_energy (M_G - r |i|^2, times 3/2) and the relative deviation of
    each power form from it.
    """
    import pandas as pd

    rows = []
    for g in np.asarray(gammas, dtype=float):
        U = g * p.U_nom
        sol = solve_balance(U, p, mg_form)
        mg_c = float(generator_torque_st(U, p.theta_0, p))
        mg_p = float(generator_torque_printed(U, p.theta_0, p))
        chk = air_gap_power_check(U, p.theta_0, p)
        P_out = 1.5 * chk["P_out_energy"]
        P_pr = float(power(U, p.theta_0, p, "printed"))
        P_pk = float(power(U, p.theta_0, p, "park"))
        rows.append(
            {"gamma": g, "U": U, "mu_0": sol.mu_0, "theta": sol.theta, "saturated": sol.saturated,
             "status": sol.status, "M_T": float(turbine_torque_st(sol.mu_0, p)), "M_G_currents": mg_c,
             "M_G_printed": mg_p, "M_G_rel_diff": (mg_p - mg_c) / mg_c if mg_c else float("nan"),
             "P_printed": P_pr, "P_park": P_pk, "P_out_energy": P_out,
             "P_printed_rel_dev": (P_pr - P_out) / abs(P_out), "P_park_rel_dev": (P_pk - P_out) / abs(P_out)}
        )  # fmt: skip
    return pd.DataFrame(rows)


def statics_curves(gammas, p: Parameters, n_theta: int, mg_form: str | None = None):
    """Fig. pic_statics: M_G(gamma U_nom, theta) over theta in [0, 2 pi) and the levels M_T(mu_0(gamma)).

    Lines i (M_G against theta) and i' (the turbine-torque level at the balance mu_0) for
    each gamma; their intersections are the balance angles (the equilibria in theta), at ``n_theta`` angles
    from 0 to 2 pi (config ``analysis.balance.statics_n_theta``). Returns (curves, levels) DataFrames.
    """
    import pandas as pd

    mg = generator_torque_of(p, mg_form)
    theta = np.linspace(0.0, 2 * np.pi, n_theta)
    curves, levels = [], []
    for i, g in enumerate(gammas, start=1):
        U = float(g) * p.U_nom
        sol = solve_balance(U, p, mg_form)
        curves.append(pd.DataFrame({"line": i, "gamma": float(g), "theta": theta, "M_G": mg(U, theta, p)}))
        levels.append({"line": i, "gamma": float(g), "mu_0": sol.mu_0, "M_T": float(turbine_torque_st(sol.mu_0, p)),
                       "theta_balance": sol.theta, "saturated": sol.saturated, "status": sol.status})  # fmt: skip
    return pd.concat(curves, ignore_index=True), pd.DataFrame(levels)


def saturation_gammas(p: Parameters, mg_form: str | None = None) -> dict:
    """The gamma at which mu_0(gamma) reaches mu_max (and mu_min), by bracketing on (0, 3].

    mu_0 = M_G(U, theta_0) / M_T(1) rises with U; nan where it never reaches the limit.
    """
    mg = generator_torque_of(p, mg_form)

    def mu(g):
        return float(mg(g * p.U_nom, p.theta_0, p) / turbine_torque_st(1.0, p))

    out = {}
    grid = np.linspace(1e-3, 3.0, 3001)
    vals = np.array([mu(g) for g in grid])
    for name, lim in (("mu_max", p.mu_max), ("mu_min", p.mu_min)):
        d = vals - lim
        idx = np.where(np.sign(d[:-1]) * np.sign(d[1:]) < 0)[0]
        if idx.size:
            out[name] = float(brentq(lambda g, lim=lim: mu(g) - lim, grid[idx[0]], grid[idx[0] + 1]))
        else:
            out[name] = float("nan")
    return out
