"""The tables of the stability stage (results/stability/), Sec. "Local analysis".

* :func:`equilibria_table`: every equilibrium per gamma, refined, and the putative ones of the
  printed closed forms (equilibria.csv);
* :func:`linearization_tables`: three routes to the A-matrix against each other, the printed
  Jacobian entry by entry, eig against Routh--Hurwitz, where each test puts the stability
  boundary, and the single sign flips of the printed Jacobian (linearization.csv,
  printed_jacobian.csv, routh_hurwitz.csv, routh_boundaries.csv, sign_flip_candidates.csv);
* :func:`hopf_table`: the Hopf points with their normal-form amplitude, its check against a
  shooting orbit and the participation factors of the critical mode (hopf_points.csv), and the
  critical real part over gamma (critical_scan.csv).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from hpu.analysis.cycles import Solver, amplitude_check
from hpu.analysis.equilibria import (
    equilibrium_row,
    find_equilibria,
    no_equilibrium_row,
    printed_putative_equilibria,
    putative_row,
)
from hpu.analysis.hopf import (
    boundary_by_bisection,
    find_hopf_points,
    hopf_points,
    predicted_amplitude,
    scan_critical,
    unstable_verdicts,
)
from hpu.analysis.linear import (
    charpoly_exact,
    compare_printed_jacobian,
    eigenvalue_error_at,
    linearize_control,
    printed_jacobian,
    routh_hurwitz,
    sign_similarity,
)
from hpu.analysis.operating import critical_mode, operating_point, participation_factors
from hpu.analysis.readings_map import sign_flip_candidates
from hpu.analysis.sweeps import gamma_grid as grid
from hpu.model.equations import jacobian, pack
from hpu.model.params import Parameters
from hpu.model.states import STATE_NAMES


def reading_labels(config: dict, p: Parameters | None = None) -> dict:
    """The columns that label a row with the build's variant and readings (and T_c, sigma if ``p``)."""
    labels = {
        "variant": config["model"].get("variant", "faithful"),
        **{f"reading_{k}": v for k, v in config["model"]["reading"].items()},
    }
    return labels if p is None else labels | {"T_c": p.T_c, "sigma": p.sigma}


def equilibria_table(p: Parameters, gammas, residual_tol: float, labels: dict) -> pd.DataFrame:
    """Every equilibrium at each gamma (refined, :func:`hpu.analysis.equilibria.find_equilibria`) and the
    putative ones built from the printed closed forms alone (point ``printed_all``, unrefined)."""
    rows = []
    for g in gammas:
        try:
            eqs = find_equilibria(float(g), p, tol=residual_tol)
        except (ValueError, np.linalg.LinAlgError) as exc:  # a per-point failure is a row, not a crash
            rows.append(no_equilibrium_row(float(g), p, labels, f"{type(exc).__name__}: {exc}"))
            continue
        refined = {**labels, "point": "refined"}
        if not eqs:
            rows.append(no_equilibrium_row(float(g), p, refined, "no theta in [0, 2 pi) balances M_T(mu_0)"))
        rows.extend(equilibrium_row(e, refined) for e in eqs)
        # the same equilibria as the printed closed forms alone give them (unrefined; the footnote's "putative" points)
        rows.extend(
            putative_row(e, float(g), {**labels, "point": "printed_all"})
            for e in printed_putative_equilibria(float(g), p)
        )
    return pd.DataFrame(rows)


BOUNDARY_COLUMNS = [
    "gamma_hopf_brent",
    "gamma_eig",
    "gamma_rh_float",
    "gamma_rh_exact",
    "diff_rh_float_vs_eig",
    "diff_rh_exact_vs_eig",
    "diff_eig_vs_brent",
]


def linearization_tables(p: Parameters, lin: dict, residual_tol: float) -> dict[str, pd.DataFrame]:
    """The linearization cross-checks of config ``analysis.stability.linearization`` (``lin``), at operating
    points refined to ``residual_tol`` (config ``analysis.stability.residual_tol``).

    Returns the tables linearization, printed_jacobian, routh, boundaries and candidates.
    """
    rows = []
    for g in lin["gammas"]:
        eq = operating_point(float(g), p, residual_tol=residual_tol)
        if eq.status != "ok":
            rows.append({"gamma": g, "method": "all", "status": "no_equilibrium"})
            continue
        A = eq.jacobian()
        S = sign_similarity()
        cand = {
            "control.linearize": linearize_control(p, eq.x, eq.U, eq.mu_0, eps=lin["control_eps"])[0],
            "control.linearize scaled": linearize_control(p, eq.x, eq.U, eq.mu_0, eps=lin["control_eps"],
                                                          scaled=True)[0],
            "printed j_ik (S J S)": S @ printed_jacobian(eq.x, eq.U, eq.mu_0, p) @ S,
        }  # fmt: skip
        for name, At in cand.items():
            rows.append({"gamma": g, "method": name, **eigenvalue_error_at(At, A), "status": "ok"})

    eq = operating_point(float(lin["jacobian_gamma"]), p, residual_tol=residual_tol)
    cmp_rows = compare_printed_jacobian(
        eq.jacobian(), printed_jacobian(eq.x, eq.U, eq.mu_0, p), p, rtol=lin["jacobian_rtol"]
    )

    rh_rows = []
    for g in grid(lin["routh_grid"]):
        A = operating_point(float(g), p, residual_tol=residual_tol).jacobian()
        ev = np.linalg.eigvals(A)
        c_float = list(np.poly(A))
        c_exact = charpoly_exact(A)
        rf = routh_hurwitz(c_float)
        rx = routh_hurwitz(c_exact)
        coeffs = np.abs(np.array([float(c) for c in c_exact]))
        lam = critical_mode(ev).eigenvalue
        rh_rows.append(
            {
                "gamma": g,
                "max_real": float(ev.real.max()),
                "crit_re": lam.real,
                "crit_im": lam.imag,
                "eig_unstable": bool(ev.real.max() > 0),
                "rh_float_unstable": not rf.stable,
                "rh_float_sign_changes": rf.sign_changes,
                "rh_exact_unstable": not rx.stable,
                "rh_exact_sign_changes": rx.sign_changes,
                "coeff_decades": float(np.log10(coeffs.max() / coeffs.min())),
                "coeff_max_rel_diff": float(
                    np.max(np.abs(np.array(c_float) - np.array([float(c) for c in c_exact])) / coeffs)
                ),
            }
        )

    # where each test puts the stability boundary near each Hopf point (bisection to boundary_xtol in gamma)
    verdicts = unstable_verdicts(p, residual_tol=residual_tol)
    b_rows = []
    for gamma_hopf in hopf_points(p, grid(lin["routh_grid"]), lin["hopf_xtol"], residual_tol=residual_tol):
        row = {"gamma_hopf_brent": gamma_hopf}
        for name, f in verdicts.items():
            row[f"gamma_{name}"] = boundary_by_bisection(
                f, gamma_hopf - 1e-3, gamma_hopf + 1e-3, xtol=lin["boundary_xtol"]
            )
        for name in ("rh_float", "rh_exact"):
            row[f"diff_{name}_vs_eig"] = abs(row[f"gamma_{name}"] - row["gamma_eig"])
        row["diff_eig_vs_brent"] = abs(row["gamma_eig"] - gamma_hopf)
        b_rows.append(row)

    return {
        "linearization": pd.DataFrame(rows),
        "printed_jacobian": pd.DataFrame(cmp_rows).assign(gamma=lin["jacobian_gamma"]),
        "routh": pd.DataFrame(rh_rows),
        "boundaries": pd.DataFrame(b_rows, columns=BOUNDARY_COLUMNS),
        "candidates": pd.DataFrame(sign_flip_candidates(p, grid(lin["candidates_grid"]), residual_tol)),
    }


HOPF_COLUMNS = [
    "gamma", "omega", "period", "dRe_dgamma", "l1", "criticality", "direction", "mu_0", "status", "reason",
    "amp_theta_D_at_alpha_1e-4", "amp_s_at_alpha_1e-4", "amp_check_alpha", "amp_check_s_pred",
    "amp_check_s_cycle", "amp_check_ratio", "amp_check_status",
]  # fmt: skip


def hopf_table(
    p: Parameters, solver: Solver, hc: dict, labels: dict, residual_tol: float
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The Hopf points on the grid of config ``analysis.stability.hopf`` (``hc``), and the critical scan, at
    operating points refined to ``residual_tol`` (config ``analysis.stability.residual_tol``).

    Each Hopf point gets the normal-form amplitude of theta_D and s at Re lambda = 1e-4 on the
    unstable side, that prediction against a shooting orbit at small alpha
    (:func:`hpu.analysis.cycles.amplitude_check`, ratio 1 + O(alpha)) and the participation factors of
    the critical mode (columns pf_<state>).
    """
    gammas = grid(hc["gamma_grid"])
    hps = find_hopf_points(p, gammas, xtol=hc["xtol"], h_transversal=hc["h_transversal"], h_forms=hc["h_forms"],
                           residual_tol=residual_tol)  # fmt: skip
    rows = []
    for hp in hps:
        row = {**labels, **hp.row()}
        amp = predicted_amplitude(hp, 1e-4)
        row.update({"amp_theta_D_at_alpha_1e-4": amp["theta_D"], "amp_s_at_alpha_1e-4": amp["s"]})
        chk = amplitude_check(hp, p, solver, hc["amplitude_check_epsilon"], residual_tol=residual_tol)
        row.update({f"amp_check_{k}": chk[k] for k in ("alpha", "s_pred", "s_cycle", "ratio", "status")})
        ev, pf = participation_factors(jacobian(hp.x0, hp.gamma * p.U_nom, hp.mu_0, pack(p)))
        row.update({f"pf_{n}": float(v) for n, v in zip(STATE_NAMES, pf[:, critical_mode(ev).index], strict=True)})
        rows.append(row)
    cols = list(labels) + HOPF_COLUMNS + [f"pf_{n}" for n in STATE_NAMES]
    crit = scan_critical(gammas, p, residual_tol=residual_tol)
    scan = pd.DataFrame({"gamma": gammas, "crit_re": crit[:, 0], "crit_im": crit[:, 1]})
    if not rows:  # a status row saying why the table has no Hopf point (never an empty table)
        rows.append({**labels, "status": "no Hopf point", "reason": no_hopf_reason(gammas, crit[:, 0])})
    return pd.DataFrame(rows, columns=cols), scan


def no_hopf_reason(gammas: np.ndarray, alpha: np.ndarray) -> str:
    """Why a grid has no Hopf point: the sign of the critical real part alpha(gamma) on it."""
    where = f"on gamma in [{gammas[0]:g}, {gammas[-1]:g}] ({len(gammas)} points)"
    finite = alpha[np.isfinite(alpha)]
    if finite.size == 0:
        return f"no operating equilibrium with a complex pair {where}"
    side = "stable" if np.all(finite < 0) else "unstable" if np.all(finite > 0) else "no sign change of alpha"
    if side == "no sign change of alpha":
        return f"the critical real part changes sign only where the equilibrium is missing {where}"
    return f"the operating equilibrium is {side} at every point {where} (the critical real part keeps its sign)"
