"""Parameter tables regenerated from ``config.yaml`` (Tables 1, 2, the derived list, the assumptions)."""

from __future__ import annotations

import pandas as pd

from hpu.params import derivation_table

#: symbol (LaTeX) of each config key, for the tables
SYMBOLS = {
    "n_0": r"$n_0$ ($\omega_0$ in Table 1)", "f": "$f$", "p": "$p$", "r": "$r$", "x_s": "$x_s$",
    "x_d": "$x_d$", "x_q": "$x_q$", "x_d_p": "$x_d'$", "x_d_pp": "$x_d''$", "x_q_pp": "$x_q''$",
    "T_r": "$T_r$", "T_d_pp": "$T_d''$", "T_q_pp": "$T_q''$", "J": "$J$", "E_r": "$E_r$",
    "U_nom": r"$U_{nom}$", "cos_theta_0": r"$\cos\theta_0$", "l_list": "$l$ (parameter list)",
    "l_table": "$l$ (Table 2)", "D": "$D$", "Q_nom": r"$Q_{nom}$", "C": "$C$", "rho": r"$\rho$",
    "p_u": "$p_u$", "p_l": "$p_l$", "k": "$k$", "z": "$z$", "sigma": r"$\sigma$", "T_c": "$T_c$",
    "rho_o": r"$\rho_o$", "rho_c": r"$\rho_c$", "mu_min": r"$\mu_{min}$", "mu_max": r"$\mu_{max}$",
    "S_b": r"$S_\mathrm{b}$", "P_rated": r"$P_\mathrm{rated}$",
    "omega_0": r"$\omega_0$", "x_ad": "$x_{ad}$", "x_aq": "$x_{aq}$", "x_r": "$x_r$", "x_sr": "$x_{sr}$",
    "x_rd": "$x_{rd}$", "x_rq": "$x_{rq}$", "r_rd": "$r_{rd}$", "r_rq": "$r_{rq}$", "T_rd": "$T_{rd}$",
    "T_rq": "$T_{rq}$",
}  # fmt: skip


def is_assumption(entry: dict) -> bool:
    """An entry the paper leaves open (its source starts with 'assumption')."""
    return entry["source"].lower().startswith("assumption")


def group_table(config: dict, groups: tuple[str, ...], assumptions: bool | None = None) -> pd.DataFrame:
    """Rows symbol, name, value, unit, source, note of the given parameter groups.

    ``assumptions``: True keeps only assumed entries, False only published ones, None all.
    """
    rows = []
    for g in groups:
        for name, e in config["parameters"][g].items():
            if assumptions is not None and is_assumption(e) != assumptions:
                continue
            rows.append(
                {
                    "group": g,
                    "name": name,
                    "symbol": SYMBOLS.get(name, name),
                    "value": e["value"],
                    "unit": e["unit"],
                    "source": e["source"],
                    "note": e.get("note", ""),
                }
            )
    return pd.DataFrame(rows, columns=["group", "name", "symbol", "value", "unit", "source", "note"])


def derived_parameters(config: dict) -> pd.DataFrame:
    """The derived-parameter comparison (columns name, unit, formula, published, computed, rel_error, status)."""
    return pd.DataFrame(
        derivation_table(config), columns=["name", "unit", "formula", "published", "computed", "rel_error", "status"]
    )
