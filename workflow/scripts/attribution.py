"""Attribution (issue 13 item 1): each change of the consistent mapping alone, both directions. Thin: calls hpu."""

import pandas as pd

from hpu.analysis.attribution import attribution_table
from hpu.io import write_csv
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821 (injected by Snakemake)
write_csv(pd.DataFrame(attribution_table(config)), snakemake.output[0])  # noqa: F821
