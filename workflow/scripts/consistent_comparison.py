"""Both variants side by side (issue 7): equilibria, intervals, spectra, governor scan. Thin: calls hpu."""

import pandas as pd

from hpu.analysis.consistent import comparison_tables
from hpu.io import write_csv
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
tables = comparison_tables(config)
for name, path in snakemake.output.items():  # noqa: F821
    write_csv(pd.DataFrame(tables[name]), path)
