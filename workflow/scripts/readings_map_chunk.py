"""One chunk of the readings map (results/stability/readings_map/chunk_{i}.csv). Thin: calls hpu.analysis.readings_map."""

import numpy as np
import pandas as pd

from hpu.analysis.readings_map import map_cases, run_case
from hpu.analysis.sweeps import chunk_indices
from hpu.io import write_csv
from hpu.workflow import script_config

cfg = script_config(snakemake)  # noqa: F821
rm = cfg["analysis"]["stability"]["readings_map"]
chunk = int(snakemake.wildcards.chunk)  # noqa: F821
gammas = np.linspace(rm["gamma_grid"]["start"], rm["gamma_grid"]["stop"], rm["gamma_grid"]["num"])
gov = cfg["parameters"]["governor"]
default = {"T_c": float(gov["T_c"]["value"]), "sigma": float(gov["sigma"]["value"])}  # the default is always a row
cases = map_cases(rm, include=default)
chunk_cases = [cases[i] for i in chunk_indices(len(cases), rm["chunks"], chunk, "analysis.stability.readings_map.chunks")]
rows = [row for case in chunk_cases for row in run_case(cfg, case, gammas)]
write_csv(pd.DataFrame(rows), snakemake.output[0])  # noqa: F821
