"""One chunk of the paper's transient test of stability. Thin: calls hpu.analysis.transient."""

import pandas as pd

from hpu.io import write_csv
from hpu.analysis.transient import stability_chunk
from hpu.workflow import script_config

config = script_config(snakemake)  # noqa: F821
write_csv(pd.DataFrame(stability_chunk(config, int(snakemake.wildcards.chunk), threads=snakemake.threads)), snakemake.output[0])  # noqa: F821
