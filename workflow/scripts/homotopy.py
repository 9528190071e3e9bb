"""Homotopies of the changes that remove the window: tables, macros, figure. Thin: calls hpu."""

from hpu.analysis.attribution import removing_changes
from hpu.analysis.homotopy import homotopy_tables
from hpu.io import read_table, write_csv, write_text
from hpu.report.manifest import published_claims
from hpu.report.mechanism import TABLE_COLUMNS, homotopy_figure, homotopy_macros, homotopy_table
from hpu.report.plots import save_figure
from hpu.report.tex import macros, tabular
from hpu.workflow import script_config

cfg = script_config(snakemake)
out = homotopy_tables(cfg, removing_changes(read_table(snakemake.input.attribution)))
for name in ("summary", "curves", "grid"):
    write_csv(out[name], snakemake.output[name])
t = {name: read_table(snakemake.output[name]) for name in ("summary", "curves", "grid")}
write_text(macros(homotopy_macros(t["summary"], t["grid"])), snakemake.output.macros)
write_text(tabular(homotopy_table(t["summary"]), TABLE_COLUMNS, raw_cols=tuple(TABLE_COLUMNS)), snakemake.output.table)
window = tuple(published_claims(snakemake.input.published)["interval_lsq_rh"]["value"])
fig = homotopy_figure(t["summary"], t["curves"], t["grid"], window, cfg["analysis"]["homotopy"]["gamma_bounds"][1])
save_figure(fig, *snakemake.output.figure)
