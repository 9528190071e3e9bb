"""One chunk of the (gamma, T_c) map (rows of T_c). Thin: calls hpu.analysis.map2d."""

import pandas as pd

from hpu.io import write_csv
from hpu.analysis.map2d import COLUMNS, map_chunk
from hpu.model.params import build_parameters
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
rows = map_chunk(cfg, build_parameters(cfg), int(snakemake.wildcards.chunk))  # noqa: F821
write_csv(pd.DataFrame(rows, columns=list(COLUMNS)), snakemake.output[0])  # noqa: F821
