"""Hopf curves in two parameters. Thin: calls hpu."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

import pandas as pd

from hpu.analysis.codim2 import codim2_tables
from hpu.io import write_csv
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
tables = codim2_tables(config)
for name, path in snakemake.output.items():  # noqa: F821
    write_csv(pd.DataFrame(tables[name]), path)
