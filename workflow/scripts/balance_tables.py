"""Balance equation over the gamma grid, Fig. pic_statics data, M_G cross-check, macros. Thin: calls hpu."""

import numpy as np

from hpu.analysis.balance import balance_table, saturation_gammas, statics_curves
from hpu.io import write_csv, write_text
from hpu.model.params import build_parameters
from hpu.report.tex import count_noun, macros, tabular
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
bal = cfg["analysis"]["balance"]
p = build_parameters(cfg)
grid = bal["gamma_grid"]
gammas = np.linspace(grid["start"], grid["stop"], grid["num"])
table = balance_table(gammas, p, bal["mg_form"])
curves, levels = statics_curves(bal["statics_gammas"], p, mg_form=bal["mg_form"])
sat = saturation_gammas(p, bal["mg_form"])
write_csv(table, snakemake.output.balance)  # noqa: F821
write_csv(curves, snakemake.output.curves)  # noqa: F821
write_csv(levels, snakemake.output.levels)  # noqa: F821

one = balance_table([1.0], p, bal["mg_form"]).iloc[0]
n_sat = int((table["saturated"].fillna("") != "").sum())
values = {
    "balance_mu0_gamma_one": one["mu_0"],
    "balance_P_park_gamma_one": one["P_park"],
    "balance_P_printed_gamma_one": one["P_printed"],
    "balance_P_park_dev_max": float(table["P_park_rel_dev"].abs().max()),
    "balance_P_printed_dev_min": float(table["P_printed_rel_dev"].abs().min()),
    "balance_MG_rel_diff_min": float(table["M_G_rel_diff"].min() * 100),
    "balance_MG_rel_diff_max": float(table["M_G_rel_diff"].max() * 100),
    "balance_MG_rel_diff_gamma_one": float(one["M_G_rel_diff"] * 100),
    "balance_gamma_min": float(gammas[0]),
    "balance_gamma_max": float(gammas[-1]),
    "balance_n_gamma": int(len(gammas)),
    "balance_n_saturated": n_sat,
    "balance_mu_max": p.mu_max,
    "balance_mu0_at_gamma_max": float(table["mu_0"].iloc[-1]),
    "balance_gamma_sat_mu_max": sat["mu_max"],
    "balance_E_r_over_U_nom": p.E_r / p.U_nom * 100,
}
values["balance_r"] = f"{p.r:g}"
values["balance_statics_gammas"] = ", ".join(f"{g:g}" for g in bal["statics_gammas"])
for key in ("balance_gamma_min", "balance_gamma_max", "balance_mu_max"):  # settings, as given
    values[key] = f"{values[key]:g}"
values["balance_saturation_phrase"] = (
    "stays within its limits at every point" if n_sat == 0 else f"saturates at {count_noun(n_sat, 'point', 'points')}"
)
write_text(macros(values), snakemake.output.macros)  # noqa: F821
pick = table.iloc[np.unique(np.linspace(0, len(table) - 1, 7).round().astype(int))]
cols = {
    "gamma": r"$\gamma$",
    "mu_0": r"$\mu_0$",
    "M_G_currents": r"$M_G$ (currents)",
    "M_G_printed": r"$M_G$ (printed)",
    "M_G_rel_diff": "rel.\\ diff.",
    "P_park": "$P$ (Park)",
    "P_printed": "$P$ (printed)",
}
write_text(tabular(pick, cols, align="rrrrrrr"), snakemake.output.table)  # noqa: F821
