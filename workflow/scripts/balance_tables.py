"""The balance equation: mu_0(U), theta(U), P(U, theta_0), the M_G cross-check; its table, macros and figures;
the numbers behind the inconsistencies and the operating power."""

from hpu.analysis.balance import balance_table, statics_curves
from hpu.analysis.evidence import FLOAT_FORMAT, inconsistency_numbers
from hpu.analysis.sweeps import gamma_grid
from hpu.io import write_csv, write_text
from hpu.model.params import build_parameters
from hpu.report.sections.balance import balance_macros, write_section
from hpu.report.tex import macros
from hpu.workflow import script_config

cfg, out = script_config(snakemake), snakemake.output  # (injected by Snakemake)
bal, p = cfg["analysis"]["balance"], build_parameters(cfg)
table = balance_table(gamma_grid(bal["gamma_grid"]), p)
curves, levels = statics_curves(bal["statics_gammas"], p, bal["statics_n_theta"])
for df, name in ((table, "balance"), (curves, "curves"), (levels, "levels")):
    write_csv(df, out[name])
write_csv(inconsistency_numbers(cfg), out.numbers, float_format=FLOAT_FORMAT)
write_text(macros(balance_macros(table, p, bal["statics_gammas"])), out.macros)
write_section(table, cfg["parameters"]["generator"]["cos_theta_0"]["value"], out)
