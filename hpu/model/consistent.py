"""The dimensionally consistent per-unit model (``model.variant: consistent``, issue 7).

The equations are those of :func:`hpu.model.equations.rhs` (system (model) of the paper); only the
parameter set differs. :func:`build_consistent_parameters` maps ``config.yaml`` to a
:class:`hpu.model.params.Parameters` in which

* the generator is per unit on S_b = P_rated / cos(phi_rated), U_b = 15.75 kV and the
  electrical base frequency omega_b = 2 pi f (Kundur 1994, Sec. 3.4). The packed
  ``omega_0`` is omega_b = 2 pi 50 rad/s, so the stator equations and
  d(theta)/dt = omega_0 s use the electrical frequency and theta is the electrical
  load angle; U is in p.u. (U_nom = 1);
* the time constants T_r, T_rd, T_rq stay in seconds. In the paper's formulas
  T_rd = x_rd / (omega_0 r_rd) with r_rd proportional to 1 / omega_0, so omega_0 cancels:
  T_rd and T_rq do not depend on the base frequency; recomputing with omega_b changes
  only the per-unit resistances r_rd, r_rq (by the factor p = 21), which the model
  does not use (:func:`damper_resistances`);
* the operating point is the rated one: P = P_rated at U = 1 p.u. with the rated power
  factor cos(phi) = 0.9 (overexcited). E_r and the load angle theta_0 solve
  P_e = P_rated / S_b, Q_e = P_e tan(phi) (:func:`rated_operating_point`); the paper's
  theta_0 = arccos 0.9 is a power-factor angle, not a load angle;
* T_J = 2H = J omega_m^2 / S_b with the mechanical omega_m = 2 pi f / p
  (= 2 pi 142.86 / 60 rad/s);
* the turbine coefficient k is derived, not fitted: the turbine term equals the rated
  mechanical torque M_G(rated) [p.u.] at the rated flow Q_nom and the head p_u - p_l
  (:func:`hpu.model.units.turbine_coefficient`); C, S, l, rho, p_u - p_l are the paper's
  physical values, so the water-starting time T_w is physical;
* the governor has typical values (IEEE Working Group 1992): sigma = 1 / R_p (permanent
  droop), T_c the gate-servo time constant, gate-velocity and stroke limits.

The second half of the module holds the small analyses of the comparison stage
(equilibria over gamma, instability intervals, the critical mode and its eigenvector
participation, and a scan over the governor values).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, fsolve

from hpu.config import ConfigError, parameter_values
from hpu.model.units import (
    bases,
    head_pressure,
    hydraulic_efficiency,
    inertia_constant_2H,
    rate_limit_to_rho,
    turbine_coefficient,
    water_starting_time,
)

#: the flux reading of the consistent variant: the closed-form reading is the Park model
#: with one mutual reactance per axis (the printed psi_rd, psi_rq rows have extra terms)
CONSISTENT_FLUX = "closed_form"


# ----------------------------------------------------------------------------------------
# The parameter mapping
# ----------------------------------------------------------------------------------------


def consistent_values(config: dict) -> dict[str, float]:
    """The ``value`` of each entry of ``config["parameters"]["consistent"]``."""
    if "consistent" not in config.get("parameters", {}):
        raise ConfigError("config key parameters.consistent: missing; required when model.variant = 'consistent'")
    return parameter_values(config, "consistent")


def electrical_power(U, theta, i_d, i_q):
    """Active power P_e = u_d i_d + u_q i_q [p.u.] delivered to the network.

    With u_d = -U sin(theta), u_q = U cos(theta) (Sec. generator). In the per-unit system of
    Kundur (1994, Sec. 3.4) the power is u_d i_d + u_q i_q, without the 3/2 of the paper's
    P(U, theta). At the steady state P_e = M_G - r (i_d^2 + i_q^2).
    """
    return -U * np.sin(theta) * i_d + U * np.cos(theta) * i_q


def reactive_power(U, theta, i_d, i_q):
    """Reactive power Q_e [p.u.] delivered to the network, positive when overexcited.

    Q_e = u_d i_q - u_q i_d = -U (sin(theta) i_q + cos(theta) i_d). The sign is fixed so that
    raising the excitation E_r raises Q_e (tests/test_consistent.py checks dQ_e/dE_r > 0).
    """
    return -U * (np.sin(theta) * i_q + np.cos(theta) * i_d)


def _currents(U, theta, E_r, r, x_d, x_q):
    """Steady stator currents; the same formula as :func:`hpu.model.equations.steady_currents`."""
    det = r**2 + x_d * x_q
    s, c = np.sin(theta), np.cos(theta)
    i_d = (r * U * s + x_q * (U * c - E_r)) / det
    i_q = (x_d * U * s - r * U * c + r * E_r) / det
    return i_d, i_q


@dataclass(frozen=True)
class RatedPoint:
    """The rated operating point of the consistent model (p.u. on S_b unless stated)."""

    U: float
    P: float
    Q: float
    E_r: float
    theta_0: float  # rad, electrical load angle
    i_d: float
    i_q: float
    M_G: float  # electrical torque = turbine torque at the rated point


def rated_operating_point(r: float, x_d: float, x_q: float, P: float, cos_phi: float, U: float = 1.0) -> RatedPoint:
    """E_r and the load angle theta_0 giving P at voltage U with power factor cos_phi (overexcited).

    Solves P_e(U, theta, E_r) = P and Q_e(U, theta, E_r) = P tan(phi) with the steady state
    of the stator equations (s = 0, E_q = E_r, E_rd = E_rq = 0), starting from the phasor
    estimate of the salient-pole machine (Kundur 1994, Sec. 3.6: E_Q = U + (r + j x_q) I).
    """
    Q = P * math.tan(math.acos(cos_phi))
    I = complex(P, -Q) / U  # current phasor, network voltage on the real axis
    E_Q = U + complex(r, x_q) * I
    theta_guess = math.atan2(E_Q.imag, E_Q.real)
    E_guess = abs(E_Q) + (x_d - x_q) * abs(I) * math.sin(theta_guess + math.acos(cos_phi))

    def residual(z):
        theta, E_r = z
        i_d, i_q = _currents(U, theta, E_r, r, x_d, x_q)
        return [electrical_power(U, theta, i_d, i_q) - P, reactive_power(U, theta, i_d, i_q) - Q]

    sol, info, ier, msg = fsolve(residual, [theta_guess, E_guess], xtol=1e-14, full_output=True)
    theta_0, E_r = float(sol[0]), float(sol[1])
    if ier != 1 or max(abs(v) for v in residual(sol)) > 1e-10:
        raise RuntimeError(f"rated_operating_point: no solution for P = {P}, cos_phi = {cos_phi}: {msg}")
    i_d, i_q = _currents(U, theta_0, E_r, r, x_d, x_q)
    M_G = (x_d - x_q) * i_d * i_q + E_r * i_q  # = hpu.analysis.balance.generator_torque_st
    return RatedPoint(U, P, Q, E_r, theta_0, float(i_d), float(i_q), float(M_G))


def damper_resistances(gen: dict[str, float], omega_b: float) -> dict[str, float]:
    """r_rd, r_rq [p.u.] and T_rd, T_rq [s] from the paper's formulas with the electrical omega_b."""
    from hpu.model.params import derive_generator_parameters

    d = derive_generator_parameters(gen, omega_b)
    return {k: d[k] for k in ("r_rd", "r_rq", "T_rd", "T_rq")}


def consistent_summary(config: dict) -> dict[str, float]:
    """Every derived number of the consistent mapping (bases, rated point, k, T_J, T_w, ...).

    The single place where the consistent numbers are computed; :func:`build_consistent_parameters`
    packs them into :class:`hpu.model.params.Parameters` and the report tables print them.
    """
    from hpu.model.params import derive_generator_parameters

    reading = config["model"]["reading"]
    gen = parameter_values(config, "generator")
    tur = parameter_values(config, "turbine")
    base = parameter_values(config, "base")
    con = consistent_values(config)
    B = bases(base["P_rated"], con["cos_phi_rated"], gen["U_nom"], gen["f"], int(gen["p"]))
    if reading["derived"] == "published":
        der = parameter_values(config, "derived")
    elif reading["derived"] == "recomputed":
        der = derive_generator_parameters(gen, B.omega_b)
    else:
        raise ValueError(f"model.reading.derived: {reading['derived']!r} is not one of 'published', 'recomputed'")
    length = {"list": tur["l_list"], "table": tur["l_table"]}.get(reading["penstock_length"])
    if length is None:
        raise ValueError(f"model.reading.penstock_length: {reading['penstock_length']!r} is not one of 'list', 'table'")
    rated = rated_operating_point(gen["r"], gen["x_d"], gen["x_q"], base["P_rated"] / B.S_b, con["cos_phi_rated"])
    dp = head_pressure(tur["p_u"], tur["p_l"])
    S = math.pi / 4.0 * tur["D"] ** 2
    k = turbine_coefficient(rated.M_G, B.omega_b, tur["Q_nom"], dp)
    sigma = 1.0 / con["R_p"]
    T_c = con["T_g"]
    rho_lim = rate_limit_to_rho(con["gate_rate"], T_c)
    dr = damper_resistances(gen, B.omega_b)
    return {
        "S_b": B.S_b,
        "U_b": B.U_b,
        "I_b": B.I_b,
        "Z_b": B.Z_b,
        "psi_b": B.psi_b,
        "M_b": B.M_b,
        "omega_b": B.omega_b,
        "omega_m": B.omega_m,
        "n_m_rpm": B.omega_m * 60.0 / (2.0 * math.pi),
        "x_ad": der["x_ad"],
        "x_aq": der["x_aq"],
        "x_r": der["x_r"],
        "x_rd": der["x_rd"],
        "x_rq": der["x_rq"],
        "T_rd": der["T_rd"],
        "T_rq": der["T_rq"],
        "r_rd_omega_b": dr["r_rd"],
        "r_rq_omega_b": dr["r_rq"],
        "T_J": inertia_constant_2H(gen["J"], B.omega_m, B.S_b),
        "H": inertia_constant_2H(gen["J"], B.omega_m, B.S_b) / 2.0,
        "E_r": rated.E_r,
        "theta_0": rated.theta_0,
        "theta_0_paper": math.acos(gen["cos_theta_0"]),
        "P_rated_pu": rated.P,
        "Q_rated_pu": rated.Q,
        "i_d_rated": rated.i_d,
        "i_q_rated": rated.i_q,
        "M_T_rated": rated.M_G,
        "k": k,
        "eta": hydraulic_efficiency(rated.M_G, B.S_b, tur["Q_nom"], dp),
        "dp": dp,
        "S": S,
        "l": length,
        "T_w": water_starting_time(length, S, tur["rho"], tur["Q_nom"], dp),
        "mu_rated": tur["Q_nom"] / (tur["C"] * math.sqrt(dp)),
        "sigma": sigma,
        "T_c": T_c,
        "rho_o": -rho_lim,
        "rho_c": rho_lim,
        "sigma_transient": 1.0 / con["r_temp"],
    }


def build_consistent_parameters(config: dict):
    """The :class:`hpu.model.params.Parameters` of the consistent variant (see the module docstring).

    Readings kept from ``model.reading``: ``derived`` (published or recomputed reactances,
    the latter with omega_b), ``penstock_length``, ``deadband`` and ``governor_form``.
    Readings replaced: ``flux`` (always closed_form, the Park model), ``inertia`` (2H on
    S_b, i.e. the base_power reading), ``omega_0`` (electrical 2 pi f).
    """
    from hpu.model.params import _with_flux

    reading = config["model"]["reading"]
    gen = parameter_values(config, "generator")
    tur = parameter_values(config, "turbine")
    con = consistent_values(config)
    c = consistent_summary(config)
    d = dict(
        omega_0=c["omega_b"],
        r=gen["r"],
        x_d=gen["x_d"],
        x_q=gen["x_q"],
        x_ad=c["x_ad"],
        x_aq=c["x_aq"],
        x_r=c["x_r"],
        x_rd=c["x_rd"],
        x_rq=c["x_rq"],
        T_r=gen["T_r"],
        T_rd=c["T_rd"],
        T_rq=c["T_rq"],
        T_J=c["T_J"],
        E_r=c["E_r"],
        U_nom=1.0,
        theta_0=c["theta_0"],
        C=tur["C"],
        S=c["S"],
        l=c["l"],
        rho=tur["rho"],
        p_u=tur["p_u"],
        p_l=tur["p_l"],
        k=c["k"],
        sigma=c["sigma"],
        T_c=c["T_c"],
        z=con["z"],
        rho_o=c["rho_o"],
        rho_c=c["rho_c"],
        mu_min=con["mu_min"],
        mu_max=con["mu_max"],
        flux=CONSISTENT_FLUX,
        deadband=reading["deadband"],
        governor_form=reading["governor_form"],
        inertia="base_power",
    )
    return _with_flux(d)


def variant_config(config: dict, variant: str) -> dict:
    """A copy of ``config`` with ``model.variant`` set (to run both variants from one config)."""
    if variant not in ("faithful", "consistent"):
        raise ValueError(f"variant_config: variant {variant!r} is not one of 'faithful', 'consistent'")
    cfg = copy.deepcopy(config)
    cfg["model"]["variant"] = variant
    return cfg


# ----------------------------------------------------------------------------------------
# Small analyses for the comparison stage
# ----------------------------------------------------------------------------------------

#: electromechanical states (rotor angle and speed)
ELECTROMECHANICAL = ("theta_D", "s")
#: stator flux linkages (the network-frequency modes)
STATOR = ("psi_d", "psi_q")
#: field and damper flux linkages
ROTOR = ("psi_r", "psi_rd", "psi_rq")
#: water column and governor
HYDRO_GOVERNOR = ("Q", "mu_D")


def participation(J: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues and participation factors p_ki = |v_ki w_ik| (normalised per mode).

    Right eigenvectors v from ``numpy.linalg.eig``; left eigenvectors W = V^-1 (rows).
    Columns of the returned (n_states x n_modes) matrix sum to 1 (Kundur 1994, Sec. 12.2).
    """
    lam, V = np.linalg.eig(J)
    W = np.linalg.inv(V)
    Pm = np.abs(V * W.T)
    Pm /= Pm.sum(axis=0, keepdims=True)
    return lam, Pm


def _mode_row(lam, Pm, j, names, prefix):
    col = Pm[:, j]
    order = np.argsort(col)[::-1]
    return {
        f"{prefix}_real": float(lam[j].real),
        f"{prefix}_imag": float(abs(lam[j].imag)),
        f"{prefix}_freq_Hz": float(abs(lam[j].imag) / (2.0 * math.pi)),
        f"{prefix}_damping": float(-lam[j].real / abs(lam[j])) if abs(lam[j]) > 0 else float("nan"),
        f"{prefix}_p_em": float(sum(col[names.index(s)] for s in ELECTROMECHANICAL)),
        f"{prefix}_p_theta": float(col[names.index("theta_D")]),
        f"{prefix}_p_s": float(col[names.index("s")]),
        f"{prefix}_p_stator": float(sum(col[names.index(s)] for s in STATOR)),
        f"{prefix}_p_rotor": float(sum(col[names.index(s)] for s in ROTOR)),
        f"{prefix}_p_hydro": float(sum(col[names.index(s)] for s in HYDRO_GOVERNOR)),
        f"{prefix}_states": ";".join(f"{names[i]}:{col[i]:.3f}" for i in order[:3]),
    }


def equilibrium_row(p, gamma: float, mg_form: str = "currents") -> dict:
    """Stability of the operating equilibrium theta = theta_0 at U = gamma U_nom.

    Returns a row with the balance (mu_0, theta, saturation), the relative RHS residual,
    the rightmost eigenvalue (``crit_*``: real part, frequency, participation of theta_D
    and s, the three most participating states), the electromechanical mode (``em_*``: the
    oscillatory mode with the largest theta_D + s participation), and a status.
    """
    from hpu.analysis.balance import solve_balance
    from hpu.model.equations import STATE_NAMES, jacobian, pack, rhs, steady_state

    U = gamma * p.U_nom
    row = {"gamma": gamma, "U": U}
    bal = solve_balance(U, p, mg_form)
    row.update(mu_0=bal.mu_0, theta=bal.theta, saturated=bal.saturated)
    if bal.status != "ok":
        return row | {"status": "no_balance", "reason": bal.status}
    P = pack(p)
    x = steady_state(U, bal.theta - p.theta_0, bal.mu_0, p)
    f = rhs(x, U, bal.mu_0, P)
    Jm = jacobian(x, U, bal.mu_0, P)
    scale = np.abs(Jm) @ np.maximum(np.abs(x), 1e-300) + 1e-300
    row["residual"] = float(np.max(np.abs(f) / scale))
    row["Q"] = float(x[2])
    if not np.all(np.isfinite(Jm)):
        return row | {"status": "failed", "reason": "non-finite Jacobian"}
    lam, Pm = participation(Jm)
    names = list(STATE_NAMES)
    j_crit = int(np.argmax(lam.real + 1e-12 * np.sign(lam.imag)))  # prefer Im > 0 of a pair
    row.update(_mode_row(lam, Pm, j_crit, names, "crit"))
    osc = [j for j in range(len(lam)) if lam[j].imag > 1e-9]
    if osc:
        em = max(osc, key=lambda j: Pm[names.index("theta_D"), j] + Pm[names.index("s"), j])
        row.update(_mode_row(lam, Pm, em, names, "em"))
    row["stable"] = bool(np.max(lam.real) < 0.0)
    row["status"] = "ok"
    row["reason"] = ""
    return row


def max_real_part(p, gamma: float, mg_form: str = "currents") -> float:
    """The largest real part of the Jacobian's eigenvalues at theta_0, U = gamma U_nom (nan on failure)."""
    row = equilibrium_row(p, gamma, mg_form)
    return row.get("crit_real", float("nan")) if row["status"] == "ok" else float("nan")


def equilibrium_scan(p, gammas, mg_form: str = "currents") -> list[dict]:
    """:func:`equilibrium_row` over a grid of gamma."""
    return [equilibrium_row(p, float(g), mg_form) for g in gammas]


def instability_intervals(p, rows: list[dict], mg_form: str = "currents", xtol: float = 1e-8) -> list[dict]:
    """Intervals of gamma with an unstable equilibrium, crossings refined by bisection.

    Each sign change of the rightmost real part between neighbouring grid points is a
    crossing, bracketed by the two points and refined with ``brentq`` on
    :func:`max_real_part` (continuous in gamma). An interval open at the grid's end is
    reported with ``bracketed = False`` on that side.
    """
    ok = [r for r in rows if r["status"] == "ok"]
    crossings = []
    for a, b in zip(ok[:-1], ok[1:], strict=True):
        if a["stable"] != b["stable"]:
            g = brentq(lambda t: max_real_part(p, t, mg_form), a["gamma"], b["gamma"], xtol=xtol)
            crossings.append(
                {"gamma": g, "lo": a["gamma"], "hi": b["gamma"], "kind": "loss" if a["stable"] else "gain"}
            )
    out = []
    start = (
        None
        if not ok or ok[0]["stable"]
        else {"gamma": ok[0]["gamma"], "bracketed": False, "lo": ok[0]["gamma"], "hi": ok[0]["gamma"]}
    )
    for c in crossings:
        if c["kind"] == "loss":
            start = c | {"bracketed": True}
        elif start is not None:
            out.append(_interval(p, start, c | {"bracketed": True}, mg_form))
            start = None
    if start is not None:
        end = {"gamma": ok[-1]["gamma"], "bracketed": False, "lo": ok[-1]["gamma"], "hi": ok[-1]["gamma"]}
        out.append(_interval(p, start, end, mg_form))
    return out


def _interval(p, start, end, mg_form):
    mid = 0.5 * (start["gamma"] + end["gamma"])
    row = equilibrium_row(p, mid, mg_form)
    return {
        "gamma_1": start["gamma"],
        "gamma_1_lo": start["lo"],
        "gamma_1_hi": start["hi"],
        "gamma_1_bracketed": start["bracketed"],
        "gamma_2": end["gamma"],
        "gamma_2_lo": end["lo"],
        "gamma_2_hi": end["hi"],
        "gamma_2_bracketed": end["bracketed"],
        "width": end["gamma"] - start["gamma"],
        "mid_crit_real": row.get("crit_real", float("nan")),
        "mid_crit_freq_Hz": row.get("crit_freq_Hz", float("nan")),
        "mid_crit_p_em": row.get("crit_p_em", float("nan")),
        "mid_crit_states": row.get("crit_states", ""),
    }


def governor_scan(p, sigmas, T_cs, gammas, mg_form: str = "currents") -> list[dict]:
    """Stability over gamma for each (sigma, T_c): the unstable part of the grid and the worst mode.

    One row per (sigma, T_c): the number of unstable grid points, the smallest and largest
    unstable gamma, the largest rightmost real part over the grid and the frequency and
    electromechanical participation of that mode. Failures are counted, not dropped.
    """
    out = []
    for sigma in sigmas:
        for T_c in T_cs:
            q = p.replace(sigma=float(sigma), T_c=float(T_c))
            rows = equilibrium_scan(q, gammas, mg_form)
            ok = [r for r in rows if r["status"] == "ok"]
            unstable = [r for r in ok if not r["stable"]]
            worst = max(ok, key=lambda r: r["crit_real"]) if ok else None
            out.append(
                {
                    "sigma": float(sigma),
                    "T_c": float(T_c),
                    "n_points": len(rows),
                    "n_failed": len(rows) - len(ok),
                    "n_unstable": len(unstable),
                    "gamma_unstable_min": min((r["gamma"] for r in unstable), default=float("nan")),
                    "gamma_unstable_max": max((r["gamma"] for r in unstable), default=float("nan")),
                    "max_crit_real": worst["crit_real"] if worst else float("nan"),
                    "max_crit_gamma": worst["gamma"] if worst else float("nan"),
                    "max_crit_freq_Hz": worst["crit_freq_Hz"] if worst else float("nan"),
                    "max_crit_p_em": worst["crit_p_em"] if worst else float("nan"),
                    "status": "ok" if ok else "failed",
                }
            )
    return out


def spectrum_rows(p, gamma: float, mg_form: str = "currents") -> list[dict]:
    """Every eigenvalue at theta_0, U = gamma U_nom, with the participation of each state."""
    from hpu.analysis.balance import solve_balance
    from hpu.model.equations import STATE_NAMES, jacobian, pack, steady_state

    U = gamma * p.U_nom
    bal = solve_balance(U, p, mg_form)
    if bal.status != "ok":
        return [{"gamma": gamma, "status": "no_balance", "reason": bal.status}]
    x = steady_state(U, bal.theta - p.theta_0, bal.mu_0, p)
    lam, Pm = participation(jacobian(x, U, bal.mu_0, pack(p)))
    rows = []
    for j in np.argsort(-lam.real):
        if lam[j].imag < -1e-9:
            continue  # one row per conjugate pair
        row = {"gamma": gamma, "real": float(lam[j].real), "imag": float(lam[j].imag),
               "freq_Hz": float(lam[j].imag / (2.0 * math.pi))}  # fmt: skip
        row.update({f"p_{name}": float(Pm[i, j]) for i, name in enumerate(STATE_NAMES)})
        row["status"] = "ok"
        row["reason"] = ""
        rows.append(row)
    return rows


def comparison_tables(config: dict) -> dict[str, list[dict]]:
    """The results of the comparison stage for both variants, from one config.

    Uses ``config["analysis"]["consistent"]``: ``gamma_grid`` (equilibria and intervals of
    both variants), ``governor_scan`` (sigma and T_c lists and a coarser gamma grid, for
    the consistent variant) and ``spectrum_gammas`` (full spectra).

    Returns
    -------
    dict
        ``equilibria``, ``intervals``, ``spectra``, ``governor_scan`` and ``parameters``
        (the consistent mapping, :func:`consistent_summary`), each a list of rows.
    """
    from hpu.model.params import build_parameters

    ana = config["analysis"]["consistent"]
    mg_form = ana["mg_form"]
    grid = ana["gamma_grid"]
    gammas = np.linspace(grid["start"], grid["stop"], grid["num"])
    out: dict[str, list[dict]] = {"equilibria": [], "intervals": [], "spectra": [], "governor_scan": []}
    params = {}
    for variant in ("faithful", "consistent"):
        p = build_parameters(variant_config(config, variant))
        params[variant] = p
        rows = equilibrium_scan(p, gammas, mg_form)
        out["equilibria"] += [{"variant": variant} | r for r in rows]
        fine = np.linspace(grid["start"], grid["stop"], 2 * grid["num"] - 1)  # half the step: a convergence check
        for label, rows_g in (("base", rows), ("half_step", equilibrium_scan(p, fine, mg_form))):
            intervals = instability_intervals(p, rows_g, mg_form)
            if not intervals:
                out["intervals"].append(
                    {"variant": variant, "grid": label, "n_intervals": 0, "status": "stable on the grid"}
                )
            for i, iv in enumerate(intervals):
                out["intervals"].append(
                    {"variant": variant, "grid": label, "n_intervals": len(intervals), "index": i}
                    | iv
                    | {"status": "ok"}
                )
        for g in ana["spectrum_gammas"]:
            out["spectra"] += [{"variant": variant} | r for r in spectrum_rows(p, float(g), mg_form)]
    scan = ana["governor_scan"]
    sg = scan["gamma_grid"]
    out["governor_scan"] = governor_scan(
        params["consistent"], scan["sigma"], scan["T_c"], np.linspace(sg["start"], sg["stop"], sg["num"]), mg_form
    )
    summary = consistent_summary(variant_config(config, "consistent"))
    out["parameters"] = [{"name": k, "value": v, "unit": SUMMARY_UNITS.get(k, "")} for k, v in summary.items()]
    f = params["faithful"]
    out["parameters"] += [
        {"name": "faithful_omega_0", "value": f.omega_0, "unit": "rad/s"},
        {"name": "faithful_T_J", "value": f.T_J, "unit": "as in the paper"},
        {"name": "faithful_theta_0", "value": f.theta_0, "unit": "rad"},
    ]
    return out


#: units of the entries of :func:`consistent_summary`
SUMMARY_UNITS = {
    "S_b": "VA", "U_b": "V", "I_b": "A", "Z_b": "ohm", "psi_b": "Wb", "M_b": "N m", "omega_b": "rad/s",
    "omega_m": "rad/s", "n_m_rpm": "rpm", "x_ad": "p.u.", "x_aq": "p.u.", "x_r": "p.u.", "x_rd": "p.u.",
    "x_rq": "p.u.", "T_rd": "s", "T_rq": "s", "r_rd_omega_b": "p.u.", "r_rq_omega_b": "p.u.", "T_J": "s",
    "H": "s", "E_r": "p.u.", "theta_0": "rad", "theta_0_paper": "rad", "P_rated_pu": "p.u.",
    "Q_rated_pu": "p.u.", "i_d_rated": "p.u.", "i_q_rated": "p.u.", "M_T_rated": "p.u.", "k": "1/(W s^2)",
    "eta": "1", "dp": "Pa", "S": "m^2", "l": "m", "T_w": "s", "mu_rated": "p.u.", "sigma": "1", "T_c": "s",
    "rho_o": "1", "rho_c": "1", "sigma_transient": "1",
}  # fmt: skip


# ----------------------------------------------------------------------------------------
# Report pieces (functions of the results files)
# ----------------------------------------------------------------------------------------

#: symbol and meaning of the consistent mapping's entries shown in the report table
SUMMARY_ROWS = {
    "S_b": (r"$S_\mathrm{b}$", r"base power $P_\mathrm{rated}/\cos\varphi$"),
    "omega_b": (r"$\omega_\mathrm{b}$", r"electrical base frequency $2\pi f$ (the packed $\omega_0$)"),
    "omega_m": (r"$\omega_m$", r"mechanical synchronous speed $2\pi f/p$"),
    "T_J": (r"$T_J = 2H$", r"$J\omega_m^2/S_\mathrm{b}$"),
    "E_r": (r"$E_r$", r"field EMF at the rated point"),
    "theta_0": (r"$\theta_0$", r"load angle at the rated point"),
    "theta_0_paper": (r"$\arccos 0.9$", r"the paper's $\theta_0$ (a power-factor angle)"),
    "M_T_rated": (r"$M_T$", r"rated mechanical torque ($=M_G$ at the rated point)"),
    "k": ("$k$", r"turbine coefficient from the rated point"),
    "eta": (r"$\eta$", r"efficiency implied by $k$: $M_T S_\mathrm{b}/(Q_{nom}(p_u-p_l))$"),
    "mu_rated": (r"$\mu_0$", r"guide-vane opening at the rated flow"),
    "T_w": ("$T_w$", r"water-starting time $\rho l Q_{nom}/(S(p_u-p_l))$"),
    "T_rd": ("$T_{rd}$", r"d-damper time constant (independent of the base frequency)"),
    "T_rq": ("$T_{rq}$", r"q-damper time constant (independent of the base frequency)"),
    "r_rd_omega_b": ("$r_{rd}$", r"d-damper resistance with $\omega_\mathrm{b}$ (not used by the model)"),
    "sigma": (r"$\sigma$", r"governor gain $1/R_p$"),
    "T_c": ("$T_c$", r"governor time constant (gate servo $T_g$)"),
    "rho_c": (r"$\rho_c = -\rho_o$", r"rate limit: gate velocity limit times $T_c$"),
    "sigma_transient": (r"$1/r$", r"gain of the PI governor above $1/T_r$ (marked in the scan)"),
}


def summary_table(parameters) -> "pd.DataFrame":  # noqa: F821
    """The report's table of the consistent mapping, from ``results/comparison/parameters.csv``."""
    import pandas as pd

    by_name = {r["name"]: r for _, r in parameters.iterrows()}
    rows = []
    for name, (symbol, meaning) in SUMMARY_ROWS.items():
        r = by_name[name]
        unit = {"p.u.": "p.u.", "1": "--"}.get(r["unit"], r["unit"].replace("^2", "$^2$"))
        rows.append({"symbol": symbol, "meaning": meaning, "value": float(r["value"]), "unit": unit})
    return pd.DataFrame(rows)


def _interval_values(intervals, variant, grid="base"):
    iv = intervals[(intervals["variant"] == variant) & (intervals["grid"] == grid)]
    if iv.empty or int(iv["n_intervals"].iloc[0]) == 0:
        return None
    return iv.iloc[0]


def report_macros(tables: dict, config: dict) -> dict[str, object]:
    """The numbers of the consistent-model section (``results/tex/macros_consistent.tex``).

    Every value is read from the comparison results files, except the inputs quoted from
    ``config`` (rated power, power factor, voltage, flow, pole pairs, governor limits).
    """
    ana = config["analysis"]["consistent"]
    eq, intervals, spectra, scan, par = (
        tables[k] for k in ("equilibria", "intervals", "spectra", "governor_scan", "parameters")
    )
    par = {r["name"]: float(r["value"]) for _, r in par.iterrows()}
    m: dict[str, object] = {}
    gen = parameter_values(config, "generator")
    con = parameter_values(config, "consistent")
    inputs = {
        "in_P_rated_MW": parameter_values(config, "base")["P_rated"] / 1e6,
        "in_cos_phi": con["cos_phi_rated"],
        "in_U_b_kV": gen["U_nom"] / 1e3,
        "in_f": gen["f"],
        "in_p": gen["p"],
        "in_Q_nom": parameter_values(config, "turbine")["Q_nom"],
        "in_gate_rate": con["gate_rate"],
        "in_mu_min": con["mu_min"],
        "in_mu_max": con["mu_max"],
        "in_R_p": con["R_p"],
        "in_r_temp": con["r_temp"],
        "in_E_r_faithful": gen["E_r"],
        "in_k_faithful": parameter_values(config, "turbine")["k"],
    }
    m.update({k: f"{float(v):g}" for k, v in inputs.items()})  # inputs as given, not rounded
    grid = ana["gamma_grid"]
    m["grid_step"] = (grid["stop"] - grid["start"]) / (grid["num"] - 1) if grid["num"] > 1 else 0.0
    lo, hi = ana["em_band_Hz"]
    m["consistent_em_band_lo"] = float(lo)
    m["consistent_em_band_hi"] = float(hi)
    for variant, tag in (("faithful", "faithful"), ("consistent", "cons")):
        iv = _interval_values(intervals, variant)
        m[f"{tag}_n_intervals"] = 0 if iv is None else int(iv["n_intervals"])
        fine = _interval_values(intervals, variant, "half_step")
        same_count = (fine is None) == (iv is None) and (
            iv is None or int(fine["n_intervals"]) == int(iv["n_intervals"])
        )
        m[f"{tag}_grid_check"] = "agree" if same_count else "disagree"
        if iv is not None and fine is not None:
            m[f"{tag}_grid_diff"] = max(abs(float(iv["gamma_1"]) - float(fine["gamma_1"])),
                                        abs(float(iv["gamma_2"]) - float(fine["gamma_2"])))  # fmt: skip
        if iv is not None:
            m[f"{tag}_gamma_1"] = float(iv["gamma_1"])
            m[f"{tag}_gamma_2"] = float(iv["gamma_2"])
            m[f"{tag}_width"] = float(iv["width"])
            m[f"{tag}_mid_freq_Hz"] = float(iv["mid_crit_freq_Hz"])
            m[f"{tag}_mid_omega"] = float(iv["mid_crit_freq_Hz"]) * 2.0 * math.pi
            m[f"{tag}_mid_real"] = float(iv["mid_crit_real"])
            m[f"{tag}_mid_p_em"] = float(iv["mid_crit_p_em"])
            m[f"{tag}_mid_states"] = str(iv["mid_crit_states"]).replace(";", ", ").replace("_", " ")
            mid = 0.5 * (iv["gamma_1"] + iv["gamma_2"])
            g_ok = eq[(eq["variant"] == variant) & (eq["status"] == "ok")]
            near = g_ok.iloc[int((g_ok["gamma"] - mid).abs().argmin())]
            for part in ("theta", "s", "stator", "rotor", "hydro"):
                m[f"{tag}_mid_p_{part}"] = float(near[f"crit_p_{part}"])
        g = eq[(eq["variant"] == variant) & (eq["status"] == "ok")]
        m[f"{tag}_max_residual"] = float(g["residual"].max())
        m[f"{tag}_gamma_min"] = float(g["gamma"].min())
        m[f"{tag}_gamma_max"] = float(g["gamma"].max())
        one = g.iloc[int((g["gamma"] - 1.0).abs().argmin())]
        m[f"{tag}_em_freq_Hz_at_one"] = float(one["em_freq_Hz"])
        m[f"{tag}_em_damping_at_one"] = float(one["em_damping"])
        m[f"{tag}_em_p_em_at_one"] = float(one["em_p_em"])
        sp = spectra[(spectra["variant"] == variant) & (spectra["status"] == "ok")]
        sp1 = sp[(sp["gamma"] - 1.0).abs() < 1e-12]
        if not sp1.empty:
            stator = sp1.loc[(sp1["p_psi_d"] + sp1["p_psi_q"]).idxmax()]
            m[f"{tag}_stator_freq_Hz"] = float(stator["freq_Hz"])
            m[f"{tag}_stator_real"] = float(stator["real"])
            m[f"{tag}_stator_p_theta"] = float(stator["p_theta_D"])
            m[f"{tag}_stator_p_s"] = float(stator["p_s"])
    names = ("S_b", "T_J", "H", "E_r", "k", "eta", "T_w", "mu_rated", "sigma", "T_c", "omega_b", "omega_m")
    names += ("n_m_rpm", "sigma_transient", "T_rd", "T_rq", "M_T_rated", "Q_rated_pu", "P_rated_pu", "rho_c")
    for name in names:
        m[f"cons_par_{name}"] = par[name]
    m["cons_par_S_b_MVA"] = par["S_b"] / 1e6
    m["faithful_omega_0"] = par["faithful_omega_0"]
    m["faithful_omega_0_Hz"] = par["faithful_omega_0"] / (2.0 * math.pi)
    m["faithful_T_J"] = par["faithful_T_J"]
    m["faithful_theta_0_deg"] = math.degrees(par["faithful_theta_0"])
    m["cons_par_theta_0_deg"] = math.degrees(par["theta_0"])
    m["cons_par_theta_0_paper_deg"] = math.degrees(par["theta_0_paper"])
    m["cons_par_sigma_over_T_c"] = par["sigma"] / par["T_c"]
    ok = scan[scan["status"] == "ok"]
    unstable = ok[ok["n_unstable"] > 0]
    m["scan_n"] = int(len(scan))
    m["scan_n_unstable"] = int(len(unstable))
    m["scan_sigma_min"] = float(scan["sigma"].min())
    m["scan_sigma_max"] = float(scan["sigma"].max())
    m["scan_T_c_min"] = float(scan["T_c"].min())
    m["scan_T_c_max"] = float(scan["T_c"].max())
    if not unstable.empty:
        ratio = unstable["sigma"] / unstable["T_c"]
        m["scan_min_ratio_unstable"] = float(ratio.min())
        m["scan_sigma_min_unstable"] = float(unstable["sigma"].min())
        m["scan_gamma_unstable_lo"] = float(unstable["gamma_unstable_min"].min())
        m["scan_gamma_unstable_hi"] = float(unstable["gamma_unstable_max"].max())
        m["scan_freq_lo_Hz"] = float(unstable["max_crit_freq_Hz"].min())
        m["scan_freq_hi_Hz"] = float(unstable["max_crit_freq_Hz"].max())
        m["scan_p_em_min"] = float(unstable["max_crit_p_em"].min())
        m["scan_lowest_start"] = float(unstable["gamma_unstable_min"].max())  # every unstable range starts below
        fi = _interval_values(intervals, "faithful")
        if fi is not None:
            cover = unstable[
                (unstable["gamma_unstable_min"] <= fi["gamma_2"]) & (unstable["gamma_unstable_max"] >= fi["gamma_1"])
            ]
            m["scan_n_cover_faithful"] = int(len(cover))
            m["scan_cover_pairs"] = ", ".join(f"({r.sigma:g}, {r.T_c:g} s)" for r in cover.itertuples())
    stable_ratio = ok[ok["n_unstable"] == 0]["sigma"] / ok[ok["n_unstable"] == 0]["T_c"]
    if not stable_ratio.empty:
        m["scan_max_ratio_stable"] = float(stable_ratio.max())
    near = ok[(ok["sigma"] - par["sigma_transient"]).abs() <= 1e-3 * par["sigma_transient"]]
    m["scan_transient_n_unstable"] = int(near["n_unstable"].sum()) if not near.empty else -1
    return m


def comparison_figure(eq, intervals, scan, ana, nominal=None, sigma_transient=None):
    """Rightmost real part and mode frequencies over gamma for both variants, and the governor scan.

    ``nominal`` = (sigma, T_c) of the consistent parameter set and ``sigma_transient`` = 1/r are
    marked in the scan panel.
    """
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    from hpu.report.plots import figure

    fig, axes = figure(nrows=3, figsize=(6.5, 7.8))
    colors = {"faithful": "tab:red", "consistent": "tab:blue"}
    ax = axes[0]
    for variant in ("faithful", "consistent"):
        g = eq[(eq["variant"] == variant) & (eq["status"] == "ok")].sort_values("gamma")
        ax.plot(g["gamma"], g["crit_real"], color=colors[variant], label=f"{variant}: rightmost eigenvalue")
        iv = intervals[
            (intervals["variant"] == variant) & (intervals["grid"] == "base") & (intervals["n_intervals"] > 0)
        ]
        for _, r in iv.iterrows():
            ax.axvspan(r["gamma_1"], r["gamma_2"], color=colors[variant], alpha=0.12, lw=0)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_xlabel(r"$\gamma = U/U_{nom}$")
    ax.set_ylabel(r"$\max\,\mathrm{Re}\,\lambda$ [1/s]")
    ax.legend(loc="upper right")
    ax = axes[1]
    lo, hi = ana["em_band_Hz"]
    ax.axhspan(lo, hi, color="0.85", lw=0, label="expected electromechanical band")
    for variant in ("faithful", "consistent"):
        g = eq[(eq["variant"] == variant) & (eq["status"] == "ok")].sort_values("gamma")
        ax.plot(
            g["gamma"],
            g["em_freq_Hz"],
            color=colors[variant],
            label=f"{variant}: mode with largest $\\theta_\\Delta, s$ share",
        )
        un = g[~g["stable"].astype(bool)]
        ax.plot(
            un["gamma"],
            un["crit_freq_Hz"],
            marker="x",
            color=colors[variant],
            ls="none",
            label=f"{variant}: unstable mode",
        )
    ax.set_xlabel(r"$\gamma = U/U_{nom}$")
    ax.set_ylabel("frequency [Hz]")
    ax.set_ylim(0.0, 3.6)
    ax.legend(loc="upper left", ncol=1, fontsize=7)
    ax = axes[2]
    s = scan[scan["status"] == "ok"]
    un = s[s["n_unstable"] > 0]
    st = s[s["n_unstable"] == 0]
    ax.plot(st["T_c"], st["sigma"], marker="+", color="tab:blue", ls="none", label=r"stable on the $\gamma$ grid")
    width = un["gamma_unstable_max"] - un["gamma_unstable_min"]
    reds = ListedColormap(plt.get_cmap("Reds")(np.linspace(0.35, 1.0, 256)))  # no near-white markers
    sc = ax.scatter(
        un["T_c"],
        un["sigma"],
        c=width,
        marker="x",
        cmap=reds,
        vmin=0.0,
        label="unstable for some $\\gamma$",
    )
    fig.colorbar(sc, ax=ax, label=r"unstable $\gamma$ range")
    if nominal is not None:
        ax.plot(
            [nominal[1]],
            [nominal[0]],
            marker="o",
            mfc="none",
            color="k",
            ms=9,
            ls="none",
            label="nominal $1/R_p$, $T_g$",
        )
    if sigma_transient is not None:
        ax.axhline(sigma_transient, color="0.4", lw=0.8, ls="--", label="$1/r$ (transient droop)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(sorted(s["T_c"].unique()))
    ax.set_xticklabels([f"{v:g}" for v in sorted(s["T_c"].unique())])
    ax.set_yticks(sorted(s["sigma"].unique()))
    ax.set_yticklabels([f"{v:g}" for v in sorted(s["sigma"].unique())])
    ax.minorticks_off()
    ax.set_xlabel(r"$T_c$ [s]")
    ax.set_ylabel(r"$\sigma$ (= $1/R_p$)")
    ax.set_title("consistent variant: governor scan")
    ax.legend(loc="upper left", bbox_to_anchor=(1.25, 1.0), fontsize=7)
    fig.tight_layout()
    return fig
