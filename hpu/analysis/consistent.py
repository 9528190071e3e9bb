"""Analyses of the consistent variant beside the faithful one: the comparison stage.

Equilibria over gamma with the critical mode and its eigenvector participation, instability
intervals refined by Brent's method, full spectra and a scan over the governor values
(sigma, T_c). The parameter mapping itself is :mod:`hpu.model.consistent`; the derived
numbers of the mapping for the report are :func:`consistent_summary`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from hpu.analysis.hopf import hopf_points
from hpu.analysis.operating import (
    instability_intervals,
    operating_point,
    participation_factors,
    spectral_abscissa,
)
from hpu.analysis.sweeps import gamma_grid
from hpu.config import parameter_values
from hpu.model import readings
from hpu.model.consistent import consistent_targets
from hpu.model.equations import pack
from hpu.model.params import derive_generator_parameters
from hpu.model.states import STATE_NAMES


def damper_resistances(gen: dict[str, float], omega_b: float) -> dict[str, float]:
    """r_rd, r_rq [p.u.] and T_rd, T_rq [s] from the paper's formulas with the electrical omega_b."""
    d = derive_generator_parameters(gen, omega_b)
    return {k: d[k] for k in ("r_rd", "r_rq", "T_rd", "T_rq")}


def consistent_summary(config: dict) -> dict[str, float]:
    """Every derived number of the consistent mapping (bases, rated point, k, T_J, T_w, ...).

    :func:`hpu.model.consistent.consistent_targets` with the derived reactances and damper
    time constants of ``model.reading.derived`` (recomputed with the electrical omega_b)
    and the damper resistances with omega_b; the report tables print them.
    """
    reading = config["model"]["reading"]
    gen = parameter_values(config, "generator")
    t = consistent_targets(config)
    if readings.reading("derived").check(reading["derived"]) == "published":
        der = parameter_values(config, "derived")
    else:
        der = derive_generator_parameters(gen, t["omega_b"])
    dr = damper_resistances(gen, t["omega_b"])
    out = {k: t[k] for k in ("S_b", "U_b", "I_b", "Z_b", "psi_b", "M_b", "omega_b", "omega_m", "n_m_rpm")}
    out |= {k: der[k] for k in ("x_ad", "x_aq", "x_r", "x_rd", "x_rq", "T_rd", "T_rq")}
    out |= {"r_rd_omega_b": dr["r_rd"], "r_rq_omega_b": dr["r_rq"]}
    keys = ("T_J", "H", "E_r", "theta_0", "theta_0_paper", "P_rated_pu", "Q_rated_pu", "i_d_rated", "i_q_rated",
            "M_T_rated", "k", "eta", "dp", "S", "l", "T_w", "mu_rated", "sigma", "T_c", "rho_o", "rho_c",
            "sigma_transient")  # fmt: skip
    return out | {k: t[k] for k in keys}


#: electromechanical states (rotor angle and speed)
#: an eigenvalue is in the upper half plane (one of an oscillatory pair) when Im lambda > UPPER_HALF_PLANE
#: (1/s): a guard against round-off, not a setting (LAPACK gives a real matrix's real eigenvalues an imaginary
#: part of exactly 0, its pairs exact conjugates, and the model's modes are far above 1e-9 rad/s)
UPPER_HALF_PLANE = 1e-9

ELECTROMECHANICAL = ("theta_D", "s")
#: stator flux linkages (the network-frequency modes)
STATOR = ("psi_d", "psi_q")
#: field and damper flux linkages
ROTOR = ("psi_r", "psi_rd", "psi_rq")
#: water column and governor
HYDRO_GOVERNOR = ("Q", "mu_D")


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


def stability_row(p, gamma: float, mg_form: str | None = None, *, residual_tol: float) -> dict:
    """Stability of the operating equilibrium theta = theta_0 at U = gamma U_nom.

    The equilibrium is refined to ``residual_tol`` (:func:`hpu.analysis.operating.operating_point`,
    config ``analysis.stability.residual_tol``), as in the Hopf search. Returns a row with the balance (mu_0, theta, saturation), the relative
    RHS residual (:func:`hpu.analysis.operating.relative_residual`), the rightmost eigenvalue of
    any kind (``crit_*``, :func:`hpu.analysis.operating.spectral_abscissa`: real part, frequency, participation of theta_D
    and s, the three most participating states), the electromechanical mode (``em_*``: the
    oscillatory mode with the largest theta_D + s participation), and a status.
    """
    op = operating_point(gamma, p, mg_form, residual_tol=residual_tol, P=pack(p))
    row = {"gamma": gamma, "U": op.U, "mu_0": op.mu_0, "theta": op.theta, "saturated": op.saturated}
    if op.status == "not_converged":
        return row | {"status": "failed", "reason": op.reason}
    if op.status != "ok":
        return row | {"status": "no_balance", "reason": op.status}
    Jm = op.jacobian()
    row["residual"] = op.residual
    row["Q"] = float(op.x[2])
    if not np.all(np.isfinite(Jm)):
        return row | {"status": "failed", "reason": "non-finite Jacobian"}
    lam, Pm = participation_factors(Jm)
    names = list(STATE_NAMES)
    j_crit = spectral_abscissa(lam)
    row.update(_mode_row(lam, Pm, j_crit, names, "crit"))
    osc = [j for j in range(len(lam)) if lam[j].imag > UPPER_HALF_PLANE]
    if osc:
        em = max(osc, key=lambda j: Pm[names.index("theta_D"), j] + Pm[names.index("s"), j])
        row.update(_mode_row(lam, Pm, em, names, "em"))
    row["stable"] = bool(np.max(lam.real) < 0.0)
    row["status"] = "ok"
    row["reason"] = ""
    return row


def max_real_part(p, gamma: float, mg_form: str | None = None, *, residual_tol: float) -> float:
    """The spectral abscissa (largest real part of the Jacobian's eigenvalues) at theta_0, U = gamma U_nom
    (nan on failure)."""
    row = stability_row(p, gamma, mg_form, residual_tol=residual_tol)
    return row.get("crit_real", float("nan")) if row["status"] == "ok" else float("nan")


def equilibrium_scan(p, gammas, mg_form: str | None = None, *, residual_tol: float) -> list[dict]:
    """:func:`stability_row` over a grid of gamma."""
    return [stability_row(p, float(g), mg_form, residual_tol=residual_tol) for g in gammas]


def instability_interval_rows(
    p, rows: list[dict], xtol: float, mg_form: str | None = None, *, residual_tol: float
) -> list[dict]:
    """Intervals of gamma with an unstable equilibrium, as rows with their brackets and midpoint mode.

    The intervals are :func:`hpu.analysis.operating.instability_intervals` of the spectral abscissa
    over the rows that have one (status ok). Each crossing between two grid points is the Hopf
    point of :func:`hpu.analysis.hopf.hopf_points` on that bracket (Brent to ``xtol``, config
    ``analysis.stability.hopf.xtol``); a crossing of a real eigenvalue (no Hopf point in the
    bracket) is the root of :func:`max_real_part` there, by Brent to the same ``xtol``.
    Each endpoint comes with the grid points that bracket it (``_lo``, ``_hi``); an interval open
    at the grid's end is reported with ``bracketed = False`` on that side. The midpoint's
    critical mode (:func:`stability_row`) says which mode is unstable.
    """
    ok = [r for r in rows if r["status"] == "ok"]
    g = np.array([r["gamma"] for r in ok], dtype=float)
    alpha = np.array([r["crit_real"] for r in ok], dtype=float)

    def crossing(lo, hi):  # the Hopf point in the bracket, else the real eigenvalue's crossing
        hp = hopf_points(p, [lo, hi], xtol, mg_form, residual_tol=residual_tol)
        if len(hp) == 1:
            return hp[0]
        return brentq(lambda x: max_real_part(p, x, mg_form, residual_tol=residual_tol), lo, hi, xtol=xtol)

    intervals = instability_intervals(g, alpha, root=crossing)
    out = []
    for k, (g1, g2) in enumerate(intervals):
        start = _endpoint(g, g1, k == 0 and alpha[0] > 0, "right")
        end = _endpoint(g, g2, k == len(intervals) - 1 and alpha[-1] > 0, "left")
        out.append(_interval(p, start, end, mg_form, residual_tol))
    return out


def _endpoint(g, gamma, open_end, side):
    """An interval's endpoint with the two grid points around it (itself, unbracketed, at an open end).

    A crossing lies in (g[i-1], g[i]]: a loss of stability at or after the stable point g[i-1]
    (``side="right"``), a gain at or before the stable point g[i] (``side="left"``).
    """
    if open_end:
        return {"gamma": gamma, "bracketed": False, "lo": gamma, "hi": gamma}
    i = int(np.searchsorted(g, gamma, side=side))
    return {"gamma": gamma, "bracketed": True, "lo": float(g[i - 1]), "hi": float(g[i])}


def _interval(p, start, end, mg_form, residual_tol):
    mid = 0.5 * (start["gamma"] + end["gamma"])
    row = stability_row(p, mid, mg_form, residual_tol=residual_tol)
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


def governor_scan(p, sigmas, T_cs, gammas, mg_form: str | None = None, *, residual_tol: float) -> list[dict]:
    """Stability over gamma for each (sigma, T_c): the unstable part of the grid and the worst mode.

    One row per (sigma, T_c): the number of unstable grid points, the smallest and largest
    unstable gamma, the largest rightmost real part over the grid and the frequency and
    electromechanical participation of that mode. Failures are counted, not dropped.
    """
    out = []
    for sigma in sigmas:
        for T_c in T_cs:
            q = p.replace(sigma=float(sigma), T_c=float(T_c))
            rows = equilibrium_scan(q, gammas, mg_form, residual_tol=residual_tol)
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


def spectrum_rows(p, gamma: float, mg_form: str | None = None) -> list[dict]:
    """Every eigenvalue at theta_0, U = gamma U_nom, with the participation of each state."""
    op = operating_point(gamma, p, mg_form)
    if op.status != "ok":
        return [{"gamma": gamma, "status": "no_balance", "reason": op.status}]
    lam, Pm = participation_factors(op.jacobian())
    rows = []
    for j in np.argsort(-lam.real):
        if lam[j].imag < -UPPER_HALF_PLANE:
            continue  # one row per conjugate pair
        row = {"gamma": gamma, "real": float(lam[j].real), "imag": float(lam[j].imag),
               "freq_Hz": float(lam[j].imag / (2.0 * math.pi))}  # fmt: skip
        row.update({f"p_{name}": float(Pm[i, j]) for i, name in enumerate(STATE_NAMES)})
        row["status"] = "ok"
        row["reason"] = ""
        rows.append(row)
    return rows


@dataclass(frozen=True)
class Comparison:
    """Settings of the comparison stage (config ``analysis.consistent``).

    ``gammas``: equilibria and instability intervals of both variants (the intervals are
    repeated on the grid of half the step, a convergence check); ``spectrum_gammas``: full
    spectra; ``scan_sigma``, ``scan_T_c`` and ``scan_gammas``: the governor scan of the
    consistent variant.
    """

    gammas: np.ndarray
    spectrum_gammas: tuple[float, ...]
    scan_sigma: tuple[float, ...]
    scan_T_c: tuple[float, ...]
    scan_gammas: np.ndarray

    @classmethod
    def from_config(cls, ana: dict) -> "Comparison":
        """The settings from config ``analysis.consistent``."""
        g, scan = ana["gamma_grid"], ana["governor_scan"]
        sg = scan["gamma_grid"]
        return cls(
            gammas=gamma_grid(g),
            spectrum_gammas=tuple(float(x) for x in ana["spectrum_gammas"]),
            scan_sigma=tuple(scan["sigma"]),
            scan_T_c=tuple(scan["T_c"]),
            scan_gammas=gamma_grid(sg),
        )


def comparison_tables(
    params: dict, summary: dict[str, float], s: Comparison, xtol: float, residual_tol: float
) -> dict[str, list[dict]]:
    """The results of the comparison stage for both variants.

    ``params`` maps ``"faithful"`` and ``"consistent"`` to their :class:`Parameters`
    (:func:`hpu.model.consistent.variant_config` of one config); ``summary`` is
    :func:`consistent_summary` of the consistent variant; ``s`` the settings; ``xtol`` the
    Brent tolerance of the crossings (config ``analysis.stability.hopf.xtol``); ``residual_tol`` that of
    the refined equilibria (config ``analysis.stability.residual_tol``).

    Returns
    -------
    dict
        ``equilibria``, ``intervals``, ``spectra``, ``governor_scan`` and ``parameters``
        (the consistent mapping, :func:`consistent_summary`), each a list of rows.
    """
    out: dict[str, list[dict]] = {"equilibria": [], "intervals": [], "spectra": [], "governor_scan": []}
    for variant in ("faithful", "consistent"):
        p = params[variant]
        mg_form = p.mg_form  # the reading model.reading.mg_form
        rows = equilibrium_scan(p, s.gammas, mg_form, residual_tol=residual_tol)
        out["equilibria"] += [{"variant": variant} | r for r in rows]
        fine = np.linspace(s.gammas[0], s.gammas[-1], 2 * len(s.gammas) - 1)  # half the step: a convergence check
        for label, rows_g in (
            ("base", rows),
            ("half_step", equilibrium_scan(p, fine, mg_form, residual_tol=residual_tol)),
        ):
            intervals = instability_interval_rows(p, rows_g, xtol, mg_form, residual_tol=residual_tol)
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
        for g in s.spectrum_gammas:
            out["spectra"] += [{"variant": variant} | r for r in spectrum_rows(p, float(g), mg_form)]
    c = params["consistent"]
    out["governor_scan"] = governor_scan(
        c, s.scan_sigma, s.scan_T_c, s.scan_gammas, c.mg_form, residual_tol=residual_tol
    )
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
