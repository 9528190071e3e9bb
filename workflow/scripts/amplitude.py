"""results/cycles/amplitude.csv: continuation rows and brute-force rows in one table."""

import warm_start  # noqa: F401 (first: runs this job in the pre-started interpreter)

import pandas as pd

from hpu.analysis.cycle_branch import AMPLITUDE_COLUMNS
from hpu.io import read_table, write_csv
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821
branch = read_table(snakemake.input.branch, required=("gamma", "amplitude_s", "method", "status"))  # noqa: F821
brute = pd.concat([read_table(f) for f in snakemake.input.brute], ignore_index=True)  # noqa: F821
brute["deadband"] = config["model"]["reading"]["deadband"]
df = pd.concat([branch, brute], ignore_index=True)
extra = [c for c in df.columns if c not in AMPLITUDE_COLUMNS]
write_csv(df[[c for c in AMPLITUDE_COLUMNS if c in df.columns] + extra], snakemake.output[0])  # noqa: F821
