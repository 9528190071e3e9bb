"""Gather the hidden-oscillation runs and classify each oscillation (paper's footnote)."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

import pandas as pd

from hpu.analysis.hidden import classify_hidden
from hpu.io import read_table, write_csv
from hpu.workflow import script_config

script_config(snakemake)  # noqa: F821
runs = pd.concat([read_table(f) for f in snakemake.input], ignore_index=True)  # noqa: F821
runs = runs.sort_values(["deadband", "gamma", "start"], kind="stable")
write_csv(runs, snakemake.output.runs)  # noqa: F821
write_csv(classify_hidden(runs), snakemake.output.classes)  # noqa: F821
