"""Write one parameter table (CSV + LaTeX tabular) from the config. Thin: calls hpu."""

from hpu.io import write_csv, write_text
from hpu.tables import derived_parameters, group_table
from hpu.tex import tabular
from hpu.workflow import script_config

which = snakemake.params.which  # noqa: F821 (injected by Snakemake)
config = script_config(snakemake)  # noqa: F821

if which == "derived_parameters":
    df = derived_parameters(config)
    columns = {"name": "quantity", "formula": "formula as printed", "published": "printed", "computed": "computed",
               "rel_error": "rel.\\ error", "status": "status"}  # fmt: skip
    body = tabular(df, columns, align="lp{0.36\\linewidth}rrrl")
else:
    groups, assumed = {
        "table1": (("generator",), False),
        "table2": (("turbine", "governor"), False),
        "assumptions": (("generator", "turbine", "governor", "base"), True),
    }[which]
    df = group_table(config, groups, assumed)
    columns = {"symbol": "symbol", "value": "value", "unit": "unit", "source": "source"}
    if which == "assumptions":
        columns["note"] = "reason / note"
        align = "lrlp{0.3\\linewidth}p{0.3\\linewidth}"
    else:
        align = "lrlp{0.5\\linewidth}"
    body = tabular(df, columns, align=align, raw_cols=("symbol",))
write_csv(df, snakemake.output.csv)  # noqa: F821
write_text(body, snakemake.output.tex)  # noqa: F821
