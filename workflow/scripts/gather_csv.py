"""Gather chunk CSVs into one table, sorted by params.sort."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

import pandas as pd

from hpu.io import read_table, write_csv
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821
df = pd.concat([read_table(f) for f in snakemake.input], ignore_index=True)  # noqa: F821
write_csv(df.sort_values(list(snakemake.params.sort), kind="stable"), snakemake.output[0])  # noqa: F821
