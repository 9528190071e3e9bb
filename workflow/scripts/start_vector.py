"""Scenario A -> B -> C from each reading of the start vector (optional target start_vector). Thin."""

import pandas as pd

from hpu.analysis.start_vector import start_outcomes
from hpu.io import write_csv
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
write_csv(pd.DataFrame(start_outcomes(config)), snakemake.output[0])  # noqa: F821
